// mirror-msh IN.msh OUT.msh H: the exact mirror image of a 2D Gmsh 4.1 ASCII mesh about the line
// y = H/2. Every node's y becomes H - y, and every cell's node order is reversed so that cells
// stay counter-clockwise (tri3, tri6, line2, line3; points are kept), so the mirrored mesh has
// the same connectivity and orientation convention as IN. Entity points and bounding boxes are
// reflected too. Used by the mirror-symmetry test (tests/fsi/fsi_program_test.cpp) and
// bench/fsi/mirror.sh: on the mirrored meshes a mirror-symmetric scheme must give the mirrored
// solution.
#include <charconv>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::istringstream is(line);
  return std::vector<std::string>(std::istream_iterator<std::string>(is), {});
}

std::string join(const std::vector<std::string>& f) {
  std::string s;
  for (const auto& x : f) s += x + " ";
  return s;
}

/// Node order of the mirror image of a cell of Gmsh type `type` (f: its tag, then its nodes).
std::vector<std::string> reversed_cell(int type, const std::vector<std::string>& f) {
  switch (type) {
    case 2:  // tri3
      return {f.at(0), f.at(1), f.at(3), f.at(2)};
    case 9:  // tri6: v0 v1 v2 e01 e12 e20 -> v0 v2 v1 e20 e12 e01
      return {f.at(0), f.at(1), f.at(3), f.at(2), f.at(6), f.at(5), f.at(4)};
    case 1:  // line2
      return {f.at(0), f.at(2), f.at(1)};
    case 8:  // line3: v0 v1 mid
      return {f.at(0), f.at(2), f.at(1), f.at(3)};
    case 15:  // point
      return f;
    default:
      throw std::runtime_error("element type " + std::to_string(type) +
                               " (expected 1, 2, 8, 9 or 15: a 2D mesh)");
  }
}

std::string mirrored(const std::vector<std::string>& lines, double H) {
  std::ostringstream out;
  auto reflect = [&](const std::string& y) {  // the shortest text that reads back exactly
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, H - std::stod(y)).ptr;
    return std::string(text, end);
  };
  std::size_t i = 0;
  auto next = [&] {
    if (i >= lines.size())
      throw std::runtime_error("the file ends inside a section");
    return lines[i++];
  };
  auto copy = [&] {  // the next line, written unchanged: its fields
    const std::string line = next();
    out << line << "\n";
    return fields(line);
  };
  while (i < lines.size()) {
    const std::string line = next();
    out << line << "\n";
    if (line == "$MeshFormat") {
      const auto format = copy();
      if (format.size() < 2 || format[0].rfind("4.1", 0) != 0 || format[1] != "0")
        throw std::runtime_error("expected an ASCII mesh of format 4.1");
    } else if (line == "$Entities") {
      const auto n = copy();
      const int points = std::stoi(n.at(0));
      const int others = std::stoi(n.at(1)) + std::stoi(n.at(2)) + std::stoi(n.at(3));
      for (int k = 0; k < points; ++k) {
        auto f = fields(next());
        f.at(2) = reflect(f.at(2));
        out << join(f) << "\n";
      }
      for (int k = 0; k < others; ++k) {  // tag, then the box: min x y z, max x y z
        auto f = fields(next());
        const std::string min_y = reflect(f.at(5)), max_y = reflect(f.at(2));
        f[2] = min_y;
        f[5] = max_y;
        out << join(f) << "\n";
      }
    } else if (line == "$Nodes") {
      const int blocks = std::stoi(copy().at(0));
      for (int b = 0; b < blocks; ++b) {
        const auto f = copy();
        if (f.at(2) != "0")
          throw std::runtime_error("parametric nodes are not handled");
        const int n = std::stoi(f.at(3));
        for (int k = 0; k < n; ++k) out << next() << "\n";  // the tags
        for (int k = 0; k < n; ++k) {
          auto xyz = fields(next());
          xyz.at(1) = reflect(xyz.at(1));
          out << join(xyz) << "\n";
        }
      }
    } else if (line == "$Elements") {
      const int blocks = std::stoi(copy().at(0));
      for (int b = 0; b < blocks; ++b) {
        const auto block = copy();
        const int type = std::stoi(block.at(2));
        const int n = std::stoi(block.at(3));
        for (int k = 0; k < n; ++k) out << join(reversed_cell(type, fields(next()))) << "\n";
      }
    }
  }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: mirror-msh IN.msh OUT.msh H   (reflects about y = H/2)\n";
    return 2;
  }
  const std::string in_name = argv[1], out_name = argv[2];
  try {
    const double H = std::stod(argv[3]);
    std::ifstream in(in_name);
    if (!in)
      throw std::runtime_error("cannot open it");
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    if (lines.empty())
      throw std::runtime_error("it is empty");
    const std::string text = mirrored(lines, H);
    std::ofstream out(out_name);
    out << text;
    if (!out)
      throw std::runtime_error("cannot write " + out_name);
  } catch (const std::exception& e) {
    std::cerr << "mirror-msh: " << in_name << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
