// A rotor along global x or y, or along a skew direction (`rotor_axis`): the model works in its
// rotor frame and reads and writes the global one. The reference rotor turned onto x and y must
// run a blade-out with rubs, gravity and loads exactly as along z, and write the same results
// under the global names; turned onto a skew axis, the same run to round-off, its results turned
// by the frame's rotation.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/interface_loads.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/nastran_export.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/io/transient_output.hpp"
#include "rubdyn/model/assembly.hpp"
#include "rubdyn/model/blade_release.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/study/study.hpp"
#include "rubdyn/study/study_parameters.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The reference rotor along `frame`'s axis: its nodes' axial coordinate under that key (aligned),
// or each node placed at z·axis (skew).
std::string reference_rotor(const RotorFrame& frame) {
  std::string text = read_text(fs::path(RUBDYN_EXAMPLES_DIR) / "reference_rotor/rotor.toml");
  if (frame.aligned() == RotorAxis::Z) return text;
  const std::string key = frame.aligned() ? frame.name() : "";
  for (std::size_t at = text.find("\nz = "); at != std::string::npos;) {
    std::string line = key + text.substr(at + 2, text.find('\n', at + 1) - at - 2);
    if (key.empty()) {
      const Eigen::Vector3d p = std::stod(line.substr(3)) * frame.axis();
      line = fmt::format("x = {:.17g}\ny = {:.17g}\nz = {:.17g}", p.x(), p.y(), p.z());
    }
    text.replace(at + 1, text.find('\n', at + 1) - at - 1, line);
    at = text.find("\nz = ", at + 1 + line.size());
  }
  const Eigen::Vector3d a = frame.axis();
  const std::string axis = key.empty()
                               ? fmt::format("[{:.17g}, {:.17g}, {:.17g}]", a.x(), a.y(), a.z())
                               : fmt::format("\"{}\"", key);
  const std::size_t name_end = text.find('\n', text.find("name = "));
  return text.insert(name_end + 1, fmt::format("rotor_axis = {}\n", axis));
}

// A blade-out at 6000 rpm with a radial-gap rub, gravity, a lateral load and a gap element on
// the clamp node. Each direction and DOF is given in the rotor frame (`v`, `dof`) and written
// globally, so that the study along every axis is the same.
std::string blade_out(const RotorFrame& axis) {
  const auto v = [axis](double x, double y, double z) {
    const Eigen::Vector3d g = axis.to_global(Eigen::Vector3d(x, y, z));
    return fmt::format("[{:.17g}, {:.17g}, {:.17g}]", g.x(), g.y(), g.z());
  };
  const auto dof = [axis](Dof d) { return axis.dof_name(d); };
  return fmt::format(
      "title = \"turned\"\n[model]\nfile = \"rotor.toml\"\n[damping]\nmodel = \"structural\"\n"
      "g = 0.02\n[speed]\nprofile = \"constant\"\nrpm = 6000.0\n"
      "[[unbalance]]\nnode = 1\namount = 0.2\n"
      "[[load]]\nnode = 1\ndof = \"{}\"\nvalue = 300.0\n"
      "[[load]]\nnode = 1\ndof = \"{}\"\nvalue = 50.0\n"
      "[gravity]\nvector = {}\n"
      "[[interaction]]\ntype = \"radial_gap\"\nname = \"casing\"\nnode = 1\nclearance = 0.05\n"
      "stiffness = 5.0e5\n"
      "[[interaction]]\ntype = \"gap_element\"\nname = \"stop\"\nnode = 2\ndirection = {}\n"
      "opening = 0.01\nclosed_stiffness = 1.0e6\n"
      "[transient]\nduration = 0.03\ntime_step = 1.0e-5\n"
      "[output]\nprobes = [1, 3]\nevery = 5\ninterface_loads = [\"clamp\", \"casing\"]\n",
      dof(Dof::Uy), dof(Dof::Uz), v(0, -386.088, 0), v(0.6, 0.8, 0));
}

class RotorAxisRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("rubdyn-rotor-axis-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  Study study(const RotorFrame& axis) {
    const fs::path d = dir / (axis.is_skew() ? std::string("skew") : axis.name());
    fs::create_directories(d);
    std::ofstream(d / "rotor.toml") << reference_rotor(axis);
    std::ofstream(d / "study.toml") << blade_out(axis);
    return read_study_file((d / "study.toml").string());
  }
  fs::path dir;
};

