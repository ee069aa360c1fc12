// The config reference: run a program's reader in document mode and render its keys as Markdown.
#include <sstream>

#include "fsi/common/config_document.hpp"
#include "fsi/common/config_reference.hpp"
#include "fsi/common/error.hpp"

namespace fsi::common::config {
namespace {

// A table cell: one line, '|' escaped so that it does not end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '|') {
      out += "\\|";
    } else if (c == '\n') {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

std::string code(const std::string& text) {
  if (text.empty())
    return "";
  std::string out = "`";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "`" + string&&
  out += cell(text);
  out += '`';
  return out;
}

std::string requirement_cell(const std::string& requirement) {
  if (requirement == "required")
    return "**required**";
  if (requirement == "optional")
    return "optional";
  return code(requirement);
}

std::string description_cell(const KeyReference& key) {
  if (key.condition.empty())
    return cell(key.doc);
  return "*when " + code(key.condition) + ":* " + cell(key.doc);
}

}  // namespace

std::vector<KeyReference> collect_reference(const Schema& schema) {
  FSI_ASSERT(static_cast<bool>(schema.reader), "schema '" << schema.program << "' has no reader");
  const Document document = Document::for_reference();
  Block root = document.root(schema.program);
  schema.reader(root);
  return document.reference();
}

std::string reference_markdown(const std::vector<Schema>& schemas) {
  std::ostringstream out;
  for (const Schema& schema : schemas) {
    out << "## " << schema.program << "\n\n";
    if (!schema.description.empty())
      out << schema.description << "\n\n";
    out << "| key | type | default | allowed | unit | description |\n";
    out << "|---|---|---|---|---|---|\n";
    for (const KeyReference& key : collect_reference(schema)) {
      out << "| " << code(key.path) << " | " << cell(key.type) << " | "
          << requirement_cell(key.requirement) << " | " << cell(key.allowed) << " | "
          << cell(key.unit) << " | " << description_cell(key) << " |\n";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace fsi::common::config
