// A rotor written as a NASTRAN deck (ROTORG, RSPINR): its grids turn as a spool and gyrate with
// the polar inertia its CONM2s and beams hold. Checked against the closed form of a disk's tilt
// whirl on rotational springs, and against the same rotor as a TOML model of rigid disks.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/nastran_import.hpp"

namespace rubdyn {
namespace {

// A disk at grid 1 (m = 10, Id = 0.1, Ip = 0.2) on grounded springs: 1e6 on the translations,
// k_r = 1e5 on the tilts, free in twist; grid 2 marks the spin axis. `rotor` holds the rotor
// cards; a second disk (grids 3, 4, Ip 0.3) on its own axis at x = 1 may be added.
std::string disks(const std::string& rotor) {
  return "SOL 107\nCEND\nBEGIN BULK\n"
         "GRID,1,,0.,0.,0.\nGRID,2,,0.,0.,1.\nGRID,3,,1.,0.,0.\nGRID,4,,1.,0.,1.\n"
         "CONM2,11,1,,10.\n,.1,,.1,,,.2\n"
         "CONM2,13,3,,10.\n,.1,,.1,,,.3\n"
         "CELAS2,21,1.+6,1,1\nCELAS2,22,1.+6,1,2\nCELAS2,23,1.+6,1,3\n"
         "CELAS2,24,1.+5,1,4\nCELAS2,25,1.+5,1,5\n"
         "CELAS2,31,1.+6,3,1\nCELAS2,32,1.+6,3,2\nCELAS2,33,1.+6,3,3\n"
         "CELAS2,34,1.+5,3,4\nCELAS2,35,1.+5,3,5\n" +
         rotor + "ENDDATA\n";
}

// ω² Id ∓ Ip Ω_r ω − k_r = 0: the forward (+) and backward (−) tilt whirls at spin Ω_r.
double tilt(double ip, double spin, int sense) {
  const double id = 0.1, kr = 1e5, g = ip * std::abs(spin);
  return (sense * g + std::sqrt(g * g + 4 * id * kr)) / (2 * id);
}

std::vector<double> frequencies(const RotorModel& m, double speed) {
  ModalOptions o;
  o.count = 12;
  const ModalResult r = ModalSolver(build_linear_system(m), o).solve(speed);
  std::vector<double> out;
  for (const Mode& mode : r.modes)
    if (!mode.rigid_body) out.push_back(mode.natural_frequency);  // rad/s
  return out;
}

bool has(const std::vector<double>& list, double value) {
  return std::any_of(list.begin(), list.end(),
                     [&](double v) { return std::abs(v - value) <= 1e-9 * value; });
}

TEST(DeckRotor, ADisksTiltWhirlsSplitByItsPolarInertiaAndItsRotorsSpeedRatio) {
  // Rotor 1 (the reference) at Ω; rotor 2 counter-rotating at half its speed.
  const NastranImport deck = import_nastran_string(
      disks("ROTORG,1,1,2\nRSPINR,1,1,2,RPM,1.\nROTORG,2,3,4\nRSPINR,2,3,4,RPM,-.5\n"), "disks.bdf",
      UnitSystem::SI);
  ASSERT_EQ(deck.model.spools().size(), 2u);
  EXPECT_EQ(deck.model.spools()[1].speed_ratio, -0.5);
  const double speed = 800.0;
  const std::vector<double> f = frequencies(deck.model, speed);
  for (int sense : {+1, -1}) {
    EXPECT_TRUE(has(f, tilt(0.2, speed, sense))) << sense;
    EXPECT_TRUE(has(f, tilt(0.3, 0.5 * speed, sense))) << sense;
  }
  EXPECT_TRUE(has(f, std::sqrt(1e6 / 10)));  // the translations do not gyrate
  // At rest the tilts are one frequency, √(k_r / Id).
  EXPECT_TRUE(has(frequencies(deck.model, 0.0), std::sqrt(1e5 / 0.1)));
}

TEST(DeckRotor, WhatItCannotTurnIsAnErrorAtItsCard) {
  const auto error = [](const std::string& rotor) {
    try {
      import_nastran_string(disks(rotor), "disks.bdf", UnitSystem::SI);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("ROTORG,1,1,2\n").find("rotor 1 has no RSPINR"), std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2\nRSPINR,1,2,1,RPM,1.\n").find("must turn about +z"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,3\nRSPINR,1,1,3,RPM,1.\n").find("must be the basic z axis"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2,3\nRSPINR,1,1,2,RPM,1.\n").find("rotor grid 3 is off the spin"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2\nRSPINR,1,1,2,RPM,7\n").find("a speed table is not supported"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2\nRSPINR,1,1,2,RPM,1.\n,.02\n").find("rotor damping on RSPINR"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2\nRSPINR,1,1,2,RPM,1.\n,,,,,,,3\n").find("HYBRID"),
            std::string::npos);
  EXPECT_NE(error("ROTORG,1,1,2\nROTORG,2,2,4\nRSPINR,1,1,2,RPM,1.\nRSPINR,2,4,2,RPM,1.\n")
                .find("grid 2 is on rotors 1 and 2"),
            std::string::npos);
}

// Two disks on a CBAR shaft along z, clamped at one end (lumped mass: NASTRAN's, no torsional
// inertia in a CBAR), and the same rotor as a TOML model: beams of lumped mass without
// torsional inertia and [[disk]] tables whose inertias are the CONM2s'. The same M, K and G.
TEST(DeckRotor, IsTheSameRotorAsItsTomlModelOfRigidDisks) {
  const std::string deck =
      "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\n"
      "GRID,1,,0.,0.,0.\nGRID,2,,0.,0.,.4\nGRID,3,,0.,0.,.8\n"
      "CBAR,10,5,1,2,1.,0.,0.\nCBAR,11,5,2,3,1.,0.,0.\n"
      "PBAR,5,7,1.-3,2.-7,2.-7,4.-7\nMAT1,7,2.1+11,,.3,7800.\n"
      "CONM2,20,2,,12.\n,.15,,.15,,,.28\nCONM2,21,3,,8.\n,.09,,.09,,,.16\n"
      "SPC1,1,123456,1\nROTORG,1,1,THRU,3\nRSPINR,1,1,3,RPM,1.\nENDDATA\n";
  const RotorModel a = import_nastran_string(deck, "shaft.bdf", UnitSystem::SI).model;
  const std::string toml = R"(name = "shaft"
[units]
system = "SI"
[[material]]
name = "steel"
E = 2.1e11
G = 8.076923076923077e10
rho = 7800.0
[[node]]
id = 1
z = 0.0
[[node]]
id = 2
z = 0.4
[[node]]
id = 3
z = 0.8
[[spool]]
name = "rotor 1"
nodes = [1, 2, 3]
[[beam]]
nodes = [1, 2, 3]
material = "steel"
orientation = [1.0, 0.0, 0.0]
area = 1.0e-3
i1 = 2.0e-7
i2 = 2.0e-7
j = 4.0e-7
shear = "none"
mass = "lumped"
torsional_inertia = false
[[disk]]
node = 2
mass = 12.0
polar_inertia = 0.28
diametral_inertia = 0.15
[[disk]]
node = 3
mass = 8.0
polar_inertia = 0.16
diametral_inertia = 0.09
[[fixed]]
nodes = [1]
dofs = ["all"]
[damping]
model = "none"
)";
  const RotorModel b = read_model_string(toml, "shaft.toml");
  const LinearRotorSystem x = build_linear_system(a), y = build_linear_system(b);
  for (const auto& [p, q] : {std::pair{&x.mass, &y.mass}, std::pair{&x.stiffness, &y.stiffness},
                             std::pair{&x.gyroscopic, &y.gyroscopic}}) {
    const double scale = Matrix(*q).cwiseAbs().maxCoeff();
    EXPECT_LT(Matrix(*p - *q).cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
  EXPECT_GT(Matrix(x.gyroscopic).cwiseAbs().maxCoeff(), 0.1);
  // Written as TOML (`rubdyn import`), the deck's rotor reads back the same: spools and spin
  // inertias included.
  const RotorModel c = read_model_string(model_to_toml(a, "shaft.bdf"), "imported.toml");
  const LinearRotorSystem z = build_linear_system(c);
  EXPECT_LT(Matrix(z.gyroscopic - x.gyroscopic).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT(Matrix(z.mass - x.mass).cwiseAbs().maxCoeff(),
            1e-12 * Matrix(x.mass).cwiseAbs().maxCoeff());
  ASSERT_EQ(c.spools().size(), 1u);
  EXPECT_EQ(c.spools()[0].name, "rotor 1");
}

// The reference rotor written as a NASTRAN user would (examples/reference_rotor/rotor.bdf:
// CBEAMs with COUPMASS 1, a CONM2 fan, a CBUSH clamp, ROTORG and RSPINR) against rotor.toml's
// Timoshenko shaft with consistent mass. They are not the same element: NASTRAN's coupled mass
// lacks the sections' rotary inertia and the deck's shaft gyrates with its torsional mass
// lumped. The fan dominates, so the first whirl pair at 3000 rpm agrees to 0.1 % (measured
// 0.069 % and 0.071 %), the second pair to 1 % (0.48 %, 0.59 %), the first torsion and the
// axial mode to 1e-6 (the same lumped-or-linear torsion of a rod: 3e-8, 1.4e-7).
TEST(DeckRotor, TheReferenceRotorsDeckWhirlsAsItsTomlModel) {
  const std::string dir = std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/";
  const RotorModel deck = import_nastran_deck(dir + "rotor.bdf", UnitSystem::InLbfS).model;
  const RotorModel toml = read_model_file(dir + "rotor.toml");
  ModalOptions o;
  o.count = 6;
  const double speed = 3000 * 2 * M_PI / 60;
  const ModalResult a = ModalSolver(build_linear_system(deck), o).solve(speed);
  const ModalResult b = ModalSolver(build_linear_system(toml), o).solve(speed);
  ASSERT_EQ(a.modes.size(), 6u);
  ASSERT_EQ(b.modes.size(), 6u);
  const double tolerance[] = {1e-3, 1e-3, 1e-6, 1e-2, 1e-2, 1e-6};
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_NEAR(a.modes[k].natural_frequency, b.modes[k].natural_frequency,
                tolerance[k] * b.modes[k].natural_frequency)
        << k;
    EXPECT_EQ(a.modes[k].whirl, b.modes[k].whirl) << k;
  }
}

}  // namespace
}  // namespace rubdyn
