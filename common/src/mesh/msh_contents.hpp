#pragma once
// Private to the Gmsh reader: what a .msh 4.1 file says, before selection and renumbering.
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "msh_cursor.hpp"

namespace fsi::common::msh {

/// Gmsh element type numbers used by this project (Gmsh reference manual, "MSH file format").
enum GmshElementType : int {
  line2 = 1,
  tri3 = 2,
  tet4 = 4,
  line3 = 8,
  tri6 = 9,
  tet10 = 11,
  point1 = 15,
};

/// Nodes of a Gmsh element type, its dimension and name; false for types this reader does not know.
struct ElementTypeInfo {
  int num_nodes = 0;
  int dim = 0;
  const char* name = "";
};
bool element_type_info(int type, ElementTypeInfo& info);

struct ElementBlock {
  int entity_dim = 0;
  int entity_tag = 0;
  int type = 0;
  int nodes_per_element = 0;
  std::vector<std::uint64_t> nodes;  ///< Gmsh node tags, nodes_per_element per element
  std::string where;                 ///< position of the block header, for errors
  std::size_t num_elements() const { return nodes.size() / nodes_per_element; }
};

using DimTag = std::pair<int, int>;

struct MshContents {
  std::string source;
  std::map<DimTag, std::string> physical_names;         ///< (dim, physical tag) -> name
  std::map<DimTag, std::vector<int>> entity_physicals;  ///< (dim, entity tag) -> physical tags
  std::vector<std::uint64_t> node_tags;                 ///< Gmsh tag of each node read
  std::vector<double> node_xyz;                         ///< 3 coordinates per node read
  std::vector<ElementBlock> element_blocks;
};

/// Parse the sections of a .msh 4.1 file (no selection, no renumbering).
MshContents parse_msh_sections(MshCursor& cursor);

}  // namespace fsi::common::msh
