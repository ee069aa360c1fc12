// Turning a parsed .msh 4.1 file into a Mesh: choice of cells, tagged facets and named points,
// node renumbering and orientation (rules in gmsh_reader.hpp).
#include "fsi/common/gmsh_reader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>

#include "fsi/common/error.hpp"
#include "fsi/common/log.hpp"
#include "msh_contents.hpp"
#include "msh_node_index.hpp"

namespace fsi::common {
namespace {

using msh::ElementBlock;
using msh::MshContents;

const char* entity_kind(int dim) {
  static constexpr std::array<const char*, 4> kinds{"point", "curve", "surface", "volume"};
  return dim >= 0 && dim <= 3 ? kinds[dim] : "entity";
}

std::string type_label(int type) {
  msh::ElementTypeInfo info;
  msh::element_type_info(type, info);
  return "type " + std::to_string(type) + " (" + info.name + ")";
}

struct CellChoice {
  int dim = 0;
  CellType cell_type = CellType::tri3;
  int cell_gmsh_type = 0;
  int facet_gmsh_type = 0;
};

CellChoice choose_cells(const MshContents& in) {
  int top = -1;
  for (const ElementBlock& b : in.element_blocks) {
    if (b.num_elements() > 0)
      top = std::max(top, b.entity_dim);
  }
  FSI_CHECK(top >= 2, in.source << ": no triangles or tetrahedra (the highest element dimension is "
                                << top << "; expected a 2D or 3D mesh)");
  const ElementBlock* first = nullptr;
  for (const ElementBlock& b : in.element_blocks) {
    if (b.entity_dim != top || b.num_elements() == 0)
      continue;
    const bool supported =
        b.type == msh::tri3 || b.type == msh::tri6 || b.type == msh::tet4 || b.type == msh::tet10;
    FSI_CHECK(supported, b.where << ": elements of " << type_label(b.type) << " in "
                                 << entity_kind(b.entity_dim) << " " << b.entity_tag
                                 << ": only triangles (types 2, 9) and tetrahedra (4, 11) can be "
                                    "cells");
    if (first == nullptr)
      first = &b;
    FSI_CHECK(b.type == first->type, b.where << ": mixed cell types: " << type_label(first->type)
                                             << " in " << entity_kind(top) << " "
                                             << first->entity_tag << " and " << type_label(b.type)
                                             << " in " << entity_kind(top) << " " << b.entity_tag
                                             << " (expected one type for all cells)");
  }
  CellChoice c;
  c.dim = top;
  c.cell_gmsh_type = first->type;
  switch (first->type) {
    case msh::tri3:
      c.cell_type = CellType::tri3;
      c.facet_gmsh_type = msh::line2;
      break;
    case msh::tri6:
      c.cell_type = CellType::tri6;
      c.facet_gmsh_type = msh::line3;
      break;
    case msh::tet4:
      c.cell_type = CellType::tet4;
      c.facet_gmsh_type = msh::tri3;
      break;
    default:
      c.cell_type = CellType::tet10;
      c.facet_gmsh_type = msh::tri6;
      break;
  }
  return c;
}

const std::vector<int>& physicals_of(const MshContents& in, int dim, int entity) {
  static const std::vector<int> none;
  const auto it = in.entity_physicals.find({dim, entity});
  return it == in.entity_physicals.end() ? none : it->second;
}

std::string group_name(const MshContents& in, int dim, int tag) {
  const auto it = in.physical_names.find({dim, tag});
  return it == in.physical_names.end() ? std::to_string(tag) : it->second;
}

// Name -> id of every physical group of dimension dim, named or only used by entities.
std::map<std::string, int> groups_of_dimension(const MshContents& in, int dim) {
  std::map<int, std::string> by_id;
  for (const auto& [dim_tag, name] : in.physical_names) {
    if (dim_tag.first == dim)
      by_id[dim_tag.second] = name;
  }
  for (const auto& [dim_tag, physicals] : in.entity_physicals) {
    if (dim_tag.first != dim)
      continue;
    for (int p : physicals) by_id.emplace(p, group_name(in, dim, p));
  }
  std::map<std::string, int> by_name;
  for (const auto& [id, name] : by_id) {
    const auto [it, inserted] = by_name.emplace(name, id);
    FSI_CHECK(inserted, in.source << ": physical groups " << it->second << " and " << id
                                  << " of dimension " << dim << " are both named '" << name
                                  << "' (expected unique names)");
  }
  return by_name;
}

// Elements kept, still in Gmsh node tags.
struct Kept {
  std::vector<std::uint64_t> cells, facets;
  std::vector<int> cell_region, facet_tag;
  std::vector<std::size_t> cell_block_start;  // first cell of each top-dimensional block
  std::map<std::string, std::uint64_t> points;
};

void keep_cells(const MshContents& in, const CellChoice& choice, Kept& kept) {
  for (const ElementBlock& b : in.element_blocks) {
    if (b.entity_dim != choice.dim || b.num_elements() == 0)
      continue;
    const std::vector<int>& groups = physicals_of(in, b.entity_dim, b.entity_tag);
    FSI_CHECK(groups.size() <= 1, b.where << ": " << entity_kind(b.entity_dim) << " "
                                          << b.entity_tag << " belongs to " << groups.size()
                                          << " physical groups (expected at most one: a cell has "
                                             "one region)");
    kept.cell_block_start.push_back(kept.cell_region.size());
    kept.cells.insert(kept.cells.end(), b.nodes.begin(), b.nodes.end());
    kept.cell_region.insert(kept.cell_region.end(), b.num_elements(),
                            groups.empty() ? 0 : groups.front());
  }
  kept.cell_block_start.push_back(kept.cell_region.size());
}

void keep_facets(const MshContents& in, const CellChoice& choice, Kept& kept) {
  for (const ElementBlock& b : in.element_blocks) {
    if (b.entity_dim != choice.dim - 1 || b.num_elements() == 0)
      continue;
    const std::vector<int>& groups = physicals_of(in, b.entity_dim, b.entity_tag);
    if (groups.empty())
      continue;
    FSI_CHECK(b.type == choice.facet_gmsh_type,
              b.where << ": " << entity_kind(b.entity_dim) << " " << b.entity_tag
                      << " (physical group '" << group_name(in, b.entity_dim, groups.front())
                      << "') has elements of " << type_label(b.type) << ", which do not match the "
                      << cell_type_name(choice.cell_type) << " cells (expected "
                      << type_label(choice.facet_gmsh_type) << ")");
    for (int g : groups) {
      kept.facets.insert(kept.facets.end(), b.nodes.begin(), b.nodes.end());
      kept.facet_tag.insert(kept.facet_tag.end(), b.num_elements(), g);
    }
  }
}

void keep_points(const MshContents& in, Kept& kept) {
  std::map<int, std::vector<std::uint64_t>> nodes_of_group;
  for (const ElementBlock& b : in.element_blocks) {
    if (b.entity_dim != 0 || b.type != msh::point1)
      continue;
    for (int g : physicals_of(in, 0, b.entity_tag)) {
      auto& nodes = nodes_of_group[g];
      nodes.insert(nodes.end(), b.nodes.begin(), b.nodes.end());
    }
  }
  for (const auto& [g, nodes] : nodes_of_group) {
    const std::string name = group_name(in, 0, g);
    FSI_CHECK(nodes.size() == 1, in.source << ": physical point group '" << name << "' has "
                                           << nodes.size()
                                           << " points (expected one: a named point is one node)");
    kept.points[name] = nodes.front();
  }
}

// Check that every node of a kept block exists, naming the block when one does not.
void check_nodes_defined(const MshContents& in, const CellChoice& choice,
                         const msh::NodeTagIndex& index) {
  for (const ElementBlock& b : in.element_blocks) {
    const bool kept_kind =
        b.entity_dim == choice.dim ||
        (b.entity_dim == choice.dim - 1 && !physicals_of(in, b.entity_dim, b.entity_tag).empty()) ||
        (b.entity_dim == 0 && !physicals_of(in, 0, b.entity_tag).empty());
    if (!kept_kind)
      continue;
    for (std::uint64_t tag : b.nodes) {
      FSI_CHECK(index.find(tag) >= 0, b.where << ": an element of " << entity_kind(b.entity_dim)
                                              << " " << b.entity_tag << " uses node tag " << tag
                                              << ", which $Nodes does not define");
    }
  }
}

// New index of each node read from the file (-1: unused, dropped): the used nodes, numbered
// 0..n-1 in increasing Gmsh tag.
std::vector<std::int32_t> number_used_nodes(const MshContents& in, const Kept& kept,
                                            const msh::NodeTagIndex& index) {
  std::vector<std::int32_t> new_of_read(in.node_tags.size(), -1);
  auto mark = [&](std::uint64_t tag) { new_of_read[index.find(tag)] = 0; };
  std::for_each(kept.cells.begin(), kept.cells.end(), mark);
  std::for_each(kept.facets.begin(), kept.facets.end(), mark);
  for (const auto& [name, tag] : kept.points) mark(tag);
  std::int32_t next = 0;
  index.for_each_in_tag_order([&](std::size_t position) {
    if (new_of_read[position] == 0)
      new_of_read[position] = next++;
  });
  return new_of_read;
}

std::vector<std::int32_t> renumber(const std::vector<std::uint64_t>& tags,
                                   const msh::NodeTagIndex& index,
                                   const std::vector<std::int32_t>& new_of_read) {
  std::vector<std::int32_t> out(tags.size());
  std::transform(tags.begin(), tags.end(), out.begin(),
                 [&](std::uint64_t t) { return new_of_read[index.find(t)]; });
  return out;
}

void copy_coordinates(const MshContents& in, const std::vector<std::int32_t>& new_of_read,
                      Mesh& mesh) {
  const std::int32_t n = *std::max_element(new_of_read.begin(), new_of_read.end()) + 1;
  mesh.x.resize(static_cast<std::size_t>(n) * mesh.dim);
  double extent = 0, max_abs_z = 0;
  for (std::size_t r = 0; r < new_of_read.size(); ++r) {
    if (new_of_read[r] < 0)
      continue;
    const double* xyz = in.node_xyz.data() + 3 * r;
    for (int k = 0; k < mesh.dim; ++k) mesh.x[new_of_read[r] * mesh.dim + k] = xyz[k];
    extent = std::max({extent, std::abs(xyz[0]), std::abs(xyz[1]), std::abs(xyz[2])});
    max_abs_z = std::max(max_abs_z, std::abs(xyz[2]));
  }
  // Gmsh writes exact zeros for plane surfaces at z = 0; allow only round-off of the model's size
  // (a projection onto the plane) before calling the mesh non-planar.
  FSI_CHECK(mesh.dim == 3 || max_abs_z <= 1e-12 * std::max(extent, 1e-300),
            in.source << ": 2D mesh with nodes off the plane z = 0 (max |z| = " << max_abs_z
                      << "; expected z = 0: the solvers use x and y only)");
}

// Local node permutation that swaps vertices 1 and 2 (and the edge nodes with them), reversing
// the orientation: tri6 edges e01 e12 e20 -> e20 e12 e01; tet10 also swaps e23 and e13.
const std::vector<int>& orientation_flip(CellType type) {
  static const std::vector<int> tri3{0, 2, 1}, tri6{0, 2, 1, 5, 4, 3}, tet4{0, 2, 1, 3},
      tet10{0, 2, 1, 3, 6, 5, 4, 7, 9, 8};
  switch (type) {
    case CellType::tri3: return tri3;
    case CellType::tri6: return tri6;
    case CellType::tet4: return tet4;
    case CellType::tet10: return tet10;
  }
  return tri3;
}

// Signed measure of the vertex simplex of cell c (det of the edge vectors from vertex 0).
double vertex_det(const Mesh& mesh, const std::int32_t* cell) {
  const double* p0 = mesh.node(cell[0]);
  double e[3][3] = {};
  for (int v = 1; v <= mesh.dim; ++v) {
    for (int k = 0; k < mesh.dim; ++k) e[v - 1][k] = mesh.node(cell[v])[k] - p0[k];
  }
  if (mesh.dim == 2)
    return e[0][0] * e[1][1] - e[0][1] * e[1][0];
  return e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
         e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
         e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
}

// Flip every block (entity) whose cells are all negatively oriented (gmsh_reader.hpp).
void orient_blocks(const std::vector<std::size_t>& block_start, Mesh& mesh) {
  const int npc = nodes_per_cell(mesh.cell_type);
  const std::vector<int>& flip = orientation_flip(mesh.cell_type);
  std::size_t flipped = 0;
  for (std::size_t b = 0; b + 1 < block_start.size(); ++b) {
    bool all_negative = block_start[b] < block_start[b + 1];
    for (std::size_t c = block_start[b]; c < block_start[b + 1] && all_negative; ++c) {
      all_negative = vertex_det(mesh, mesh.cells.data() + c * npc) < 0;
    }
    if (!all_negative)
      continue;
    std::vector<std::int32_t> old(npc);
    for (std::size_t c = block_start[b]; c < block_start[b + 1]; ++c) {
      std::int32_t* cell = mesh.cells.data() + c * npc;
      std::copy(cell, cell + npc, old.begin());
      for (int j = 0; j < npc; ++j) cell[j] = old[flip[j]];
    }
    flipped += block_start[b + 1] - block_start[b];
  }
  if (flipped > 0) {
    log::debug(mesh.source, ": reoriented ", flipped, " negatively oriented cells");
  }
}

Mesh build_mesh(const MshContents& in) {
  const CellChoice choice = choose_cells(in);
  Kept kept;
  keep_cells(in, choice, kept);
  keep_facets(in, choice, kept);
  keep_points(in, kept);
  const msh::NodeTagIndex index(in.node_tags, in.source);
  check_nodes_defined(in, choice, index);
  const std::vector<std::int32_t> new_of_read = number_used_nodes(in, kept, index);

  Mesh mesh;
  mesh.source = in.source;
  mesh.dim = choice.dim;
  mesh.cell_type = choice.cell_type;
  copy_coordinates(in, new_of_read, mesh);
  mesh.cells = renumber(kept.cells, index, new_of_read);
  mesh.cell_region = std::move(kept.cell_region);
  mesh.facets = renumber(kept.facets, index, new_of_read);
  mesh.facet_tag = std::move(kept.facet_tag);
  for (const auto& [name, tag] : kept.points) mesh.points[name] = new_of_read[index.find(tag)];
  mesh.region_tags = groups_of_dimension(in, choice.dim);
  mesh.boundary_tags = groups_of_dimension(in, choice.dim - 1);
  orient_blocks(kept.cell_block_start, mesh);
  return mesh;
}

}  // namespace

Mesh parse_gmsh(std::string_view contents, const std::string& source_name) {
  msh::MshCursor cursor(contents, source_name);
  const MshContents parsed = msh::parse_msh_sections(cursor);
  Mesh mesh = build_mesh(parsed);
  log::debug(source_name, ": ", mesh.num_nodes(), " nodes, ", mesh.num_cells(), " ",
             cell_type_name(mesh.cell_type), " cells, ", mesh.num_facets(), " tagged facets");
  return mesh;
}

Mesh read_gmsh(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  FSI_CHECK(file.good(), path.string() << ": cannot open the mesh file (expected a readable .msh)");
  const std::string contents{std::istreambuf_iterator<char>(file),
                             std::istreambuf_iterator<char>()};
  FSI_CHECK(!file.bad(), path.string() << ": read error");
  return parse_gmsh(contents, path.string());
}

}  // namespace fsi::common
