#include "overrides.hpp"

#include <vector>

#include "fsi/common/error.hpp"
#include "scalar_text.hpp"

namespace fsi::common::config::detail {
namespace {

std::vector<std::string> split_path(const std::string& path, const std::string& origin) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string part = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
    FSI_CHECK(!part.empty(), origin << ": empty key name in '" << path
                                    << "' (expected KEY.KEY...=VALUE, e.g. time.dt=1e-3)");
    parts.push_back(part);
    if (dot == std::string::npos)
      return parts;
    begin = dot + 1;
  }
}

YAML::Node parse_value(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    FSI_FAIL(origin << ": cannot read value '" << text << "' as YAML: " << e.msg);
  }
}

}  // namespace

void apply_override(Session& session, const std::string& argument) {
  const std::string origin = "--set " + argument;
  const std::size_t equals = argument.find('=');
  FSI_CHECK(equals != std::string::npos && equals > 0,
            origin << ": expected KEY=VALUE (e.g. time.dt=1e-3)");
  const std::string path = argument.substr(0, equals);
  const std::vector<std::string> parts = split_path(path, origin);
  const YAML::Node value = parse_value(argument.substr(equals + 1), origin);

  // Walk with reset(): assigning one Node handle to another would overwrite the tree node's value.
  YAML::Node node;
  node.reset(session.tree);
  std::string walked;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    const bool last = i + 1 == parts.size();
    const std::string here = walked.empty() ? part : walked + "." + part;
    const std::string parent_name = walked.empty() ? "the top level" : "'" + walked + "'";
    if (node.IsSequence()) {
      const std::optional<int> index = parse_int(part);
      FSI_CHECK(index && *index >= 0 && static_cast<std::size_t>(*index) < node.size(),
                origin << ": " << parent_name << " is a list of " << node.size() << " items; '"
                       << part << "' is not an index in 0.." << node.size() - 1);
      if (last) {
        node[static_cast<std::size_t>(*index)] = value;
      } else {
        node.reset(node[static_cast<std::size_t>(*index)]);
      }
    } else {
      FSI_CHECK(node.IsMap() || node.IsNull(), origin << ": " << parent_name
                                                      << " holds a value, not keys (got '"
                                                      << node.Scalar() << "')");
      if (node.IsNull()) {
        node = YAML::Node(YAML::NodeType::Map);
      }
      if (last) {
        node[part] = value;
      } else {
        if (!node[part].IsDefined()) {
          node[part] = YAML::Node(YAML::NodeType::Map);
          session.override_origin[here] = origin;
        }
        node.reset(node[part]);
      }
    }
    walked = here;
  }
  session.override_origin[path] = origin;
}

}  // namespace fsi::common::config::detail
