// Benchmarks of the system model (issue goals: importing a 100k-card NASTRAN deck under 2 s;
// modes of a 20k-DOF rotor-and-structure model under 5 s, memory linear in DOFs; the same
// model as a DMIG deck, read sparse).
// Run: build/bench/rubdyn_bench_system  (peak RSS is reported as a counter, in MiB).
#include <benchmark/benchmark.h>
#include <fmt/format.h>
#include <sys/resource.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/elements/node_mass.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/nastran_export.hpp"
#include "rubdyn/io/nastran_import.hpp"

namespace rubdyn {
namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

// A deck of about `cards` cards in small field: a lattice of grids (a third of the cards), CBARs
// between neighbours (a third), CONM2s (a third), one PBAR, MAT1 and SPC1.
std::filesystem::path write_deck(int cards) {
  const auto path = std::filesystem::temp_directory_path() / fmt::format("rubdyn_{}.bdf", cards);
  std::ofstream out(path);
  out << "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\n";
  const int grids = cards / 3;
  for (int g = 1; g <= grids; ++g)
    out << fmt::format("GRID    {:>8}        {:>8.3f}{:>8.3f}{:>8.3f}\n", g, 0.01 * (g % 100),
                       0.01 * ((g / 100) % 100), 0.5 * (g / 10000));
  for (int g = 1; g < grids; ++g)
    out << fmt::format("CBAR    {:>8}      10{:>8}{:>8}      0.      0.      1.\n", g, g, g + 1);
  for (int g = 1; g <= grids; ++g)
    out << fmt::format("CONM2   {:>8}{:>8}            1.-3\n", 100000 + g, g);
  out << "PBAR          10      20    0.01  8.3-6   2.1-6   1.-5\n"
         "MAT1          20  2.1+11              .3   7800.\n"
         "SPC1           1  123456       1\nENDDATA\n";
  return path;
}

void ImportDeck(benchmark::State& state) {
  const auto path = write_deck(static_cast<int>(state.range(0)));
  Index dofs = 0;
  for (auto _ : state) {
    const NastranImport deck = import_nastran_deck(path.string(), UnitSystem::SI);
    dofs = deck.model.dof_count();
    benchmark::DoNotOptimize(dofs);
  }
  state.counters["cards"] = static_cast<double>(state.range(0));
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  std::filesystem::remove(path);
}
BENCHMARK(ImportDeck)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond)->Iterations(1);