// The CSV's columns by name, and its last row.
std::map<std::string, double> last_row(const std::string& csv) {
  std::vector<std::string> names, values;
  std::stringstream lines(csv);
  std::string header, line, last;
  std::getline(lines, header);
  while (std::getline(lines, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> out;
  std::stringstream h(header), r(last);
  std::string name, value;
  while (std::getline(h, name, ',') && std::getline(r, value, ',')) out[name] = std::stod(value);
  return out;
}

// Each interface load's DAREA (grid, component) and the numbers of its TABLED1.
std::map<std::pair<int, int>, std::string> interface_tables(const std::string& bdf) {
  std::map<std::pair<int, int>, std::string> out;
  for (std::size_t at = bdf.find("\nDAREA"); at != std::string::npos;) {
    std::istringstream card(bdf.substr(at + 6, 32));
    int id = 0, grid = 0, component = 0;
    card >> id >> grid >> component;
    const std::size_t table = bdf.find("\n*       ", bdf.find("\nTABLED1*", at) + 1);
    const std::size_t next = bdf.find("\nDAREA", at + 1);
    const std::size_t end = std::min({next, bdf.find("\n$", table), bdf.find("\nDLOAD", table)});
    out[{grid, component}] = bdf.substr(table, end - table);
    at = next;
  }
  return out;
}

// A TABLED1's values (every second number of its x, y pairs), in NASTRAN's real form.
std::vector<double> table_values(const std::string& table) {
  std::vector<double> numbers;
  std::istringstream lines(table);
  std::string line;
  while (std::getline(lines, line))
    for (std::size_t at = 8; at < line.size(); at += 16) {
      std::string field = line.substr(at, 16);
      field.erase(field.find_last_not_of(' ') + 1);
      field.erase(0, field.find_first_not_of(' '));
      if (field.empty() || field == "ENDT") continue;
      // 1.234+5 → 1.234e+5
      const std::size_t sign = field.find_last_of("+-");
      if (sign != std::string::npos && sign > 0 && field[sign - 1] != 'e' && field[sign - 1] != 'E')
        field = field.substr(0, sign) + 'e' + field.substr(sign);
      numbers.push_back(std::stod(field));
    }
  std::vector<double> values;
  for (std::size_t k = 1; k < numbers.size(); k += 2) values.push_back(numbers[k]);
  return values;
}

// The global axis (0 x, 1 y, 2 z) that rotor-frame axis k of an aligned frame is.
int global_index(RotorAxis axis, int k) {
  const Eigen::Vector3d e = RotorFrame(axis).rotation().col(k);
  return e.x() == 1.0 ? 0 : e.y() == 1.0 ? 1 : 2;
}

TEST_F(RotorAxisRun, TheReferenceRotorAlongXOrYRunsAsAlongZAndWritesTheGlobalFrame) {
  const Study sz = study(RotorAxis::Z);
  const TransientResult rz = run(sz);
  ASSERT_EQ(rz.status, TransientResult::Status::Completed);
  const double peak = rz.probe_displacement[0].cwiseAbs().maxCoeff();
  ASSERT_GT(peak, 0.05);  // the rub is reached
  TransientOutputFolder(sz, dir / "out_z").write(rz, {false});
  const auto probes_z = last_row(read_text(dir / "out_z" / "probes.csv"));
  const auto supports_z = last_row(read_text(dir / "out_z" / "supports.csv"));
  const auto tables_z = interface_tables(interface_loads_bulk(sz, rz));
  for (RotorAxis axis : {RotorAxis::X, RotorAxis::Y}) {
    SCOPED_TRACE(std::string(to_string(axis)));
    const Study st = study(axis);
    ASSERT_EQ(st.model->rotor_frame().aligned(), axis);
    // The same model in the rotor frame: the same matrices, the same run.
    const AssembledMatrices a = assemble(*sz.model), b = assemble(*st.model);
    EXPECT_EQ(SparseMatrix(a.stiffness - b.stiffness).norm(), 0.0);
    EXPECT_EQ(SparseMatrix(a.gyroscopic - b.gyroscopic).norm(), 0.0);
    const TransientResult rt = run(st);
    ASSERT_EQ(rt.status, TransientResult::Status::Completed);
    ASSERT_EQ(rt.time.size(), rz.time.size());
    for (std::size_t p = 0; p < rz.probe_displacement.size(); ++p)
      EXPECT_LE((rt.probe_displacement[p] - rz.probe_displacement[p]).cwiseAbs().maxCoeff(),
                1e-12 * peak);

    // The files name the global axes: the rotor frame's x, y, z are global (y, z, x) along x.
    TransientOutputFolder(st, dir / "out").write(rt, {false});
    const auto probes = last_row(read_text(dir / "out" / "probes.csv"));
    const auto supports = last_row(read_text(dir / "out" / "supports.csv"));
    for (int d = 0; d < kDofsPerNode; ++d) {
      const auto kind = static_cast<Dof>(d);
      const std::string local(dof_name(kind)), global(RotorFrame(axis).dof_name(kind));
      for (int node : {1, 3}) {
        const std::string key = fmt::format("node{}_{}_", node, global);
        const std::string key_z = fmt::format("node{}_{}_", node, local);
        const std::string unit = d < 3 ? "in" : "rad";
        EXPECT_DOUBLE_EQ(probes.at(key + unit), probes_z.at(key_z + unit)) << key;
      }
      const char* force = "fffmmm";
      const std::string f = fmt::format("clamp_{}{}_", force[d], global.substr(1));
      const std::string fz = fmt::format("clamp_{}{}_", force[d], local.substr(1));
      const std::string unit = d < 3 ? "lbf" : "lbf*in";
      EXPECT_DOUBLE_EQ(supports.at(f + unit), supports_z.at(fz + unit)) << f;
    }
    // A key path names the gravity vector's global components, as the file does.
    EXPECT_DOUBLE_EQ(
        study_value(st, "gravity.vector[" + std::to_string(global_index(axis, 1) + 1) + "]"),
        -386.088);
    Study edited = st;
    set_study_value(edited, "gravity.vector[" + std::to_string(global_index(axis, 2) + 1) + "]",
                    5.0);
    EXPECT_EQ(edited.loads.gravity.z(), 5.0);  // the rotor frame's z: along the rotor
    // The radial displacement is about the rotor's axis, whichever it is.
    EXPECT_DOUBLE_EQ(probes.at("node1_radial_in"), probes_z.at("node1_radial_in"));
    // interface_loads.bdf: each load on its global component, the same history.
    const auto tables = interface_tables(interface_loads_bulk(st, rt));
    ASSERT_EQ(tables.size(), tables_z.size());
    for (const auto& [key, numbers] : tables_z) {
      const int global =
          static_cast<int>(*global_dof_kind(axis, static_cast<Dof>(key.second - 1))) + 1;
      ASSERT_TRUE(tables.count({key.first, global})) << key.first << " " << global;
      EXPECT_TRUE(tables.at({key.first, global}) == numbers) << key.first << " " << global;
    }
  }
}

std::string model_error(const std::string& text) {
  try {
    read_model_string(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// An engine axis as airframe coordinates give it: 3° of toe-in about z, 2° of pitch.
RotorFrame skew_frame() {
  const double toe = 3.0 * std::numbers::pi / 180, pitch = 2.0 * std::numbers::pi / 180;
  return *RotorFrame::along(Eigen::Vector3d(std::cos(pitch) * std::cos(toe),
                                            std::cos(pitch) * std::sin(toe), std::sin(pitch)));
}

// The six columns of a node's history or row (rotor frame) in the global frame.
Eigen::Matrix<double, 1, 6> turned(const RotorFrame& f, const Eigen::Matrix<double, 1, 6>& row) {
  Eigen::Matrix<double, 1, 6> out;
  out.head<3>() = (f.rotation() * row.head<3>().transpose()).transpose();
  out.tail<3>() = (f.rotation() * row.tail<3>().transpose()).transpose();
  return out;
}

// The same blade-out with the rotor along a skew axis: every node placed along it from global
// coordinates, the loads on the rotor frame's primed DOFs, the gravity and gap direction
// turned. The model in its rotor frame is the z one to round-off (positions pass through the
// turn and back: 1e-13 of the matrices), so the run is the same to round-off, and each file's
// global columns are the z run's turned by R.
TEST_F(RotorAxisRun, TheReferenceRotorAlongASkewAxisRunsAsAlongZTurned) {
  const RotorFrame frame = skew_frame();
  ASSERT_TRUE(frame.is_skew());
  const Study sz = study(RotorAxis::Z);
  const Study st = study(frame);
  ASSERT_TRUE(st.model->rotor_frame().is_skew());
  EXPECT_LE((st.model->rotor_frame().rotation() - frame.rotation()).cwiseAbs().maxCoeff(), 1e-15);
  const AssembledMatrices a = assemble(*sz.model), b = assemble(*st.model);
  EXPECT_LE(SparseMatrix(a.stiffness - b.stiffness).norm(), 1e-13 * a.stiffness.norm());
  EXPECT_LE(SparseMatrix(a.mass - b.mass).norm(), 1e-13 * a.mass.norm());
  EXPECT_LE(SparseMatrix(a.gyroscopic - b.gyroscopic).norm(), 1e-13 * a.gyroscopic.norm());

  const TransientResult rz = run(sz), rt = run(st);
  ASSERT_EQ(rz.status, TransientResult::Status::Completed);
  ASSERT_EQ(rt.status, TransientResult::Status::Completed);
  ASSERT_EQ(rt.time.size(), rz.time.size());
  const double peak = rz.probe_displacement[0].cwiseAbs().maxCoeff();
  ASSERT_GT(peak, 0.05);  // the rub is reached
  // Round-off of 1e-13 in the matrices, through a run with contact: 1e-8 of the peak.
  for (std::size_t p = 0; p < rz.probe_displacement.size(); ++p)
    EXPECT_LE((rt.probe_displacement[p] - rz.probe_displacement[p]).cwiseAbs().maxCoeff(),
              1e-8 * peak);

  TransientOutputFolder(sz, dir / "out_z").write(rz, {false});
  TransientOutputFolder(st, dir / "out_skew").write(rt, {false});
  const auto probes_z = last_row(read_text(dir / "out_z" / "probes.csv"));
  const auto probes = last_row(read_text(dir / "out_skew" / "probes.csv"));
  const auto supports_z = last_row(read_text(dir / "out_z" / "supports.csv"));
  const auto supports = last_row(read_text(dir / "out_skew" / "supports.csv"));
  const char* names[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  const char* loads[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  for (int node : {1, 3}) {
    Eigen::Matrix<double, 1, 6> z, t;
    for (int d = 0; d < 6; ++d) {
      const std::string key = fmt::format("node{}_{}_{}", node, names[d], d < 3 ? "in" : "rad");
      z[d] = probes_z.at(key);
      t[d] = probes.at(key);
    }
    EXPECT_LE((t - turned(frame, z)).cwiseAbs().maxCoeff(), 1e-8 * peak) << node;
  }
  Eigen::Matrix<double, 1, 6> fz, ft;
  for (int d = 0; d < 6; ++d) {
    const std::string key = fmt::format("clamp_{}_{}", loads[d], d < 3 ? "lbf" : "lbf*in");
    fz[d] = supports_z.at(key);
    ft[d] = supports.at(key);
  }
  EXPECT_LE((ft - turned(frame, fz)).cwiseAbs().maxCoeff(), 1e-7 * fz.cwiseAbs().maxCoeff());
  EXPECT_NEAR(probes.at("node1_radial_in"), probes_z.at("node1_radial_in"), 1e-8 * peak);
  // The rotor frame's own names where the columns are its own: the gyroscopic moments, the
  // all-DOF layout.
  const std::string interactions = read_text(dir / "out_skew" / "interactions.csv");
  EXPECT_NE(interactions.find("casing_gyro_mx'_lbf*in"), std::string::npos);
  // interface_loads.bdf: the clamp's load on its six global components, the z run's turned by R
  // at every time (its 13 digits, and the run's 1e-8).
  const auto tables = interface_tables(interface_loads_bulk(st, rt));
  const auto tables_z = interface_tables(interface_loads_bulk(sz, rz));
  std::vector<std::vector<double>> z(6), t(6);
  for (int c = 1; c <= 6; ++c) {
    ASSERT_TRUE(tables.count({6, c})) << c;
    t[static_cast<std::size_t>(c - 1)] = table_values(tables.at({6, c}));
    if (tables_z.count({6, c}))
      z[static_cast<std::size_t>(c - 1)] = table_values(tables_z.at({6, c}));
  }
  double scale = 0.0;
  for (const auto& v : z)
    for (double x : v) scale = std::max(scale, std::abs(x));
  ASSERT_GT(scale, 0.0);
  ASSERT_GT(t[0].size(), 100u);  // the recorded times
  for (std::size_t i = 0; i < t[0].size(); ++i) {
    Eigen::Matrix<double, 1, 6> load_z = Eigen::Matrix<double, 1, 6>::Zero(), load_t;
    for (std::size_t c = 0; c < 6; ++c) {
      if (!z[c].empty()) load_z[static_cast<Index>(c)] = z[c].at(i);
      load_t[static_cast<Index>(c)] = t[c].at(i);
    }
    EXPECT_LE((load_t - turned(frame, load_z)).cwiseAbs().maxCoeff(), 1e-7 * scale) << i;
  }

  // The gravity key path names the global components; a set one stays global.
  EXPECT_NEAR(study_value(st, "gravity.vector[2]"), -386.088 * frame.rotation()(1, 1),
              1e-12 * 386.088);
  Study edited = st;
  set_study_value(edited, "gravity.vector[3]", 5.0);
  EXPECT_NEAR(frame.to_global(edited.loads.gravity).z(), 5.0, 1e-12);
  EXPECT_NEAR(study_value(edited, "gravity.vector[3]"), 5.0, 1e-12);

  // Modes at speed: the same frequencies and whirls. The matrices agree to 1e-13 of their norm,
  // which the clamp's rigid springs set (1e4 to 1e5 times the shaft's): 1e-8 of a frequency.
  ModalOptions o;
  o.count = 8;
  const ModalResult mz = ModalSolver(build_linear_system(*sz.model), o).solve(314.159);
  const ModalResult mt = ModalSolver(build_linear_system(*st.model), o).solve(314.159);
  ASSERT_EQ(mt.modes.size(), mz.modes.size());
  for (std::size_t k = 0; k < mz.modes.size(); ++k) {
    EXPECT_NEAR(mt.modes[k].natural_frequency, mz.modes[k].natural_frequency,
                1e-8 * mz.modes[k].natural_frequency);
    EXPECT_EQ(mt.modes[k].whirl, mz.modes[k].whirl) << k;
  }
}

// A skew model's fixed DOFs are the rotor frame's, primed or as a whole global triplet. Its deck
// gives every grid the rotor frame as CD, and reads back as the same matrices in the global
// frame, B K Bᵀ, and the same modes. (Its TOML is checked with a skew deck's: the writer writes
// imported models.)
TEST(RotorAxis, ASkewModelExportsInItsFrame) {
  const RotorFrame frame = skew_frame();
  std::string text = reference_rotor(frame);
  text += "\n[[fixed]]\nnodes = [6]\ndofs = [\"uz'\", \"rz'\"]\n";
  text += "\n[[fixed]]\nnodes = [5]\ndofs = [\"ux\", \"uy\", \"uz\"]\n";  // a whole triplet
  const RotorModel model = read_model_string(text, "skew.toml");
  EXPECT_EQ(model.describe_dof(global_dof(5, Dof::Uz)), "node 6 uz'");
  EXPECT_TRUE(model.is_fixed(global_dof(5, Dof::Uz)) && model.is_fixed(global_dof(5, Dof::Rz)));
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz}) EXPECT_TRUE(model.is_fixed(global_dof(4, d)));
  const std::string bdf = model_to_bulk_data(model);
  EXPECT_NE(bdf.find("CORD2R*"), std::string::npos) << bdf.substr(0, 2000);
  const NastranImport deck = import_nastran_string(bdf, "skew.bdf", UnitSystem::InLbfS);
  EXPECT_EQ(deck.model.rotor_frame(), RotorFrame(RotorAxis::Z));  // no rotor cards: global DOFs
  const SparseMatrix turn = node_rotations(frame, model.dof_count() / kDofsPerNode);
  const LinearRotorSystem sys = build_linear_system(model);
  const SparseMatrix k_global = turn * sys.stiffness_at(0.0) * SparseMatrix(turn.transpose());
  const AssembledMatrices md = assemble(deck.model);
  // A large field holds 13 digits, of the DMIG's entries and of the CORD2R's directions: 1e-11.
  EXPECT_LE(SparseMatrix(md.stiffness - k_global).norm(), 1e-11 * k_global.norm());
  // The SPCs on the grids' CD components: node 5's whole triplet is held in any frame; node 6's
  // uz' and rz' are skew to the deck's global DOFs, so they are held as constraints n·u = 0.
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz}) EXPECT_TRUE(deck.model.is_fixed(global_dof(4, d)));
  const auto& dependent = deck.model.dependent_dofs();
  EXPECT_EQ(std::count_if(dependent.begin(), dependent.end(),
                          [](Index d) { return d / kDofsPerNode == 5; }),
            2);
  // So the deck's modes (at rest: its DMIG is the model at rest) are the model's, to 1e-8 as
  // above (the rigid clamp sets the matrices' norm).
  ModalOptions o;
  o.count = 6;
  const ModalResult ours = ModalSolver(sys, o).solve(0.0);
  const ModalResult theirs = ModalSolver(build_linear_system(deck.model), o).solve(0.0);
  ASSERT_EQ(theirs.modes.size(), ours.modes.size());
  for (std::size_t k = 0; k < ours.modes.size(); ++k)
    EXPECT_NEAR(theirs.modes[k].natural_frequency, ours.modes[k].natural_frequency,
                1e-8 * ours.modes[k].natural_frequency);
}

// A skew model's gap ring goes out as CGAPs along the turned directions n_i, its grids' CD the
// rotor frame; read back (global DOFs) they push on node 1 as the ring does in the rotor frame:
// f_global = R f_ring at u_global = R u, to 1e-9: the CGAPs' CORD2Rs, the grids and the openings
// pass through large fields (13 digits), on forces of 1e3 to 1e4 from openings of 0.05. Its
// radial gap (NLRGAP, a basic plane) is refused.
TEST_F(RotorAxisRun, ASkewModelsGapRingExportsAsTurnedCgaps) {
  const RotorFrame frame = skew_frame();
  fs::create_directories(dir / "ring");
  std::ofstream(dir / "ring" / "rotor.toml") << reference_rotor(frame);
  const std::string head =
      "title = \"ring\"\n[model]\nfile = \"rotor.toml\"\n[damping]\nmodel = \"none\"\n"
      "[speed]\nprofile = \"constant\"\nrpm = 3000.0\n";
  const std::string tail = "[transient]\nduration = 0.01\ntime_step = 1.0e-5\n";
  std::ofstream(dir / "ring" / "ring.toml")
      << head +
             "[[interaction]]\ntype = \"gap_ring\"\nname = \"ring\"\nnode = 1\ncount = 8\n"
             "start_angle_deg = 10.0\nopening = 0.05\nclosed_stiffness = 1.0e5\n" +
             tail;
  const Study study = read_study_file((dir / "ring" / "ring.toml").string());
  NastranExportOptions o;
  o.interactions = study.interactions;
  const NastranImport back =
      import_nastran_string(model_to_bulk_data(*study.model, o), "ring.bdf", UnitSystem::InLbfS);
  ASSERT_EQ(back.gaps.size(), 8u);
  const auto ring = build_interaction(study.interactions[0], *study.model);
  std::vector<std::shared_ptr<const ForceElement>> gaps;
  for (const InteractionSpec& g : back.gaps) gaps.push_back(build_interaction(g, back.model));
  // The force on node 1's translations from `elements` at node 1's translation u.
  const auto force = [](const RotorModel& model,
                        const std::vector<std::shared_ptr<const ForceElement>>& elements,
                        const Eigen::Vector3d& u) {
    const Index ux = global_dof(model.node_index(1), Dof::Ux);
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    for (const auto& e : elements) {
      Vector q = Vector::Zero(e->local_size());
      for (std::size_t i = 0; i < e->dofs().size(); ++i)
        if (e->dofs()[i] >= ux && e->dofs()[i] < ux + 3)
          q[static_cast<Index>(i)] = u[e->dofs()[i] - ux];
      ForceContribution out;
      e->evaluate(KinematicState{}, q, Vector::Zero(q.size()), out);
      for (std::size_t i = 0; i < e->dofs().size(); ++i)
        if (e->dofs()[i] >= ux && e->dofs()[i] < ux + 3)
          f[e->dofs()[i] - ux] += out.force[static_cast<Index>(i)];
    }
    return f;
  };
  for (const Eigen::Vector3d& u :
       {Eigen::Vector3d(0.07, 0.02, 0.0), Eigen::Vector3d(-0.03, 0.08, 0.0),
        Eigen::Vector3d(0.01, 0.0, 0.0)}) {
    const Eigen::Vector3d a = frame.to_global(force(*study.model, {ring}, u));
    const Eigen::Vector3d b = force(back.model, gaps, frame.to_global(u));
    EXPECT_LE((a - b).norm(), 1e-9 * std::max(a.norm(), 1.0)) << u.transpose();
  }
  EXPECT_GT(force(*study.model, {ring}, {0.07, 0.02, 0.0}).norm(), 1e3);  // some are closed

  std::ofstream(dir / "ring" / "gap.toml")
      << head +
             "[[interaction]]\ntype = \"radial_gap\"\nname = \"casing\"\nnode = 1\n"
             "clearance = 0.05\nstiffness = 5.0e5\n" +
             tail;
  const Study gap = read_study_file((dir / "ring" / "gap.toml").string());
  o.interactions = gap.interactions;
  try {
    model_to_bulk_data(*gap.model, o);
    ADD_FAILURE() << "an NLRGAP about a skew axis was written";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("NLRGAP has no field for a skew rotor axis"),
              std::string::npos)
        << e.what();
  }
}

// The structure is given in the global frame, whatever the rotor's: a beam with its orientation,
// a rigid mass with products and an offset, a point mass of unequal components and a fixed
// triplet give, turned back by B (global = B · rotor frame), the global matrices of the same
// structure in a model along z, to round-off (1e-12 of their norms).
TEST(RotorAxis, AStructureInASkewModelHasItsGlobalMatrices) {
  const std::string structure =
      "\n[[node]]\nid = 101\nx = 3.0\ny = -2.0\nz = 5.0\n[[node]]\nid = 102\nx = 9.0\ny = 4.0\n"
      "z = 1.0\n[[beam]]\nnodes = [101, 102]\nmaterial = \"steel\"\norientation = [0.2, 0.3, "
      "1.0]\narea = 2.0\ni1 = 1.5\ni2 = 0.7\nj = 1.9\n[[rigid_mass]]\nnode = 102\nmass = 0.3\n"
      "inertia = [2.0, 3.0, 4.0]\nproducts = [0.1, -0.2, 0.3]\noffset = [0.5, -0.4, 0.2]\n"
      "[[point_mass]]\nnode = 101\nmass_x = 0.1\nmass_y = 0.2\nmass_z = 0.3\n"
      "[[fixed]]\nnodes = [101]\ndofs = [\"rx\", \"ry\", \"rz\"]\n";
  const RotorModel z = read_model_string(reference_rotor(RotorAxis::Z) + structure, "z.toml");
  const RotorFrame frame = skew_frame();
  const RotorModel t = read_model_string(reference_rotor(frame) + structure, "skew.toml");
  const SparseMatrix turn = node_rotations(frame, t.dof_count() / kDofsPerNode);
  const AssembledMatrices mz = assemble(z), mt = assemble(t);
  // The structure's two nodes (after the rotor's six): their 12 × 12 blocks.
  const Index first = global_dof(z.node_index(101), Dof::Ux);
  ASSERT_EQ(first, global_dof(t.node_index(101), Dof::Ux));
  for (const auto& [a, b] : {std::pair{&mz.stiffness, &mt.stiffness}, {&mz.mass, &mt.mass}}) {
    const Matrix global =
        Matrix(turn * *b * SparseMatrix(turn.transpose())).block(first, first, 12, 12);
    const Matrix expected = Matrix(*a).block(first, first, 12, 12);
    EXPECT_LE((global - expected).norm(), 1e-12 * expected.norm());
  }
  // Its held rotations are the rotor frame's triplet: the same three DOFs.
  for (Dof d : {Dof::Rx, Dof::Ry, Dof::Rz})
    EXPECT_TRUE(t.is_fixed(global_dof(t.node_index(101), d)));
}

// In a skew model a global DOF alone is no DOF: an error that names the rotor frame's.
TEST(RotorAxis, ASkewModelsGlobalDofAloneIsAnErrorNamingThePrimedOnes) {
  std::string text = reference_rotor(skew_frame());
  const std::string fixed = text + "\n[[fixed]]\nnodes = [6]\ndofs = [\"ux\"]\n";
  EXPECT_NE(model_error(fixed).find("'ux' is a global DOF, and the rotor axis"), std::string::npos)
      << model_error(fixed);
  EXPECT_NE(model_error(fixed).find("ux', uy', uz', rx', ry' or rz'"), std::string::npos);
  std::string zero = text;
  const std::size_t axis = zero.find("rotor_axis = [");
  zero.replace(axis, zero.find('\n', axis) - axis, "rotor_axis = [0.0, 0.0, 0.0]");
  EXPECT_NE(model_error(zero).find("rotor_axis"), std::string::npos) << model_error(zero);
  std::string nowhere = text;
  const std::size_t node = nowhere.find("[[node]]\nid = 1\n") + 16;
  nowhere.erase(node, nowhere.find("[[node]]", node) - node);
  EXPECT_NE(model_error(nowhere).find("missing 'x, y or z'"), std::string::npos)
      << model_error(nowhere);
}

TEST(RotorAxis, TheModelsModesAlongXOrYAreThoseAlongZ) {
  const RotorModel z = read_model_string(reference_rotor(RotorAxis::Z), "z.toml");
  ModalOptions o;
  o.count = 8;
  const ModalResult mz = ModalSolver(build_linear_system(z), o).solve(314.159);
  for (RotorAxis axis : {RotorAxis::X, RotorAxis::Y}) {
    const RotorModel t = read_model_string(reference_rotor(axis), "turned.toml");
    const ModalResult mt = ModalSolver(build_linear_system(t), o).solve(314.159);
    ASSERT_EQ(mt.modes.size(), mz.modes.size());
    for (std::size_t k = 0; k < mz.modes.size(); ++k) {
      EXPECT_EQ(mt.modes[k].natural_frequency, mz.modes[k].natural_frequency);
      EXPECT_EQ(mt.modes[k].whirl, mz.modes[k].whirl);
    }
  }
}

TEST(RotorAxis, BadAxesAndMissingCoordinatesAreErrorsAtTheirKeys) {
  const std::string rotor = reference_rotor(RotorAxis::X);
  std::string bad = rotor;
  bad.replace(bad.find("rotor_axis = \"x\""), 16, "rotor_axis = \"w\"");
  EXPECT_NE(model_error(bad).find("rotor_axis"), std::string::npos) << model_error(bad);
  // Along x a node needs its x.
  std::string missing = rotor;
  missing.replace(missing.find("\nx = 40.0"), 9, "\nz = 40.0");
  EXPECT_NE(model_error(missing).find("missing 'x': a node's position along the rotor"),
            std::string::npos)
      << model_error(missing);
}

// A point mass's components are global: along x, mass_x is the rotor frame's axial mass.
TEST(RotorAxis, APointMassesComponentsAreGlobal) {
  std::string text = reference_rotor(RotorAxis::X);
  text += "\n[[point_mass]]\nnode = 3\nmass_x = 1.0\nmass_y = 2.0\nmass_z = 3.0\n";
  const RotorModel model = read_model_string(text, "point.toml");
  const RotorModel plain = read_model_string(reference_rotor(RotorAxis::X), "plain.toml");
  const Matrix added = Matrix(assemble(model).mass - assemble(plain).mass);
  EXPECT_DOUBLE_EQ(added(global_dof(2, Dof::Uz), global_dof(2, Dof::Uz)), 1.0);  // global x
  EXPECT_DOUBLE_EQ(added(global_dof(2, Dof::Ux), global_dof(2, Dof::Ux)), 2.0);  // global y
  EXPECT_DOUBLE_EQ(added(global_dof(2, Dof::Uy), global_dof(2, Dof::Uy)), 3.0);  // global z
}

// A blade release makes a new model: it keeps the fixed DOFs, rigid links and rotor axis.
TEST(RotorAxis, ABladeReleaseKeepsTheModelsConstraintsAndAxis) {
  std::string text = reference_rotor(RotorAxis::X);
  text +=
      "\n[[node]]\nid = 7\nx = 40.0\ny = 1.0\n[[rigid_link]]\nnode = 1\nnodes = [7]\n"
      "dofs = [\"all\"]\n[[fixed]]\nnodes = [6]\ndofs = [\"ux\"]\n";
  const RotorModel model = read_model_string(text, "linked.toml");
  BladeRelease release;
  release.node = 0;  // node 1's position
  release.mass = 0.01;
  release.radius = 10.0;
  const RotorModel released = release_blade(model, release);
  EXPECT_EQ(released.fixed_dofs(), model.fixed_dofs());
  EXPECT_EQ(released.dependent_dofs(), model.dependent_dofs());
  EXPECT_EQ(released.rotor_frame(), RotorFrame(RotorAxis::X));
  EXPECT_FALSE(model.fixed_dofs().empty());
  EXPECT_FALSE(model.dependent_dofs().empty());
}

}  // namespace
}  // namespace rubdyn
