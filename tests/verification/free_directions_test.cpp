// A rotor written the way ROSS writes one: lateral bearings only, no axial or torsional
// restraint. Its free axial and torsional motions are rigid-body modes: labelled, not counted
// among the modes asked for, no Campbell branch or critical speed, and a static solve under
// gravity (which does not load them) leaves them at rest. The Laval-type rotor: a 1 m steel shaft
// of 25 mm in four elements, a 10 kg disk at mid-span, bearings of 1e7 N/m at the ends. Written
// with a nearly massless shaft (the Laval rotor's idealisation), its shaft nodes have modes of
// ~1e7 Hz whose eigenvalues mean nothing: they are flagged spurious.
#include <gtest/gtest.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/study/analyses.hpp"

namespace rubdyn {
namespace {

std::string number(double x) {
  std::ostringstream out;
  out << std::setprecision(17) << x;
  std::string text = out.str();
  if (text.find_first_of(".e") == std::string::npos) text += ".0";  // a TOML float
  return text;
}

RotorModel laval_rotor(double density = 7800.0) {
  std::string text = R"(name = "Laval rotor, lateral bearings only"
[units]
system = "SI"
[[material]]
name = "steel"
E = 2.1e11
nu = 0.3
rho = )" + number(density) +
                     R"(
[[shaft]]
nodes = [1, 2, 3, 4, 5]
material = "steel"
outer_diameter = 0.025
[[disk]]
node = 3
mass = 10.0
polar_inertia = 0.1
diametral_inertia = 0.05
[[support]]
name = "left"
node = 1
kxx = 1.0e7
kyy = 1.0e7
[[support]]
name = "right"
node = 5
kxx = 1.0e7
kyy = 1.0e7
[damping]
model = "none"
)";
  for (int n = 1; n <= 5; ++n)
    text +=
        "[[node]]\nid = " + std::to_string(n) + "\nz = " + std::to_string(0.25 * (n - 1)) + "\n";
  return read_model_string(text, "laval.toml");
}

TEST(FreeDirections, RigidBodyModesAreLabelledAndNotCounted) {
  ModalOptions options;
  options.count = 8;
  const ModalResult r = modes(laval_rotor(), 0.0, options);
  int rigid = 0, elastic = 0;
  for (const Mode& m : r.modes) {
    if (m.rigid_body) {
      ++rigid;
      EXPECT_TRUE(m.kind == ModeKind::Axial || m.kind == ModeKind::Torsional);
      EXPECT_TRUE(m.stable);
    } else {
      ++elastic;
      EXPECT_EQ(m.kind, ModeKind::Lateral);  // the first 8 elastic modes are 4 lateral pairs
    }
  }
  EXPECT_EQ(rigid, 2);  // uz and rz, one each
  EXPECT_EQ(elastic, 8);
  // The rigid-body modes come first (lowest): 8 elastic ones still follow them.
  EXPECT_TRUE(r.modes.front().rigid_body);
  EXPECT_NEAR(rad_s_to_hz(r.modes.back().natural_frequency), 357.508, 1e-3);
}

TEST(FreeDirections, TheCampbellDiagramKeepsEveryBranchForElasticModes) {
  CampbellOptions options;
  for (int k = 0; k <= 40; ++k) options.speeds.push_back(rpm_to_rad_s(500.0 * k));
  options.modes = 6;  // 3 forward, 3 backward: all of them lateral
  const CampbellResult r = campbell(laval_rotor(), options, ModalOptions{});
  ASSERT_EQ(r.branches.size(), 6u);
  for (const CampbellBranch& b : r.branches) {
    EXPECT_EQ(b.kind, ModeKind::Lateral);
    EXPECT_FALSE(b.points.front().rigid_body);
  }
  // The third forward critical speed was lost when two of the 6 were spent on rigid-body modes.
  const auto forward =
      std::count_if(r.critical_speeds.begin(), r.critical_speeds.end(),
                    [](const CriticalSpeed& c) { return c.whirl == Whirl::Forward; });
  EXPECT_EQ(forward, 3);
  for (const CriticalSpeed& c : r.critical_speeds) EXPECT_GT(rad_s_to_rpm(c.speed), 1000.0);
}

