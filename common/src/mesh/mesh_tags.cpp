// Tag lookups by name: a missing tag is a user error that names the mesh and the tags it has.
#include <algorithm>

#include "fsi/common/error.hpp"
#include "fsi/common/mesh.hpp"

namespace fsi::common {
namespace {

template <class Value>
const Value& lookup(const std::map<std::string, Value>& tags, const std::string& name,
                    const char* kind, const std::string& source) {
  const auto it = tags.find(name);
  if (it != tags.end())
    return it->second;
  std::string available;
  for (const auto& [tag, value] : tags) {
    available += (available.empty() ? "" : ", ") + tag;
  }
  FSI_FAIL((source.empty() ? std::string("mesh") : source)
           << ": no " << kind << " named '" << name << "' (the mesh has "
           << (tags.empty() ? std::string("none") : available) << ")");
}

}  // namespace

int Mesh::boundary_tag(const std::string& name) const {
  return lookup(boundary_tags, name, "boundary tag", source);
}

int Mesh::region_tag(const std::string& name) const {
  return lookup(region_tags, name, "region tag", source);
}

std::int32_t Mesh::point(const std::string& name) const {
  return lookup(points, name, "named point", source);
}

std::vector<std::int32_t> Mesh::boundary_nodes(const std::string& name) const {
  const int tag = boundary_tag(name);
  const int npf = nodes_per_facet(cell_type);
  std::vector<std::int32_t> nodes;
  for (std::int32_t f = 0; f < num_facets(); ++f) {
    if (facet_tag[f] == tag)
      nodes.insert(nodes.end(), facet(f), facet(f) + npf);
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace fsi::common
