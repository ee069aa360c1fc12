// Section-by-section parsing of .msh 4.1 files (Gmsh reference manual, "MSH file format version
// 4.1"). Each reader checks the counts it is given, so a truncated or inconsistent file stops at
// the first field that does not fit, with its position.
#include <algorithm>
#include <sstream>

#include "msh_contents.hpp"

namespace fsi::common::msh {

bool element_type_info(int type, ElementTypeInfo& info) {
  switch (type) {
    case 1: info = {2, 1, "2-node line"}; return true;
    case 2: info = {3, 2, "3-node triangle"}; return true;
    case 3: info = {4, 2, "4-node quadrangle"}; return true;
    case 4: info = {4, 3, "4-node tetrahedron"}; return true;
    case 5: info = {8, 3, "8-node hexahedron"}; return true;
    case 6: info = {6, 3, "6-node prism"}; return true;
    case 7: info = {5, 3, "5-node pyramid"}; return true;
    case 8: info = {3, 1, "3-node line"}; return true;
    case 9: info = {6, 2, "6-node triangle"}; return true;
    case 10: info = {9, 2, "9-node quadrangle"}; return true;
    case 11: info = {10, 3, "10-node tetrahedron"}; return true;
    case 12: info = {27, 3, "27-node hexahedron"}; return true;
    case 13: info = {18, 3, "18-node prism"}; return true;
    case 14: info = {14, 3, "14-node pyramid"}; return true;
    case 15: info = {1, 0, "point"}; return true;
    case 16: info = {8, 2, "8-node quadrangle"}; return true;
    case 17: info = {20, 3, "20-node hexahedron"}; return true;
    case 18: info = {15, 3, "15-node prism"}; return true;
    case 19: info = {13, 3, "13-node pyramid"}; return true;
    case 20: info = {9, 2, "9-node incomplete triangle"}; return true;
    case 21: info = {10, 2, "10-node triangle"}; return true;
    case 26: info = {4, 1, "4-node line"}; return true;
    case 29: info = {20, 3, "20-node tetrahedron"}; return true;
    default: return false;
  }
}

namespace {

void parse_mesh_format(MshCursor& in) {
  in.expect_line("$MeshFormat");
  const std::string_view header = in.next_line("'4.1 <file-type> <data-size>'");
  std::istringstream fields{std::string(header)};
  std::string version;
  int file_type = -1, data_size = -1;
  fields >> version >> file_type >> data_size;
  if (version != "4.1") {
    in.fail("unsupported .msh version '" + version +
            "' (expected 4.1: export with Mesh.MshFileVersion = 4.1, or gmsh -format msh41)");
  }
  if (!fields || (file_type != 0 && file_type != 1)) {
    in.fail("expected '4.1 <file-type 0 or 1> <data-size>' (got '" + std::string(header) + "')");
  }
  if (file_type == 1) {
    if (data_size != 4 && data_size != 8) {
      in.fail("binary data-size " + std::to_string(data_size) + " (expected 4 or 8)");
    }
    in.set_binary(data_size);
    const std::int32_t one = in.read_raw_int32("the binary endianness check (int 1)");
    if (one != 1) {
      in.fail("binary endianness check reads " + std::to_string(one) +
              " (expected 1: the file was written on a machine of the other byte order)");
    }
  }
  in.expect_line("$EndMeshFormat");
}

void parse_physical_names(MshCursor& in, MshContents& out) {
  // Always text, also in binary files: "dim tag \"name\"" per line.
  const std::string_view count_line = in.next_line("the number of physical names");
  std::size_t count = 0;
  try {
    count = std::stoul(std::string(count_line));
  } catch (const std::exception&) {
    in.fail("expected the number of physical names (got '" + std::string(count_line) + "')");
  }
  for (std::size_t i = 0; i < count; ++i) {
    const std::string_view line = in.next_line("'dim tag \"name\"'");
    std::istringstream fields{std::string(line)};
    int dim = -1, tag = 0;
    fields >> dim >> tag;
    const std::size_t open = line.find('"');
    const std::size_t close = line.rfind('"');
    if (!fields || dim < 0 || dim > 3 || open == std::string_view::npos || close <= open) {
      in.fail("expected 'dim tag \"name\"' (got '" + std::string(line) + "')");
    }
    out.physical_names[{dim, tag}] = std::string(line.substr(open + 1, close - open - 1));
  }
  in.expect_line("$EndPhysicalNames");
}

// One entity record of $Entities: points have coordinates, the others a bounding box and a list of
// bounding entities.
void parse_entity(MshCursor& in, int dim, MshContents& out) {
  const int tag = in.read_int("entity tag");
  const int num_coordinates = dim == 0 ? 3 : 6;
  for (int k = 0; k < num_coordinates; ++k) in.read_double("entity coordinate");
  const std::uint64_t num_physicals = in.read_size("number of physical tags");
  std::vector<int>& physicals = out.entity_physicals[{dim, tag}];
  for (std::uint64_t i = 0; i < num_physicals; ++i) {
    physicals.push_back(in.read_int("physical tag"));
  }
  if (dim > 0) {
    const std::uint64_t num_bounding = in.read_size("number of bounding entities");
    for (std::uint64_t i = 0; i < num_bounding; ++i) in.read_int("bounding entity tag");
  }
}

void parse_entities(MshCursor& in, MshContents& out) {
  std::uint64_t counts[4];
  for (auto& c : counts) c = in.read_size("number of entities");
  for (int dim = 0; dim < 4; ++dim) {
    for (std::uint64_t i = 0; i < counts[dim]; ++i) parse_entity(in, dim, out);
  }
  in.expect_line("$EndEntities");
}

void parse_nodes(MshCursor& in, MshContents& out) {
  const std::uint64_t num_blocks = in.read_size("number of node blocks");
  const std::uint64_t num_nodes = in.read_size("number of nodes");
  in.read_size("minimum node tag");
  in.read_size("maximum node tag");
  // The declared count is only a hint until the nodes are read: a corrupt or hostile file may
  // declare 2^60 of them (found by fuzzing), so reserve no more than the bytes left could hold.
  const std::uint64_t plausible = std::min<std::uint64_t>(num_nodes, in.remaining() / 4);
  out.node_tags.reserve(plausible);
  out.node_xyz.reserve(3 * plausible);
  for (std::uint64_t b = 0; b < num_blocks; ++b) {
    in.read_int("node block entity dimension");
    in.read_int("node block entity tag");
    const int parametric = in.read_int("node block parametric flag");
    const std::uint64_t n = in.read_size("number of nodes in the block");
    for (std::uint64_t i = 0; i < n; ++i) out.node_tags.push_back(in.read_size("node tag"));
    for (std::uint64_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) out.node_xyz.push_back(in.read_double("node coordinate"));
      if (parametric != 0) {
        // Parametric coordinates (u [v]) follow: their number is the entity dimension, but the
        // reader does not need them; refuse rather than guess.
        in.fail("parametric node coordinates are not supported (save without Mesh.SaveParametric)");
      }
    }
  }
  if (out.node_tags.size() != num_nodes) {
    in.fail("$Nodes announced " + std::to_string(num_nodes) + " nodes but its blocks hold " +
            std::to_string(out.node_tags.size()));
  }
  in.expect_line("$EndNodes");
}

void parse_elements(MshCursor& in, MshContents& out) {
  const std::uint64_t num_blocks = in.read_size("number of element blocks");
  const std::uint64_t num_elements = in.read_size("number of elements");
  in.read_size("minimum element tag");
  in.read_size("maximum element tag");
  std::uint64_t read = 0;
  for (std::uint64_t b = 0; b < num_blocks; ++b) {
    ElementBlock block;
    block.entity_dim = in.read_int("element block entity dimension");
    block.where = in.where();
    block.entity_tag = in.read_int("element block entity tag");
    block.type = in.read_int("element type");
    ElementTypeInfo info;
    if (!element_type_info(block.type, info)) {
      in.fail("unknown element type " + std::to_string(block.type));
    }
    // The entity's dimension is the file's word, the type's is fixed: a block that disagrees (a
    // tetrahedron on a "4-dimensional" entity, found by fuzzing) would set the mesh's dimension,
    // and with it every coordinate index, from a number nothing else checks.
    if (block.entity_dim != info.dim) {
      in.fail("element block of " + std::string(info.name) + "s on an entity of dimension " +
              std::to_string(block.entity_dim) + " (expected " + std::to_string(info.dim) +
              ", the dimension of its element type)");
    }
    block.nodes_per_element = info.num_nodes;
    const std::uint64_t n = in.read_size("number of elements in the block");
    block.nodes.reserve(std::min<std::uint64_t>(n * info.num_nodes, in.remaining()));
    for (std::uint64_t e = 0; e < n; ++e) {
      in.read_size("element tag");
      for (int j = 0; j < info.num_nodes; ++j)
        block.nodes.push_back(in.read_size("element node tag"));
    }
    read += n;
    out.element_blocks.push_back(std::move(block));
  }
  if (read != num_elements) {
    in.fail("$Elements announced " + std::to_string(num_elements) +
            " elements but its blocks hold " + std::to_string(read));
  }
  in.expect_line("$EndElements");
}

}  // namespace

