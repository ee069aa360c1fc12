// Document: load a config file, check its structure, apply overrides, hand out the root Block.
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "document_scan.hpp"
#include "fsi/common/config_document.hpp"
#include "fsi/common/error.hpp"
#include "overrides.hpp"
#include "resolved_yaml.hpp"
#include "session.hpp"

namespace fsi::common::config {
namespace {

using detail::Session;

std::string location(const Session& session, const YAML::Mark& mark) {
  return session.where("", mark);
}

// yaml-cpp silently keeps one of two equal keys; a config with both is a mistake worth naming.
void check_keys(const Session& session, const YAML::Node& node) {
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) check_keys(session, item);
    return;
  }
  if (!node.IsMap())
    return;
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    FSI_CHECK(it->first.IsScalar(), location(session, it->first.Mark())
                                        << ": keys must be plain names (got "
                                        << detail::describe_node(it->first) << ")");
    const std::string key = it->first.Scalar();
    const auto [previous, inserted] = seen.emplace(key, it->first.Mark());
    FSI_CHECK(inserted, location(session, it->first.Mark())
                            << ": duplicate key '" << key << "' (first written at line "
                            << previous->second.line + 1 << ")");
    check_keys(session, it->second);
  }
}

// Bounds of what a config may hold. The largest shipped config is a few kB with some 300 values;
// an inline table of 10^5 rows fits both bounds. Anything larger is not a config but a mistake or
// an attack, and is refused before it costs memory or time.
constexpr std::uintmax_t max_config_bytes = 16u << 20;
constexpr std::size_t max_expanded_nodes = 1'000'000;

// One document or none; a second one is refused before yaml-cpp builds anything (see
// document_scan.hpp for why YAML::LoadAll is not used).
YAML::Node parse(const std::string& yaml, const std::string& name) {
  try {
    const std::vector<YAML::Mark> starts = detail::scan_document_starts(yaml, 2);
    if (starts.size() > 1) {
      const YAML::Mark& second = starts[1];
      const bool stray_comma = second.pos >= 0 &&
                               static_cast<std::size_t>(second.pos) < yaml.size() &&
                               yaml[static_cast<std::size_t>(second.pos)] == ',';
      FSI_CHECK(!stray_comma, name << ":" << second.line + 1 << ":" << second.column + 1
                                   << ": malformed YAML: ',' outside a [ ] or { } list");
      FSI_FAIL(name << ": holds more than one YAML document (separated by ---; the second begins "
                       "at line "
                    << second.line + 1 << "); expected one");
    }
    if (starts.empty())
      return YAML::Node();
    const detail::AliasExpansion expansion = detail::count_expanded_nodes(yaml, max_expanded_nodes);
    FSI_CHECK(!expansion.over_limit,
              name << ":" << expansion.where.line + 1 << ":" << expansion.where.column + 1
                   << ": the aliases (*name) expand the config to more than " << max_expanded_nodes
                   << " values (expected a config of at most that many once every alias is "
                      "replaced by its anchor's content: nested aliases multiply)");
    return YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    FSI_FAIL(name << ":" << e.mark.line + 1 << ":" << e.mark.column + 1
                  << ": malformed YAML: " << e.msg);
  }
}

}  // namespace

Document::Document(std::shared_ptr<detail::Session> session) : session_(std::move(session)) {}

Document Document::from_file(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides) {
  std::error_code ec;
  FSI_CHECK(std::filesystem::exists(file, ec),
            file.string() << ": config file not found (working directory "
                          << std::filesystem::current_path(ec).string() << ")");
  FSI_CHECK(!std::filesystem::is_directory(file, ec),
            file.string() << ": is a directory, expected a YAML config file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  FSI_CHECK(ec || bytes <= max_config_bytes,
            file.string() << ": the config file has " << bytes << " bytes (expected at most "
                          << max_config_bytes << ", 16 MiB: a YAML config, not a data file)");
  std::ifstream in(file);
  FSI_CHECK(in.good(), file.string()
                           << ": cannot open config file (" << std::strerror(errno) << ")");
  std::ostringstream text;
  text << in.rdbuf();
  return from_string(text.str(), file.string(), overrides);
}

Document Document::from_string(std::string_view yaml, std::string display_name,
                               const std::vector<std::string>& overrides) {
  FSI_CHECK(yaml.size() <= max_config_bytes,
            display_name << ": the config has " << yaml.size() << " bytes (expected at most "
                         << max_config_bytes << ", 16 MiB: a YAML config, not a data file)");
  auto session = std::make_shared<Session>();
  session->file = std::move(display_name);
  session->tree = parse(std::string(yaml), session->file);
  if (session->tree.IsNull()) {
    session->tree = YAML::Node(YAML::NodeType::Map);  // an empty file: every key takes its default
  }
  FSI_CHECK(session->tree.IsMap(), location(*session, session->tree.Mark())
                                       << ": the top level must be a mapping of keys (got "
                                       << detail::describe_node(session->tree) << ")");
  check_keys(*session, session->tree);
  for (const std::string& argument : overrides) {
    detail::apply_override(*session, argument);
  }
  return Document(std::move(session));
}

Document Document::for_reference() {
  auto session = std::make_shared<Session>();
  session->file = "(reference)";
  session->documenting = true;
  return Document(std::move(session));
}

Block Document::root(std::string_view name) const {
  Session& session = *session_;
  session.root_name = std::string(name);
  const bool fresh = session.blocks.find("") == session.blocks.end();
  detail::BlockState& root = session.block("");
  if (fresh && !session.documenting) {
    root.node = session.tree;
    root.present = true;
    root.mark = session.tree.size() > 0 ? session.tree.Mark() : YAML::Mark::null_mark();
    root.resolved = &session.resolved;
  }
  return Block(std::shared_ptr<detail::BlockState>(session_, &root));
}

std::string Document::resolved_yaml() const {
  return detail::emit_resolved(session_->resolved);
}

std::vector<KeyReference> Document::reference() const {
  return session_->reference;
}

const std::string& Document::file_name() const {
  return session_->file;
}

}  // namespace fsi::common::config