TEST(FreeDirections, GravityIsSolvedWithTheUnloadedFreeDirectionsAtRest) {
  const RotorModel model = laval_rotor();
  const LinearRotorSystem system = build_linear_system(model);
  const Vector q =
      static_deflection(model, system, gravity_load(system, Eigen::Vector3d(0, -9.80665, 0)));
  const Index disk = model.node_index(3) * kDofsPerNode;
  EXPECT_LT(q[disk + 1], 0.0);  // sags
  // Symmetric about mid-span: the bearings share the weight, 10 kg and the shaft's 3.83 kg.
  const double shaft = 7800.0 * 0.25 * 3.14159265358979 * 0.025 * 0.025 * 1.0;
  const double sag_at_bearing = -0.5 * (10.0 + shaft) * 9.80665 / 1.0e7;
  // Exact by equilibrium (each bearing carries half the weight): 1e-9 of the 5e-6 m sag is
  // round-off room only.
  EXPECT_NEAR(q[model.node_index(1) * kDofsPerNode + 1], sag_at_bearing, 1e-9 * 1e-5);
  for (Index n = 0; n < 5; ++n) {
    EXPECT_EQ(q[n * kDofsPerNode + 2], 0.0);  // uz: free, unloaded
    EXPECT_EQ(q[n * kDofsPerNode + 5], 0.0);  // rz: free, unloaded
  }
  // An axial load on the free axial motion has no static answer: an error naming the DOF.
  Vector axial = Vector::Zero(system.size());
  axial[disk + 2] = 100.0;
  try {
    static_deflection(model, system, axial);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("uz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("can move freely and is loaded"), std::string::npos)
        << e.what();
  }
}

TEST(FreeDirections, ModesOfANearlyMasslessShaftAreFlaggedSpuriousAndNeverUnstable) {
  // rho = 7.8e-6 kg/m³ (1e-9 of steel's): the shaft's nodes weigh micrograms beside the 10 kg
  // disk, and their modes come out at ~1e7 Hz with ζ = ±0.5 in an undamped model.
  const RotorModel light = laval_rotor(7.8e-6);
  ModalOptions options;
  options.count = 12;
  int genuine = 0, spurious = 0;
  for (const Mode& m : modes(light, 0.0, options).modes) {
    if (m.rigid_body) continue;
    if (rad_s_to_hz(m.natural_frequency) < 1e3) {
      ++genuine;  // the disk's bending and tilting modes
      EXPECT_FALSE(m.spurious) << rad_s_to_hz(m.natural_frequency) << " Hz";
    } else {
      ++spurious;
      EXPECT_TRUE(m.spurious) << rad_s_to_hz(m.natural_frequency) << " Hz";
    }
    EXPECT_TRUE(m.stable) << rad_s_to_hz(m.natural_frequency) << " Hz";
  }
  EXPECT_EQ(genuine, 4);
  EXPECT_EQ(spurious, 8);
  // The Campbell diagram tracks only the genuine modes (it used to jump to the spurious ones,
  // worst MAC 0.002, and report false "refined" critical speeds).
  CampbellOptions campbell;
  for (int k = 0; k <= 20; ++k) campbell.speeds.push_back(rpm_to_rad_s(1000.0 * k));
  campbell.modes = 8;
  const CampbellResult c = rubdyn::campbell(light, campbell, ModalOptions{});
  EXPECT_EQ(c.branches.size(), 4u);
  EXPECT_GT(c.min_tracking_mac, 0.9);
  EXPECT_EQ(c.untracked_steps, 0);
  // 1e-6 of steel's density: the shaft's modes (~3e5 Hz) are genuine now, and their round-off
  // (Re λ up to ~1e-6 |λ|) is not growth.
  for (const Mode& m : modes(laval_rotor(7.8e-3), 0.0, options).modes)
    EXPECT_TRUE(m.stable) << rad_s_to_hz(m.natural_frequency) << " Hz";
  // The steel rotor's modes hold no spurious flag.
  for (const Mode& m : modes(laval_rotor(), 0.0, options).modes) EXPECT_FALSE(m.spurious);
}

TEST(FreeDirections, AMasslessShaftIsTakenByTheModalAndStaticAnalyses) {
  // Density 0: the Laval rotor's own idealisation. Its genuine modes are the light shaft's (1e-9
  // of steel's density moves them by ~1e-9); the massless DOFs' modes are flagged spurious.
  ModalOptions options;
  options.count = 4;
  const ModalResult massless = modes(laval_rotor(0.0), 0.0, options);
  const ModalResult light = modes(laval_rotor(7.8e-6), 0.0, options);
  std::vector<double> a, b;
  for (const Mode& m : massless.modes)
    if (!m.rigid_body && !m.spurious) a.push_back(m.natural_frequency);
  for (const Mode& m : light.modes)
    if (!m.rigid_body && !m.spurious) b.push_back(m.natural_frequency);
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-7 * b[i]);
  const LinearRotorSystem system = build_linear_system(laval_rotor(0.0));
  EXPECT_NO_THROW(static_deflection(laval_rotor(0.0), system,
                                    gravity_load(system, Eigen::Vector3d(0, -9.80665, 0))));
}