// A rotor of 300 nodes (a hollow steel shaft with three disks) in two bearings on a cylindrical
// casing of frame beams: `rings` rings of 32 nodes joined by stringers, masses on every node,
// held at its ends by mounts. About 6 · (300 + 32 rings) DOFs.
RotorModel rotor_in_casing(int rings) {
  const Material steel{"steel", 211e9, 81.2e9, 7810.0};
  const double length = 4.0;
  const int shaft_nodes = 300, around = 32;
  std::vector<Node> n;
  std::vector<std::shared_ptr<const Element>> e;
  for (int i = 0; i < shaft_nodes; ++i) n.push_back({i + 1, length * i / (shaft_nodes - 1)});
  const ShaftSection s{0.2, 0.1};
  const double kappa = cowper_shear_coefficient(s, steel.poisson_ratio());
  for (int i = 0; i + 1 < shaft_nodes; ++i)
    e.push_back(
        std::make_shared<TimoshenkoShaft>(i, i + 1, length / (shaft_nodes - 1), s, steel, kappa));
  for (double at : {0.1, 0.5, 0.9})
    e.push_back(std::make_shared<RigidDisk>(static_cast<Index>(at * (shaft_nodes - 1)),
                                            DiskProperties{200.0, 20.0, 10.0}));
  const auto ring_node = [&](int r, int k) { return shaft_nodes + r * around + k; };
  const double radius = 0.6;
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      const double a = 2 * std::numbers::pi * k / around;
      n.push_back({100000 + r * around + k, length * r / (rings - 1), radius * std::cos(a),
                   radius * std::sin(a)});
    }
  const auto at = [&](Index i) {
    const Node& p = n[static_cast<std::size_t>(i)];
    return Vector3(p.x, p.y, p.z);
  };
  BeamSection skin;
  skin.area = 2e-3;
  skin.i1 = skin.i2 = 4e-7;
  skin.torsion_constant = 8e-7;
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      const Index a = ring_node(r, k), b = ring_node(r, (k + 1) % around);
      e.push_back(std::make_shared<FrameBeam>(a, b, at(a), at(b), Vector3(0, 0, 1), skin, steel));
      if (r + 1 < rings) {
        const Index c = ring_node(r + 1, k);
        e.push_back(std::make_shared<FrameBeam>(a, c, at(a), at(c),
                                                at(a) - Vector3(0, 0, at(a).z()), skin, steel));
      }
      e.push_back(std::make_shared<NodeMass>(
          a, rigid_body_mass(0.5, Eigen::Matrix3d::Identity() * 1e-3, Vector3::Zero())));
    }
  // Bearings from the shaft near its ends to the nearest ring's node below it; mounts at the ends.
  SupportCoefficients bearing;
  bearing.stiffness.diagonal() << 1e8, 1e8, 1e9, 0, 0, 1e6;
  for (int end : {0, 1}) {
    const Index shaft = end == 0 ? 0 : shaft_nodes - 1;
    e.push_back(
        std::make_shared<SpringDamper>(shaft, ring_node(end == 0 ? 0 : rings - 1, 24), bearing));
  }
  SupportCoefficients mount;
  mount.stiffness.diagonal() << 1e8, 1e8, 1e8, 1e7, 1e7, 1e7;
  for (int r : {0, rings - 1})
    for (int k : {0, 16}) e.push_back(std::make_shared<SpringDamper>(ring_node(r, k), mount));
  std::vector<Index> rotor;
  for (int i = 0; i < shaft_nodes; ++i) rotor.push_back(i);
  return RotorModel("rotor in casing", UnitSystem::SI, n, e, NoDamping{},
                    {Spool{"rotor", 1.0, rotor}});
}

void SystemModesAtSpeed(benchmark::State& state) {
  const RotorModel model = rotor_in_casing(static_cast<int>(state.range(0)));
  ModalOptions options;
  options.count = 10;
  for (auto _ : state) {
    const ModalSolver solver(build_linear_system(model), options);
    benchmark::DoNotOptimize(solver.solve(rpm_to_rad_s(3000)));
  }
  state.counters["dofs"] = static_cast<double>(model.dof_count());
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(SystemModesAtSpeed)->Arg(20)->Arg(95)->Unit(benchmark::kMillisecond)->Iterations(1);

// The same model written as a deck of DMIG matrices on all its DOFs (rubdyn export) and read back:
// the import holds a DMIG sparse, so its time and memory grow with the entries, not with the
// square of the DOFs. Then its modes at rest (the deck's matrices are the model at rest).
void DmigDeckModes(benchmark::State& state) {
  const RotorModel model = rotor_in_casing(static_cast<int>(state.range(0)));
  const auto path =
      std::filesystem::temp_directory_path() / fmt::format("rubdyn_dmig_{}.bdf", state.range(0));
  std::ofstream(path) << model_to_bulk_data(model, {});
  ModalOptions options;
  options.count = 10;
  Index dofs = 0;
  for (auto _ : state) {
    const NastranImport deck = import_nastran_deck(path.string(), UnitSystem::SI);
    dofs = deck.model.dof_count();
    const ModalSolver solver(build_linear_system(deck.model), options);
    benchmark::DoNotOptimize(solver.solve(0.0));
  }
  state.counters["dofs"] = static_cast<double>(dofs);
  state.counters["deck_MiB"] = static_cast<double>(std::filesystem::file_size(path)) / 1048576.0;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
  std::filesystem::remove(path);
}
BENCHMARK(DmigDeckModes)->Arg(20)->Arg(95)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace rubdyn

BENCHMARK_MAIN();