MshContents parse_msh_sections(MshCursor& in) {
  MshContents out;
  out.source = in.source();
  parse_mesh_format(in);
  bool have_nodes = false, have_elements = false;
  while (!in.at_end()) {
    const std::string_view marker = in.next_line("a section such as $Nodes");
    if (marker.empty() || marker.front() != '$') {
      in.fail("expected a section marker such as '$Nodes' (got '" +
              std::string(marker.substr(0, 40)) + "')");
    }
    const std::string_view name = marker.substr(1);
    if (name == "PhysicalNames") {
      parse_physical_names(in, out);
    } else if (name == "Entities") {
      parse_entities(in, out);
    } else if (name == "PartitionedEntities") {
      in.fail(
          "partitioned .msh files are not supported (write the mesh unpartitioned: "
          "the solvers partition it themselves)");
    } else if (name == "Nodes") {
      parse_nodes(in, out);
      have_nodes = true;
    } else if (name == "Elements") {
      parse_elements(in, out);
      have_elements = true;
    } else {
      in.skip_section(name);  // $Periodic, $NodeData, ...: not needed here
    }
  }
  if (!have_nodes || !have_elements) {
    in.fail(std::string("the file has no ") + (have_nodes ? "$Elements" : "$Nodes") +
            " section (truncated, or not a mesh file)");
  }
  return out;
}

}  // namespace fsi::common::msh