// The same rotor in consistent units with lengths in m, mm or µm (forces in N, time in s: masses
// in kg, t or 1e6 kg, moduli in Pa, MPa or N/µm²).
RotorModel laval_rotor_in(double per_metre) {
  const double s = per_metre, mass = 1.0 / s;
  std::string text =
      "name = \"Laval rotor\"\n[units]\nsystem = \"SI\"\n[[material]]\n"
      "name = \"steel\"\nE = " +
      number(2.1e11 / (s * s)) + "\nnu = 0.3\nrho = " + number(7800.0 * mass / (s * s * s)) +
      "\n[[shaft]]\nnodes = [1, 2, 3, 4, 5]\nmaterial = \"steel\"\nouter_diameter = " +
      number(0.025 * s) + "\n[[disk]]\nnode = 3\nmass = " + number(10.0 * mass) +
      "\npolar_inertia = " + number(0.1 * mass * s * s) +
      "\ndiametral_inertia = " + number(0.05 * mass * s * s) + "\n";
  for (int n = 1; n <= 5; ++n)
    text += "[[node]]\nid = " + std::to_string(n) + "\nz = " + number(0.25 * (n - 1) * s) + "\n";
  for (int n : {1, 5})
    text += "[[support]]\nnode = " + std::to_string(n) + "\nkxx = " + number(1e7 / s) +
            "\nkyy = " + number(1e7 / s) + "\n";
  return read_model_string(text + "[damping]\nmodel = \"none\"\n", "laval.toml");
}

TEST(FreeDirections, OneRotorInMetresMillimetresAndMicrometresGivesTheSameModes) {
  // Kinds, rigid-body labels and whirl agree in all three (the rigid-body test's bound is
  // unit-free), and frequencies and critical speeds to 1e-8. Before the dense solve scaled each
  // DOF to K_ii + M_ii ≈ 1, µm kept ~5 digits (6e-6 on the 357 Hz mode) and split the whirl of
  // the 129 Hz pair at rest.
  ModalOptions options;
  options.count = 8;
  const ModalResult m = modes(laval_rotor_in(1.0), 0.0, options);
  for (const double s : {1e3, 1e6}) {
    SCOPED_TRACE(::testing::Message() << s << " units per metre");
    const ModalResult other = modes(laval_rotor_in(s), 0.0, options);
    ASSERT_EQ(other.modes.size(), m.modes.size());
    for (std::size_t i = 0; i < m.modes.size(); ++i) {
      EXPECT_EQ(other.modes[i].rigid_body, m.modes[i].rigid_body) << i;
      EXPECT_EQ(other.modes[i].kind, m.modes[i].kind) << i;
      if (m.modes[i].rigid_body) continue;
      const double tolerance = 1e-8;
      EXPECT_NEAR(other.modes[i].natural_frequency, m.modes[i].natural_frequency,
                  tolerance * m.modes[i].natural_frequency)
          << i;
      EXPECT_EQ(other.modes[i].whirl, m.modes[i].whirl) << i;
    }
  }
  CampbellOptions campbell;
  for (int k = 0; k <= 40; ++k) campbell.speeds.push_back(rpm_to_rad_s(500.0 * k));
  campbell.modes = 6;
  const CampbellResult cm = rubdyn::campbell(laval_rotor_in(1.0), campbell, ModalOptions{});
  for (const double s : {1e3, 1e6}) {
    const CampbellResult c = rubdyn::campbell(laval_rotor_in(s), campbell, ModalOptions{});
    ASSERT_EQ(c.critical_speeds.size(), cm.critical_speeds.size()) << s;
    for (std::size_t i = 0; i < c.critical_speeds.size(); ++i) {
      EXPECT_NEAR(c.critical_speeds[i].speed, cm.critical_speeds[i].speed,
                  1e-8 * cm.critical_speeds[i].speed)
          << s << " " << i;
      EXPECT_EQ(c.critical_speeds[i].whirl, cm.critical_speeds[i].whirl) << s << " " << i;
    }
  }
}

}  // namespace
}  // namespace rubdyn
