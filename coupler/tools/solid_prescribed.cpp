// solid-prescribed: a second solid program, written only against the coupler's public header
// (fsi/coupler/solid_coupling.hpp), with no elasticity: its nodes follow a rigid rotation given in
// YAML, and it applies a constant force. It shows that another solid code slots in unchanged.
//
//   solid-prescribed scene.yaml
//
//   dim: 2                      # 2 or 3 (3D: a ring in the plane z = centre z, rotating about z)
//   nodes: 64
//   center: [0.5, 0.5]
//   radius: 0.2
//   angular_velocity: 3.0       # rad per unit time
//   total_force: [0.0, -1.0]    # split equally over the nodes
//   dt: 0.01
//   steps: 5
//   transport: {kind: mpmd, address_file: "", host: 127.0.0.1, port: 0}
//   expect_linear_velocity:     # optional: check u~ = b + step * b_per_step + A x
//     A: [[0.5, -1.25], [2.0, 0.125]]
//     b: [0.1, -0.2]
//     b_per_step: 0.1
//     tolerance: 1e-13
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <vector>

#include "fsi/common/error.hpp"
#include "fsi/common/mpi_utils.hpp"
#include "fsi/coupler/solid_coupling.hpp"
#include "program_support.hpp"

namespace fc = fsi::coupler;

namespace {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void check_keys(const std::string& file, const YAML::Node& map,
                const std::set<std::string>& known) {
  for (const auto& entry : map) {
    const std::string key = entry.first.as<std::string>();
    FSI_CHECK(known.count(key), where(file, entry.first) << ": unknown key '" << key << "'");
  }
}

template <class T>
T required(const std::string& file, const YAML::Node& map, const std::string& key) {
  FSI_CHECK(map[key], where(file, map) << ": missing key '" << key << "'");
  try {
    return map[key].as<T>();
  } catch (const YAML::Exception&) {
    FSI_FAIL(where(file, map[key]) << ": '" << key << "' has the wrong type");
  }
}

std::vector<double> vector_of(const std::string& file, const YAML::Node& map,
                              const std::string& key, int dim) {
  const auto v = required<std::vector<double>>(file, map, key);
  FSI_CHECK(static_cast<int>(v.size()) == dim, where(file, map[key])
                                                   << ": '" << key << "' needs " << dim
                                                   << " values (got " << v.size() << ")");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  return fc::tools::run_program("solid-prescribed", argc, argv, [&](auto& participant) {
    FSI_CHECK(argc == 2, "usage: solid-prescribed scene.yaml");
    const std::string file = argv[1];
    YAML::Node doc;
    try {
      doc = YAML::LoadFile(file);
    } catch (const YAML::Exception& e) {
      FSI_FAIL(file << ": " << e.what());
    }
    check_keys(file, doc,
               {"dim", "nodes", "center", "radius", "angular_velocity", "total_force", "dt",
                "steps", "transport", "expect_linear_velocity"});
    const int dim = required<int>(file, doc, "dim");
    FSI_CHECK(dim == 2 || dim == 3, where(file, doc["dim"]) << ": dim must be 2 or 3");
    const auto n = required<std::int64_t>(file, doc, "nodes");
    const auto center = vector_of(file, doc, "center", dim);
    const auto radius = required<double>(file, doc, "radius");
    const auto omega = required<double>(file, doc, "angular_velocity");
    const auto total = vector_of(file, doc, "total_force", dim);
    const auto dt = required<double>(file, doc, "dt");
    const auto steps = required<int>(file, doc, "steps");
    fc::TransportSettings transport;
    if (const YAML::Node t = doc["transport"]) {
      check_keys(file, t,
                 {"kind", "address_file", "host", "port", "connect_timeout", "exchange_timeout"});
      transport.kind = fc::parse_transport_kind(required<std::string>(file, t, "kind"));
      transport.address_file = t["address_file"].as<std::string>("");
      transport.host = t["host"].as<std::string>(transport.host);
      transport.port = t["port"].as<int>(transport.port);
      transport.connect_timeout = t["connect_timeout"].as<double>(transport.connect_timeout);
      transport.exchange_timeout = t["exchange_timeout"].as<double>(transport.exchange_timeout);
    }

    participant = std::make_unique<fc::Participant>(MPI_COMM_WORLD, fc::Side::solid, transport);
    const MPI_Comm comm = participant->comm();
    const int rank = fsi::common::comm_rank(comm), size = fsi::common::comm_size(comm);
    std::vector<std::int64_t> ids;
    for (std::int64_t id = rank; id < n; id += size) ids.push_back(id);
    fc::SolidCouplingSettings settings;
    settings.program_name = "solid-prescribed";
    settings.shared.set("dt", dt);
    fc::SolidCoupling coupling(*participant, dim, ids, settings);

    const YAML::Node expect = doc["expect_linear_velocity"];
    std::vector<double> x(ids.size() * dim), f(ids.size() * dim), u(ids.size() * dim);
    double worst = 0;
    for (int step = 0; step < steps; ++step) {
      const double angle = omega * dt * step;  // rigid rotation about the centre (z axis in 3D)
      for (std::size_t i = 0; i < ids.size(); ++i) {
        const double phi = 2 * M_PI * static_cast<double>(ids[i]) / static_cast<double>(n) + angle;
        x[i * dim + 0] = center[0] + radius * std::cos(phi);
        x[i * dim + 1] = center[1] + radius * std::sin(phi);
        if (dim == 3)
          x[i * dim + 2] = center[2];
        for (int k = 0; k < dim; ++k) f[i * dim + k] = total[k] / static_cast<double>(n);
      }
      coupling.send(x, f);
      coupling.receive_velocities(u);
      if (!expect)
        continue;
      const auto A = required<std::vector<std::vector<double>>>(file, expect, "A");
      const auto b = vector_of(file, expect, "b", dim);
      const auto per_step = required<double>(file, expect, "b_per_step");
      for (std::size_t i = 0; i < ids.size(); ++i) {
        for (int k = 0; k < dim; ++k) {
          double exact = b[k] + per_step * step;
          for (int j = 0; j < dim; ++j) exact += A.at(k).at(j) * x[i * dim + j];
          worst = std::max(worst, std::abs(u[i * dim + k] - exact));
        }
      }
    }
    coupling.finalize();
    MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, comm);
    if (expect) {
      const auto tolerance = required<double>(file, expect, "tolerance");
      FSI_CHECK(worst <= tolerance, "solid-prescribed: max |u~ - u_expected| = "
                                        << worst << " exceeds the tolerance " << tolerance);
    }
    if (rank == 0) {
      std::printf(
          "solid-prescribed: %d steps, %lld nodes on %d ranks, max |u~ - u_expected| = "
          "%.3g\n",
          steps, static_cast<long long>(n), size, worst);
    }
  });
}
