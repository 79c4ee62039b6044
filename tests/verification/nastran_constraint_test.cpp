// Constraint equations from a deck: MPC (Σ A_i u_i = 0), RBE3 (a reference grid moving as the
// weighted average of others) and an SPC along a skew displacement-system direction, each a
// linear constraint the model eliminates exactly. Checked against closed forms (a lever, a
// square of springs under an RBE3, a mass on skew springs), against the TOML model and deck
// they are written back as, and for the errors of decks that break their rules.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/nastran_export.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

RotorModel deck(const std::string& text) {
  return import_nastran_string(text, "constraints.bdf", UnitSystem::SI).model;
}

std::string error(const std::string& text) {
  try {
    deck(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::vector<Mode> modes(const RotorModel& m, int count) {
  ModalOptions o;
  o.count = count;
  return ModalSolver(build_linear_system(m), o).solve(0.0).modes;
}

// A lever: grid 1 (2 kg, on a 1e4 N/m spring) and grid 2 (3 kg) move along x only, and the MPC
// makes u2 = 2 u1 (1·u2 − 2·u1 = 0). Closed form: ω² = k / (m1 + 4 m2), u2 / u1 = 2.
std::string lever(const std::string& mpc, const std::string& cases = "MPC = 7\n") {
  return "SOL 103\nCEND\nSPC = 1\n" + cases +
         "BEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nCONM2,11,1,,2.\nCONM2,12,2,,3.\n"
         "CELAS2,21,1.+4,1,1\nSPC1,1,23456,1,2\n" +
         mpc + "ENDDATA\n";
}

TEST(DeckMultipointConstraint, ALeverHasItsClosedFormFrequency) {
  const RotorModel m = deck(lever("MPC,7,2,1,1.,1,1,-2.\n"));
  ASSERT_EQ(m.constraints().size(), 1u);
  const std::vector<Mode> found = modes(m, 1);
  ASSERT_EQ(found.size(), 1u);
  const double expected = std::sqrt(1e4 / (2.0 + 4 * 3.0));
  EXPECT_NEAR(found[0].natural_frequency, expected, 1e-12 * expected);
  const ComplexVector shape = build_linear_system(m).expand(found[0].shape);
  EXPECT_NEAR(std::abs(shape[6] / shape[0] - 2.0), 0.0, 1e-12);

  // The same equation scaled and in a set an MPCADD names; a continuation's terms count too:
  // 3 u2 − 6 u1 + 0·u1(uz) = 0.
  const RotorModel added = deck(lever("MPCADD,7,8\nMPC,8,2,1,3.,1,1,-6.\n,,1,3,0.\n", "MPC = 7\n"));
  EXPECT_NEAR(modes(added, 1)[0].natural_frequency, expected, 1e-12 * expected);
}

TEST(DeckMultipointConstraint, AnMpcThatBreaksARuleIsAnErrorAtItsCard) {
  const std::string mpc = "MPC,7,2,1,1.,1,1,-2.\n";
  EXPECT_NE(error(lever(mpc, "")).find("no case control MPC = n"), std::string::npos);
  EXPECT_NE(error(lever(mpc, "MPC = 9\n")).find("no MPC or MPCADD set 9"), std::string::npos);
  // Its dependent DOF held by the SPC (grid 2's uy), or dependent in an RBE2 too.
  EXPECT_NE(error(lever("MPC,7,2,2,1.,1,1,-2.\n")).find("grid 2 uy is held by an SPC"),
            std::string::npos);
  EXPECT_NE(error(lever(mpc + "RBE2,31,1,1,2\n")).find("dependent here and in RBE2 31"),
            std::string::npos);
  const std::string zero = error(lever("MPC,7,2,1,0.,1,1,-2.\n"));
  EXPECT_NE(zero.find("constraints.bdf:"), std::string::npos) << zero;
  EXPECT_NE(zero.find("coefficient is zero"), std::string::npos) << zero;
  EXPECT_NE(error(lever("MPC,7,2,12,1.,1,1,-2.\n")).find("expected one component"),
            std::string::npos);
  // Four equations on grid 2's translations: more than a triplet holds.
  const std::string four =
      error(lever("MPC,7,2,1,1.,1,1,-2.\nMPC,7,2,1,2.,1,1,-1.\nMPC,7,2,1,1.,1,2,-1.\n"
                  "MPC,7,2,1,3.,1,3,-1.\n"));
  EXPECT_NE(four.find("4 equations on grid 2's translations"), std::string::npos) << four;
  EXPECT_NE(four.find("a triplet holds three at most"), std::string::npos) << four;
  // u1 = 2 u2 and u2 = 2 u1: a loop.
  const std::string loop = error(lever("MPC,7,2,1,1.,1,1,-2.\nMPC,7,1,1,1.,2,1,-2.\n"));
  EXPECT_NE(loop.find("depend on itself"), std::string::npos) << loop;
}

// Cards on one skew triplet are solved together: grid 2, whose CD is turned 45° about z, is held
// on its component 2 by an SPC and tied on its component 1 to grid 1's x by an MPC (u2,1 =
// 2 u1x). It then moves along its axis 1 only, a lever again: ω² = k / (m1 + 4 m2); its z on its
// own spring, √(4e5 / m2).
TEST(DeckMultipointConstraint, ASkewTripletsCardsHoldTogether) {
  const std::string deck_text =
      "SOL 103\nCEND\nSPC = 1\nMPC = 7\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.,5\n"
      "CORD2R,5,,0.,0.,0.,0.,0.,1.\n,1.,1.,0.\nCONM2,11,1,,2.\nCONM2,12,2,,3.\n"
      "CELAS2,21,1.+4,1,1\nCELAS2,22,4.+5,2,3\nSPC1,1,23456,1\nSPC1,1,456,2\nSPC1,1,2,2\n"
      "MPC,7,2,1,1.,1,1,-2.\nENDDATA\n";
  const RotorModel m = deck(deck_text);
  EXPECT_EQ(m.constraints().size(), 2u);
  const std::vector<Mode> found = modes(m, 2);
  ASSERT_EQ(found.size(), 2u);
  const double lever = std::sqrt(1e4 / 14.0), axial = std::sqrt(4e5 / 3.0);
  EXPECT_NEAR(found[0].natural_frequency, lever, 1e-12 * lever);
  EXPECT_NEAR(found[1].natural_frequency, axial, 1e-12 * axial);
  const Eigen::Vector3d n1 = Eigen::Vector3d(1, 1, 0).normalized(),
                        n2 = Eigen::Vector3d(-1, 1, 0).normalized();
  const Vector u = build_linear_system(m).expand(found[0].shape).real();
  EXPECT_NEAR(n2.dot(u.segment<3>(6)), 0.0, 1e-12 * u.norm());
  EXPECT_NEAR(n1.dot(u.segment<3>(6)), 2 * u[0], 1e-12 * u.norm());
  // Both components by cards that cannot both hold (u2,2 held and u2,2 = u1x): an error at the
  // last card, naming both.
  std::string clash = deck_text;
  clash.replace(clash.find("MPC,7,2,1,"), 10, "MPC,7,2,2,");
  const std::string message = error(clash);
  EXPECT_NE(message.find("grid 2's translations"), std::string::npos) << message;
  EXPECT_NE(message.find("SPC1 1"), std::string::npos) << message;
}

// Four corner grids of a square (±a, ±a, 0) on springs k in x, y, z (their rotations held),
// and grid 9 at (0, 0, h) tied to them by an RBE3 on 123 with `weights`.
std::string square(double h, const std::string& rbe3, const std::string& more = "") {
  const double a = 0.5;
  std::string text = "SOL 101\nCEND\nSPC = 1\nBEGIN BULK\n";
  const double x[] = {a, -a, -a, a}, y[] = {a, a, -a, -a};
  for (int i = 0; i < 4; ++i) {
    text += fmt::format("GRID,{},,{:#.6g},{:#.6g},0.\n", i + 1, x[i], y[i]);
    for (int c = 1; c <= 3; ++c)
      text += fmt::format("CELAS2,{},2.+6,{},{}\n", 10 * (i + 1) + c, i + 1, c);
  }
  return text + fmt::format("GRID,9,,0.,0.,{:#.6g}\nSPC1,1,456,1,THRU,4\n", h) + rbe3 + more +
         "ENDDATA\n";
}

// Closed form, a force F along x at the reference grid: each corner takes F/4 along x and the
// moment F h as ∓F h x / (4 a²) along z, so u_x(9) = F/(4k) (1 + h²/a²) and the corners' u_z
// = −x F h / (4 a² k).
TEST(DeckInterpolationConstraint, ASquareOfSpringsCarriesTheForceAndMomentAsAClosedForm) {
  const double a = 0.5, h = 0.3, k = 2e6, f = 1e3;
  const RotorModel m = deck(square(h, "RBE3,100,,9,123,1.,123,1,2\n,3,4\nSPC1,1,456,9\n"));
  ASSERT_EQ(m.constraints().size(), 3u);
  const LinearRotorSystem sys = build_linear_system(m);
  Vector load = Vector::Zero(m.dof_count());
  load[global_dof(m.node_index(9), Dof::Ux)] = f;
  const Vector q = static_deflection(m, sys, load);
  const double expected = f / (4 * k) * (1 + h * h / (a * a));
  EXPECT_NEAR(q[global_dof(m.node_index(9), Dof::Ux)], expected, 1e-12 * expected);
  for (int id = 1; id <= 4; ++id) {
    const Index n = m.node_index(id);
    const double x = m.nodes()[static_cast<std::size_t>(n)].x;
    EXPECT_NEAR(q[global_dof(n, Dof::Ux)], f / (4 * k), 1e-12 * f / k) << id;
    EXPECT_NEAR(q[global_dof(n, Dof::Uz)], -x * f * h / (4 * a * a * k), 1e-12 * f / k) << id;
  }
}

// Unequal weights, the reference grid at their weighted centroid: its translation is the
// weighted mean, u(9) = Σ w_i u_i / Σ w_i, and it takes no rotation's term. REFC 123456: the
// rotation about z is Σ w (r × u)_z / Σ w r² (the square's polar "inertia").
TEST(DeckInterpolationConstraint, TheReferenceGridMovesAsTheWeightedMean) {
  // Weights 1, 3 on grids 1, 2 at (±a, a): the centroid is at x = −a/2, y = a.
  const double a = 0.5;
  const RotorModel m = deck(
      "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,.5,.5,0.\nGRID,2,,-.5,.5,0.\nGRID,3,,-.5,-.5,0.\n"
      "GRID,4,,.5,-.5,0.\nGRID,9,,-.25,.5,0.\nRBE3,100,,9,123,1.,123,1\n,3.,123,2\nENDDATA\n");
  const SparseMatrix& p = m.constraint_map();
  const Index ref = m.node_index(9);
  for (Dof d : {Dof::Ux, Dof::Uy, Dof::Uz}) {
    const Index row = global_dof(ref, d);
    EXPECT_NEAR(p.coeff(row, global_dof(m.node_index(1), d)), 0.25, 1e-14);
    EXPECT_NEAR(p.coeff(row, global_dof(m.node_index(2), d)), 0.75, 1e-14);
    double sum = 0;
    for (Index j = 0; j < p.cols(); ++j) sum += std::abs(p.coeff(row, j));
    EXPECT_NEAR(sum, 1.0, 1e-13) << "only the two translations of its own direction";
  }
  (void)a;
  // Equal weights on the four corners, the reference at the centre, REFC 6: θz = Σ (x u_y −
  // y u_x) / Σ r², Σ r² = 4 · 2 a².
  const RotorModel turn = deck(
      "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,.5,.5,0.\nGRID,2,,-.5,.5,0.\nGRID,3,,-.5,-.5,0.\n"
      "GRID,4,,.5,-.5,0.\nGRID,9,,0.,0.,0.\nRBE3,100,,9,6,1.,123,1,2,\n,3,4\nENDDATA\n");
  const Index row = global_dof(turn.node_index(9), Dof::Rz);
  for (int id = 1; id <= 4; ++id) {
    const Index n = turn.node_index(id);
    const Node& g = turn.nodes()[static_cast<std::size_t>(n)];
    EXPECT_NEAR(turn.constraint_map().coeff(row, global_dof(n, Dof::Uy)), g.x / (8 * a * a), 1e-14);
    EXPECT_NEAR(turn.constraint_map().coeff(row, global_dof(n, Dof::Ux)), -g.y / (8 * a * a),
                1e-14);
  }
}

// A lone REFC component along a skew CD direction n (45° about z): n·u(9) is the mean of the
// corners' n·u, whatever the other DOFs do (checked on random independent motions).
TEST(DeckInterpolationConstraint, ALoneSkewReferenceComponentIsTheMeanAlongIt) {
  const RotorModel m = deck(
      "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,.5,.5,0.\nGRID,2,,-.5,.5,0.\nGRID,3,,-.5,-.5,0.\n"
      "GRID,4,,.5,-.5,0.\nGRID,9,,0.,0.,0.,5\nCORD2R,5,,0.,0.,0.,0.,0.,1.\n,1.,1.,0.\n"
      "RBE3,100,,9,1,1.,123,1,2\n,3,4\nENDDATA\n");
  ASSERT_EQ(m.constraints().size(), 1u);
  const Eigen::Vector3d n = Eigen::Vector3d(1, 1, 0).normalized();
  for (int trial = 0; trial < 3; ++trial) {
    const Vector q = m.constraint_map() * Vector(Vector::Random(m.dof_count()));
    double mean = 0;
    for (int id = 1; id <= 4; ++id)
      mean += 0.25 * n.dot(q.segment<3>(global_dof(m.node_index(id), Dof::Ux)));
    EXPECT_NEAR(n.dot(q.segment<3>(global_dof(m.node_index(9), Dof::Ux))), mean, 1e-12);
  }
}

// UM moves the dependent DOFs of an RBE3 off its reference grid: the same equations, solved for
// other components. The square under a force at the reference grid keeps its closed form, with
// corner 1's translations (or its uz and the reference's ux, uy) dependent instead.
TEST(DeckInterpolationConstraint, UmMovesTheDependentDofsAndKeepsTheClosedForm) {
  const double a = 0.5, h = 0.3, k = 2e6, f = 1e3;
  const RotorModel plain = deck(square(h, "RBE3,100,,9,123,1.,123,1,2\n,3,4\nSPC1,1,456,9\n"));
  const LinearRotorSystem plain_sys = build_linear_system(plain);
  Vector load = Vector::Zero(plain.dof_count());
  load[global_dof(plain.node_index(9), Dof::Ux)] = f;
  const Vector q_plain = static_deflection(plain, plain_sys, load);
  for (const std::string um : {"1,123", "9,12,1,3", "9,123"}) {
    SCOPED_TRACE(um);
    const RotorModel m =
        deck(square(h, "RBE3,100,,9,123,1.,123,1,2\n,3,4\n,UM," + um + "\nSPC1,1,456,9\n"));
    ASSERT_EQ(m.constraints().size(), 3u);
    std::vector<Index> dependent;
    for (const LinearConstraint& c : m.constraints()) dependent.push_back(c.dependent);
    std::sort(dependent.begin(), dependent.end());
    std::vector<Index> expected;
    const auto add = [&](int id, std::initializer_list<Dof> dofs) {
      for (Dof d : dofs) expected.push_back(global_dof(m.node_index(id), d));
    };
    if (um == "1,123") add(1, {Dof::Ux, Dof::Uy, Dof::Uz});
    if (um == "9,12,1,3") add(1, {Dof::Uz}), add(9, {Dof::Ux, Dof::Uy});
    if (um == "9,123") add(9, {Dof::Ux, Dof::Uy, Dof::Uz});
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(dependent, expected);
    const Vector q = static_deflection(m, build_linear_system(m), load);
    const double ux9 = f / (4 * k) * (1 + h * h / (a * a));
    EXPECT_NEAR(q[global_dof(m.node_index(9), Dof::Ux)], ux9, 1e-12 * ux9);
    for (int id = 1; id <= 4; ++id) {
      const Index n = m.node_index(id);
      const double x = m.nodes()[static_cast<std::size_t>(n)].x;
      EXPECT_NEAR(q[global_dof(n, Dof::Uz)], -x * f * h / (4 * a * a * k), 1e-12 * f / k) << id;
    }
    EXPECT_LE((q - q_plain).cwiseAbs().maxCoeff(), 1e-12 * q_plain.cwiseAbs().maxCoeff());
  }
  const auto with = [&](const std::string& um) {
    return error(square(h, "RBE3,100,,9,123,1.,123,1,2\n,3,4\n,UM," + um + "\nSPC1,1,456,9\n"));
  };
  EXPECT_NE(with("1,12").find("UM gives 2 component(s) for the 3 of REFC"), std::string::npos)
      << with("1,12");
  EXPECT_NE(with("1,4,2,12").find("component 4 of this grid is not one of the RBE3's"),
            std::string::npos)
      << with("1,4,2,12");
  // The reference's uz is the corners' mean uz: their ux cannot stand for it.
  EXPECT_NE(with("1,1,2,1,3,1").find("its UM components cannot be solved for"), std::string::npos)
      << with("1,1,2,1,3,1");
  // A UM component held by an SPC.
  const std::string held =
      error(square(h, "RBE3,100,,9,123,1.,123,1,2\n,3,4\n,UM,1,123\nSPC1,1,456,9\nSPC1,1,3,1\n"));
  EXPECT_NE(held.find("held by an SPC"), std::string::npos) << held;
}

TEST(DeckInterpolationConstraint, AnRbe3ThatCannotHoldIsAnErrorAtItsCard) {
  const std::string line =
      "SOL 103\nCEND\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\nGRID,3,,2.,0.,0.\n"
      "GRID,9,,1.,0.,0.\n";
  // Collinear grids on 123 cannot fix the rotation about their line (x).
  EXPECT_NE(error(line + "RBE3,100,,9,123456,1.,123,1,2,\n,3\nENDDATA\n").find("component 4"),
            std::string::npos);
  // The reference on the line: its translations are fixed all the same.
  EXPECT_EQ(error(line + "RBE3,100,,9,123,1.,123,1,2,\n,3\nENDDATA\n"), "no error");
  EXPECT_NE(error(line + "RBE3,100,,9,123,1.,123,1,9\nENDDATA\n").find("its own independent"),
            std::string::npos);
  EXPECT_NE(error(line + "RBE3,100,,9,123,1,123,1,2\nENDDATA\n").find("expected a weight"),
            std::string::npos);
}

// Mass on three skew springs along its displacement system's axes (system 5: 30° about z, then
// 20° about its x); holding its component 1 alone leaves the modes along 2 and 3, √(k₂/m) and
// √(k₃/m); holding 1 and 2 leaves the one along 3.
TEST(DeckSkewSupport, HoldingSkewComponentsLeavesTheOtherAxesModes) {
  const double deg = std::numbers::pi / 180;
  const Eigen::Matrix3d axes = (Eigen::AngleAxisd(30 * deg, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(20 * deg, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix()
                                   .transpose();
  const Eigen::Vector3d z = axes.row(2), x = axes.row(0);
  const std::string cord =
      fmt::format("CORD2R,5,,0.,0.,0.,{:#.17g},{:#.17g},{:#.17g}\n,{:#.17g},{:#.17g},{:#.17g}\n",
                  z.x(), z.y(), z.z(), x.x(), x.y(), x.z());
  const auto held = [&](const std::string& spc) {
    return deck("SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.,5\n" + cord +
                "CONM2,10,1,,2.\nSPC1,1,456,1\nCELAS2,21,1.+5,1,1\nCELAS2,22,4.+5,1,2\n"
                "CELAS2,23,9.+5,1,3\n" +
                spc + "ENDDATA\n");
  };
  const RotorModel one = held("SPC1,1,1,1\n");
  EXPECT_EQ(one.constraints().size(), 1u);
  const std::vector<Mode> two_left = modes(one, 2);
  ASSERT_EQ(two_left.size(), 2u);
  const LinearRotorSystem sys = build_linear_system(one);
  for (int i = 0; i < 2; ++i) {
    const double k = i == 0 ? 4e5 : 9e5;
    EXPECT_NEAR(two_left[static_cast<std::size_t>(i)].natural_frequency, std::sqrt(k / 2),
                1e-10 * std::sqrt(k / 2));
    const Eigen::Vector3d u =
        sys.expand(two_left[static_cast<std::size_t>(i)].shape).head<3>().real();
    EXPECT_NEAR(std::abs(u.normalized().dot(axes.row(i + 1).transpose())), 1.0, 1e-12) << i;
  }
  const std::vector<Mode> one_left = modes(held("SPC1,1,12,1\n"), 1);
  ASSERT_EQ(one_left.size(), 1u);
  EXPECT_NEAR(one_left[0].natural_frequency, std::sqrt(9e5 / 2), 1e-10 * std::sqrt(9e5 / 2));
}

// A [[constraint]] of no terms holds its DOF at zero (as a condensed DOF that nothing moves is
// written): the lever's second mass then stands still, ω = √(k / m1).
TEST(DeckConstraints, AConstraintOfNoTermsHoldsItsDof) {
  const std::string lever =
      "[units]\nsystem = \"SI\"\n[[node]]\nid = 1\nz = 0.0\n[[node]]\nid = 2\nz = 1.0\n"
      "[[rigid_mass]]\nnode = 1\nmass = 2.0\ninertia = [1.0, 1.0, 1.0]\n"
      "[[rigid_mass]]\nnode = 2\nmass = 3.0\ninertia = [1.0, 1.0, 1.0]\n"
      "[[scalar_spring]]\nnode = 1\ndof = \"ux\"\nk = 1.0e4\n"
      "[[fixed]]\nnodes = [1, 2]\ndofs = [\"uy\", \"uz\", \"rx\", \"ry\", \"rz\"]\n"
      "[[constraint]]\nnode = 2\ndof = \"ux\"\nterms = TERMS\n[damping]\nmodel = \"none\"\n";
  const auto with = [&](const std::string& terms) {
    std::string text = lever;
    text.replace(text.find("TERMS"), 5, terms);
    return read_model_string(text, "lever.toml");
  };
  const RotorModel tied = with("[{node = 1, dof = \"ux\", factor = 2.0}]");
  EXPECT_NEAR(modes(tied, 1)[0].natural_frequency, std::sqrt(1e4 / 14),
              1e-12 * std::sqrt(1e4 / 14));
  const RotorModel held = with("[]");
  ASSERT_EQ(held.constraints().size(), 1u);
  EXPECT_TRUE(held.constraints()[0].terms.empty());
  EXPECT_NEAR(modes(held, 1)[0].natural_frequency, std::sqrt(1e4 / 2), 1e-12 * std::sqrt(1e4 / 2));
  // Written and read back, the same.
  const RotorModel again = read_model_string(model_to_toml(held, "lever.toml"), "again.toml");
  EXPECT_TRUE(again.constraints()[0].terms.empty());
}

// The constraints go out and back: as [[constraint]] tables of the TOML model and as an MPC set
// of the exported deck, the same constraint map and matrices.
TEST(DeckConstraints, TheTomlModelAndTheExportedDeckKeepThem) {
  const RotorModel m = deck(square(0.3, "RBE3,100,,9,123,1.,123,1,2\n,3,4\nSPC1,1,456,9\n",
                                   "CONM2,50,9,,4.\nCONM2,51,1,,1.\nCONM2,52,2,,1.\n"
                                   "CONM2,53,3,,1.\nCONM2,54,4,,1.\n"));
  const RotorModel toml = read_model_string(model_to_toml(m, "constraints.bdf"), "back.toml");
  const RotorModel bdf = deck(model_to_bulk_data(m, {}));
  for (const RotorModel* back : {&toml, &bdf}) {
    EXPECT_EQ(back->constraints().size(), 3u);
    EXPECT_LE(SparseMatrix(back->constraint_map() - m.constraint_map()).norm(),
              1e-12 * m.constraint_map().norm());
    const LinearRotorSystem a = build_linear_system(m), b = build_linear_system(*back);
    EXPECT_LE(SparseMatrix(a.stiffness - b.stiffness).norm(), 1e-12 * a.stiffness.norm());
    EXPECT_LE(SparseMatrix(a.mass - b.mass).norm(), 1e-12 * a.mass.norm());
  }
}

}  // namespace
}  // namespace rubdyn
