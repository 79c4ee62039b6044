// NASTRAN decks imported and run against NASTRAN's own printed results
// (tests/data/nastran/*/expected.json, each with its SOURCE.md): the CoFE Svanberg cantilever
// (MSC Nastran 2019, SOL 103 and 101, as CBEAM and as CBAR) and pyNastran's one-element
// statics (MSC.Nastran 2005r2: CBUSH, CONROD, CROD, CELAS1, CELAS2).
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Dense>
#include <algorithm>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

const std::string kDir = std::string(RUBDYN_TEST_DATA_DIR) + "/nastran/";

nlohmann::json expected(const std::string& c) {
  std::ifstream in(kDir + c + "/expected.json");
  return nlohmann::json::parse(in);
}

// The lowest `count` eigenvalues ω² (rad²/s²) of an imported deck.
std::vector<double> eigenvalues(const RotorModel& model, Index count) {
  ModalOptions options;
  options.count = count;
  const ModalResult r = ModalSolver(build_linear_system(model), options).solve(0.0);
  std::vector<double> out;
  for (const Mode& m : r.modes) {
    EXPECT_FALSE(m.rigid_body);
    EXPECT_FALSE(m.spurious) << m.natural_frequency;
    out.push_back(m.natural_frequency * m.natural_frequency);
  }
  return out;
}

Vector static_solution(const NastranImport& deck) {
  const LinearRotorSystem system = build_linear_system(deck.model);
  Vector f = Vector::Zero(system.size());
  EXPECT_TRUE(deck.load_set.has_value());
  for (const NodalLoad& l : deck.load_sets.at(*deck.load_set)) f[l.dof] += l.value;
  return static_deflection(deck.model, system, f);
}

// NASTRAN prints 7 significant digits: 1e-6 relative holds what it printed.
constexpr double kPrinted = 1e-6;

class SvanbergCantilever : public ::testing::TestWithParam<std::string> {};

TEST_P(SvanbergCantilever, ModesAreNastransEigenvalues) {
  // Lumped mass (no COUPMASS), K1 = K2 = 0: Euler–Bernoulli bending. The CBEAM carries
  // torsional inertia ρ (I1 + I2) L/2 per end; the CBAR none, so it has no torsion mode.
  const NastranImport deck = import_nastran_deck(
      kDir + "cofe_svanberg_cantilever/" + GetParam() + "/modes.dat", UnitSystem::SI);
  EXPECT_EQ(deck.solution, "103");
  const nlohmann::json want = expected("cofe_svanberg_cantilever")["results"][GetParam()];
  const std::vector<double> got = eigenvalues(deck.model, 10);
  ASSERT_EQ(got.size(), 10u);
  for (std::size_t i = 0; i < 10; ++i) {
    const double w = want["real_eigenvalues"][i]["eigenvalue"].get<double>();
    EXPECT_NEAR(got[i], w, kPrinted * w)
        << "mode " << i + 1 << " (" << want["real_eigenvalues"][i]["shape"] << ")";
  }
}

TEST_P(SvanbergCantilever, TipForceGivesNastransDisplacements) {
  const NastranImport deck = import_nastran_deck(
      kDir + "cofe_svanberg_cantilever/" + GetParam() + "/static.dat", UnitSystem::SI);
  const Vector q = static_solution(deck);
  const nlohmann::json want =
      expected("cofe_svanberg_cantilever")["results"][GetParam()]["static_displacements_subcase1"];
  for (const auto& [grid, values] : want.items()) {
    const Index node = deck.model.node_index(std::stoi(grid));
    for (int d = 0; d < 6; ++d) {
      const double w = values[static_cast<std::size_t>(d)].get<double>();
      // Printed to 7 digits: half a unit in the 7th of the value, or of the largest entry of
      // its kind at that grid when it is 0.
      EXPECT_NEAR(q[node * 6 + d], w, kPrinted * std::max(std::abs(w), 1e-9))
          << "grid " << grid << " component " << d + 1;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AsCbeamAndAsCbar, SvanbergCantilever, ::testing::Values("cbeam", "cbar"));

// The same cantilever written in rubdyn's own input: [[beam]] with a lumped mass (which carries
// ρ (I1 + I2) in torsion, as CBEAM) and [[fixed]]: the same matrices as the imported CBEAM deck.
TEST(SvanbergCantileverInToml, HasTheDecksMatrices) {
  std::string toml = R"(name = "svanberg"
[units]
system = "SI"
[[material]]
name = "aluminium"
E = 1440.0e6
nu = 0.33
rho = 5.37078819
[[beam]]
nodes = [1, 2, 3, 4, 5, 6]
material = "aluminium"
orientation = [0.0, 1.0, 0.0]
area = 15000.0
i1 = 2500.0
i2 = 250.0
j = 25000.0
shear = "none"
mass = "lumped"
[[fixed]]
nodes = [1]
dofs = ["all"]
[damping]
model = "none"
)";
  for (int i = 1; i <= 6; ++i)
    toml += fmt::format("[[node]]\nid = {}\nz = 0.0\nx = {}.0\n", i, i - 1);
  const RotorModel own = read_model_string(toml, "svanberg.toml");
  const NastranImport deck =
      import_nastran_deck(kDir + "cofe_svanberg_cantilever/cbeam/modes.dat", UnitSystem::SI);
  const AssembledMatrices a = assemble(own), b = assemble(deck.model);
  EXPECT_EQ(own.fixed_dofs(), deck.model.fixed_dofs());
  // The same arithmetic but for G = E/(2(1 + ν)) read both ways: round-off only.
  EXPECT_LT((Matrix(a.stiffness) - Matrix(b.stiffness)).norm(), 1e-14 * Matrix(b.stiffness).norm());
  EXPECT_LT((Matrix(a.mass) - Matrix(b.mass)).norm(), 1e-14 * Matrix(b.mass).norm());
}

struct UnitCase {
  std::string file;
  std::string result;
};

class PyNastranStatics : public ::testing::TestWithParam<UnitCase> {};

TEST_P(PyNastranStatics, DisplacementsAreNastrans) {
  const NastranImport deck = import_nastran_deck(
      kDir + "pynastran_unit_springs_rods/" + GetParam().file, UnitSystem::InLbfS);
  const Vector q = static_solution(deck);
  const nlohmann::json r = expected("pynastran_unit_springs_rods")["results"][GetParam().result];
  const nlohmann::json want =
      r.contains("displacement_grid2") ? r["displacement_grid2"] : r["displacement_grid2_from_pch"];
  const Index node = deck.model.node_index(2);
  for (int d = 0; d < 6; ++d) {
    const double w = want[static_cast<std::size_t>(d)].get<double>();
    EXPECT_NEAR(q[node * 6 + d], w, kPrinted * std::max(std::abs(w), 1e-12))
        << GetParam().file << " component " << d + 1;
  }
  EXPECT_EQ(q.segment<6>(deck.model.node_index(1) * 6).norm(), 0.0) << "grid 1 is held";
}

INSTANTIATE_TEST_SUITE_P(OneElementEach, PyNastranStatics,
                         ::testing::Values(UnitCase{"cbush/cbush.dat", "cbush"},
                                           UnitCase{"conrod/conrod.bdf", "conrod"},
                                           UnitCase{"conrod/crod.bdf", "conrod"},
                                           UnitCase{"celas2/celas2.bdf", "celas2"},
                                           UnitCase{"celas2/celas1.bdf", "celas2"}));

// A DMIG superelement equals the model it was reduced from. The pylon: a clamped frame of
// massless CBARs, its masses (CONM2) on grids 3 and 6 only, so that the Guyan reduction onto
// those grids' 12 DOFs, which this test computes, is exact in dynamics too. The deck with the
// beams replaced by that K2GG (symmetric, lower triangle) must give the same modes and static
// deflections to round-off.
const std::string kPylonGrids = R"(GRID,1,,0.,0.,0.
GRID,2,,1.,0.,0.
GRID,3,,2.,0.5,0.
GRID,4,,3.,0.5,0.
GRID,5,,4.,0.,0.3
GRID,6,,5.,0.,0.3
CONM2,61,3,,20.,0.,0.,0.
,1.,0.,2.,0.,0.,3.
CONM2,62,6,,35.,0.1,0.,0.
,2.,0.,1.,0.,0.,4.
FORCE,9,6,,1000.,0.3,-1.,0.5
MOMENT,9,3,,500.,1.,0.,0.
)";

const std::string kPylonBeams = R"(CBAR,11,10,1,2,0.,0.,1.
CBAR,12,10,2,3,0.,0.,1.
CBAR,13,10,3,4,0.,0.,1.
CBAR,14,10,4,5,0.,0.,1.
CBAR,15,10,5,6,0.,0.,1.
PBAR,10,20,0.01,8.3-6,2.1-6,1.-5
MAT1,20,2.1+11,,.3,0.
SPC1,1,123456,1
)";

std::string pylon_deck(const std::string& case_control, const std::string& bulk) {
  return "SOL 103\nCEND\nSPC = 1\nLOAD = 9\n" + case_control + "BEGIN BULK\n" + kPylonGrids + bulk +
         "ENDDATA\n";
}

TEST(DmigSuperelement, AGuyanReducedPylonEqualsTheFullOne) {
  const NastranImport full =
      import_nastran_string(pylon_deck("", kPylonBeams), "pylon.bdf", UnitSystem::SI);
  // Guyan: K_red = K_bb − K_bi K_ii⁻¹ K_ib on the boundary b (grids 3 and 6), the free
  // interior i (grids 2, 4, 5; grid 1 is clamped).
  const Matrix K = Matrix(assemble(full.model).stiffness);
  std::vector<Index> b, i;
  for (int g : {3, 6})
    for (int d = 0; d < 6; ++d) b.push_back(full.model.node_index(g) * 6 + d);
  for (int g : {2, 4, 5})
    for (int d = 0; d < 6; ++d) i.push_back(full.model.node_index(g) * 6 + d);
  const auto block = [&](const std::vector<Index>& r, const std::vector<Index>& c) {
    Matrix m(r.size(), c.size());
    for (std::size_t x = 0; x < r.size(); ++x)
      for (std::size_t y = 0; y < c.size(); ++y) m(x, y) = K(r[x], c[y]);
    return m;
  };
  const Matrix reduced = block(b, b) - block(b, i) * block(i, i).ldlt().solve(block(i, b));
  std::string dmig = "DMIG,PYLON,0,6,2,0,,,12\n";
  for (std::size_t col = 0; col < b.size(); ++col) {
    const int gj = col < 6 ? 3 : 6;
    dmig += fmt::format("DMIG,PYLON,{},{}", gj, col % 6 + 1);
    int in_line = 3;  // NAME, GJ, CJ on the first line; groups of 4 fields follow a blank
    dmig += ",";
    ++in_line;
    for (std::size_t row = col; row < b.size(); ++row) {  // the lower triangle
      if (reduced(row, col) == 0.0) continue;
      for (const std::string& f : {std::to_string(row < 6 ? 3 : 6), std::to_string(row % 6 + 1),
                                   fmt::format("{:.17g}", reduced(row, col)), std::string()}) {
        if (in_line == 8) {
          dmig += "\n";
          in_line = 0;
        }
        dmig += "," + f;
        ++in_line;
      }
    }
    dmig += "\n";
  }
  // Grids 1, 2, 4 and 5 are unconnected in the reduced deck: 1 clamped by the SPC as before,
  // the others held by AUTOSPC (no stiffness reaches them).
  const NastranImport superelement = import_nastran_string(
      pylon_deck("K2GG = PYLON\n", "SPC1,1,123456,1\n" + dmig), "pylon_dmig.bdf", UnitSystem::SI);
  const std::vector<double> a = eigenvalues(full.model, 10),
                            s = eigenvalues(superelement.model, 10);
  ASSERT_EQ(a.size(), s.size());
  // Exact but for round-off of the reduction (the 17 digits written) and the eigensolver: 1e-9.
  for (std::size_t k = 0; k < a.size(); ++k)
    EXPECT_NEAR(s[k], a[k], 1e-9 * a[k]) << "mode " << k + 1;
  const Vector qa = static_solution(full), qs = static_solution(superelement);
  for (int g : {3, 6})
    for (int d = 0; d < 6; ++d) {
      const Index ia = full.model.node_index(g) * 6 + d,
                  is = superelement.model.node_index(g) * 6 + d;
      EXPECT_NEAR(qs[is], qa[ia], 1e-9 * qa.cwiseAbs().maxCoeff()) << "grid " << g << " " << d + 1;
    }
  // Not selected, the DMIG is listed as unused and the pylon has no stiffness.
  const NastranImport unused =
      import_nastran_string(pylon_deck("", dmig + kPylonBeams), "pylon_unused.bdf", UnitSystem::SI);
  EXPECT_NE(std::find(unused.notes.begin(), unused.notes.end(),
                      "DMIG PYLON is not selected by K2GG, M2GG or B2GG: not used"),
            unused.notes.end());
}

// `rubdyn import`: a deck written as a TOML model reads back with the same matrices and fixed
// DOFs (the numbers are written with 17 digits; the beam frames are rebuilt from their y axis,
// which leaves round-off: 1e-13).
TEST(ImportToToml, TheWrittenModelHasTheDecksMatrices) {
  for (const std::string deck :
       {"cofe_svanberg_cantilever/cbeam/modes.dat", "cofe_svanberg_cantilever/cbar/static.dat",
        "pynastran_unit_springs_rods/cbush/cbush.dat",
        "pynastran_unit_springs_rods/conrod/conrod.bdf",
        "pynastran_unit_springs_rods/celas2/celas1.bdf"}) {
    const NastranImport imported = import_nastran_deck(kDir + deck, UnitSystem::InLbfS);
    const RotorModel written =
        read_model_string(model_to_toml(imported.model, deck), deck + ".toml");
    const AssembledMatrices a = assemble(imported.model), b = assemble(written);
    EXPECT_EQ(written.fixed_dofs(), imported.model.fixed_dofs()) << deck;
    EXPECT_EQ(written.units(), UnitSystem::InLbfS);
    for (const auto& [x, y] : {std::pair{&a.stiffness, &b.stiffness}, std::pair{&a.mass, &b.mass},
                               std::pair{&a.damping, &b.damping}}) {
      const Matrix dx(*x), dy(*y);
      EXPECT_LE((dx - dy).norm(), 1e-13 * std::max(dx.norm(), 1e-300)) << deck;
    }
  }
  // The pylon's CONM2s (offsets, inertias) as rigid masses, and a CBAR with offset ends.
  std::string beams = kPylonBeams;
  const std::string bar = "CBAR,13,10,3,4,0.,0.,1.\n";
  beams.replace(beams.find(bar), bar.size(), "CBAR,13,10,3,4,0.,0.,1.\n,,,0.,0.1,0.,0.,0.1,0.\n");
  const NastranImport pylon =
      import_nastran_string(pylon_deck("", beams), "pylon.bdf", UnitSystem::SI);
  const RotorModel written = read_model_string(model_to_toml(pylon.model, "pylon"), "pylon.toml");
  const Matrix ma(assemble(pylon.model).mass), mb(assemble(written).mass);
  EXPECT_LE((ma - mb).norm(), 1e-13 * ma.norm());
  const Matrix ka(assemble(pylon.model).stiffness), kb(assemble(written).stiffness);
  EXPECT_LE((ka - kb).norm(), 1e-13 * ka.norm());
  const auto* offset = dynamic_cast<const FrameBeam*>(written.elements()[2].get());
  ASSERT_NE(offset, nullptr);
  EXPECT_EQ(offset->offsets().b, Vector3(0.0, 0.1, 0.0));
}

// RBE2, eliminated exactly: a CONM2 on a grid 0.3 above the cantilever's tip, joined to it by
// an RBE2 (123456), is the CONM2 on the tip with that offset: the same eigenvalues; a FORCE on
// the dependent grid is that force and its moment on the tip; the dependent grid moves with the
// tip as a rigid body.
TEST(RigidLinks, AnRbe2IsARigidBodyExactly) {
  std::ifstream in(kDir + "cofe_svanberg_cantilever/cbeam/svanberg.bdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string bulk = text.str();
  bulk.erase(bulk.find("FORCE,1,6"),
             bulk.find('\n', bulk.find("FORCE,1,6")) - bulk.find("FORCE,1,6"));
  const auto deck = [&](const std::string& extra) {
    return "SOL 103\nCEND\nSPC = 1\nLOAD = 2\nBEGIN BULK\n" + bulk + "\n" + extra + "ENDDATA\n";
  };
  const std::string linked =
      "GRID,7,,5.,0.,0.3\nCONM2,71,7,,2.,0.,0.,0.\n,3.,0.,2.,0.,0.,1.\nRBE2,72,6,123456,7\n"
      "FORCE,2,7,,100.,1.,0.5,0.\n";
  // The same force at the tip, with its moment r × F, r = (0, 0, 0.3): (−15, 30, 0).
  const std::string offset =
      "CONM2,71,6,,2.,0.,0.,0.3\n,3.,0.,2.,0.,0.,1.\nFORCE,2,6,,100.,1.,0.5,0.\n"
      "MOMENT,2,6,,1.,-15.,30.,0.\n";
  const NastranImport a = import_nastran_string(deck(linked), "linked.bdf", UnitSystem::SI);
  const NastranImport b = import_nastran_string(deck(offset), "offset.bdf", UnitSystem::SI);
  EXPECT_EQ(a.model.dependent_dofs().size(), 6u);
  const std::vector<double> ea = eigenvalues(a.model, 10), eb = eigenvalues(b.model, 10);
  ASSERT_EQ(ea.size(), eb.size());
  // Both are exact rigid bodies; only round-off of the P^T M P products separates them: 1e-10.
  for (std::size_t k = 0; k < ea.size(); ++k) EXPECT_NEAR(ea[k], eb[k], 1e-10 * eb[k]) << k + 1;
  const Vector qa = static_solution(a), qb = static_solution(b);
  const Index tip_a = a.model.node_index(6) * 6, tip_b = b.model.node_index(6) * 6;
  const double scale = qb.cwiseAbs().maxCoeff();
  for (int d = 0; d < 6; ++d) EXPECT_NEAR(qa[tip_a + d], qb[tip_b + d], 1e-10 * scale) << d + 1;
  // Grid 7: u_7 = u_6 + θ_6 × r, θ_7 = θ_6.
  const Eigen::Vector3d u6 = qa.segment<3>(tip_a), t6 = qa.segment<3>(tip_a + 3);
  const Index g7 = a.model.node_index(7) * 6;
  EXPECT_LT((qa.segment<3>(g7) - (u6 + t6.cross(Eigen::Vector3d(0, 0, 0.3)))).norm(),
            1e-12 * scale);
  EXPECT_LT((qa.segment<3>(g7 + 3) - t6).norm(), 1e-12 * scale);
  // Its modes carry the dependent grid along too.
  ModalOptions options;
  options.count = 3;
  const ModalResult modes = ModalSolver(build_linear_system(a.model), options).solve(0.0);
  for (const Mode& m : modes.modes) {
    const Eigen::Vector3cd u = m.shape.segment<3>(tip_a), t = m.shape.segment<3>(tip_a + 3);
    const Eigen::Vector3cd r(0, 0, 0.3);
    EXPECT_LT((m.shape.segment<3>(g7) - (u + t.cross(r))).norm(), 1e-12);
  }
  // Written as TOML ([[rigid_link]]), the same matrices and links.
  const RotorModel written = read_model_string(model_to_toml(a.model, "linked"), "linked.toml");
  EXPECT_EQ(written.dependent_dofs(), a.model.dependent_dofs());
  EXPECT_LE((Matrix(written.constraint_map()) - Matrix(a.model.constraint_map())).norm(), 1e-14);
  // An SPC on the dependent grid is an error at the deck.
  EXPECT_THROW(import_nastran_string(deck(linked + "SPC1,1,1,7\n"), "bad.bdf", UnitSystem::SI),
               InputError);
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// NASTRAN-95's D12-01-1A (tests/data/nastran/nastran95_d12011a_transient_beam): a free 100-cell
// CBAR beam with a large CONM2 at one end, bending in x-z only (GRDSET PS 1246), its CBARs
// oriented by BAROR, condensed by OMIT1 onto every tenth grid (Guyan: NASTRAN's a-set), free
// (SUPORT). Its modes against NASTRAN's printed eigenvalues (7 digits: to 1e-6 relative).
TEST(NastranDecks, D12011aCondensedBeamHasNastransModes) {
  const std::string dir =
      std::string(RUBDYN_TEST_DATA_DIR) + "/nastran/nastran95_d12011a_transient_beam/";
  const NastranImport deck = import_nastran_deck(dir + "d12011a.inp", UnitSystem::InLbfS);
  EXPECT_EQ(deck.model.nodes().size(), 11u);  // grids 1, 11, ..., 101
  EXPECT_EQ(deck.solution, "12");
  // The condensed model keeps the whole mass along z: NASTRAN's grid point weight, 10.005046
  // (the beam's 0.005046 and the CONM2's 10).
  const SparseMatrix mass = assemble(deck.model).mass;
  Vector along_z = Vector::Zero(mass.rows());
  for (Index i = static_cast<Index>(Dof::Uz); i < mass.rows(); i += kDofsPerNode) along_z[i] = 1;
  EXPECT_NEAR(along_z.dot(mass * along_z), 10.005046, 1e-9);
  std::ifstream in(dir + "expected.json");
  const nlohmann::json expected = nlohmann::json::parse(in);
  ModalOptions o;
  o.count = 6;
  const ModalResult r = ModalSolver(build_linear_system(deck.model), o).solve(0.0);
  ASSERT_GE(r.modes.size(), 6u);
  for (const auto& m : expected["results"]["real_eigenvalues_2016"]) {
    const std::size_t k = m["mode"].get<std::size_t>() - 1;
    const double hz = m["cycles"].get<double>();
    SCOPED_TRACE(k);
    if (hz == 0) {
      EXPECT_TRUE(r.modes[k].rigid_body);
      continue;
    }
    EXPECT_NEAR(r.modes[k].natural_frequency / (2 * std::numbers::pi), hz, 1e-6 * hz);
  }
  // Without the OMIT1 the beam is the full model: its higher modes fall (Guyan stiffens them).
  std::ifstream text(dir + "d12011a.inp");
  std::string full((std::istreambuf_iterator<char>(text)), std::istreambuf_iterator<char>());
  const std::size_t omit = full.find("\nOMIT1");
  full.erase(omit + 1, full.find("\nPARAM", omit) - omit);
  const NastranImport whole = import_nastran_string(full, "whole.inp", UnitSystem::InLbfS);
  EXPECT_EQ(whole.model.nodes().size(), 101u);
  const ModalResult rf = ModalSolver(build_linear_system(whole.model), o).solve(0.0);
  EXPECT_LT(rf.modes[5].natural_frequency, r.modes[5].natural_frequency * (1 - 5e-4));
  // Omitting the 90 grids' T3 but not their R2 (OMIT1 3) keeps them with their R2 in the a-set,
  // and each T3 follows statically. A larger a-set is a larger Ritz basis: each frequency lies
  // between the full beam's and the every-tenth grid's (to round-off).
  std::string part((std::istreambuf_iterator<char>(std::ifstream(dir + "d12011a.inp").rdbuf())),
                   std::istreambuf_iterator<char>());
  part.replace(part.find("OMIT1   53"), 10, "OMIT1   3 ");
  const NastranImport partial = import_nastran_string(part, "part.inp", UnitSystem::InLbfS);
  EXPECT_EQ(partial.model.nodes().size(), 101u);
  ASSERT_EQ(partial.model.constraints().size(), 90u);
  EXPECT_EQ(partial.model.describe_dof(partial.model.constraints()[0].dependent), "node 2 uz");
  const ModalResult rp = ModalSolver(build_linear_system(partial.model), o).solve(0.0);
  for (std::size_t k = 0; k < 6; ++k) {
    if (r.modes[k].rigid_body) continue;
    const double f = rp.modes[k].natural_frequency;
    EXPECT_LE(f, r.modes[k].natural_frequency * (1 + 1e-9)) << k;
    EXPECT_GE(f, rf.modes[k].natural_frequency * (1 - 1e-9)) << k;
  }
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// A CBUSH between grids 2 m apart, its spring at S along GA → GB: grid 1 clamped, a tip load F
// at grid 2. Rigid arms carry the load to the spring: the tip moves F/k_y + F a² / k_rz
// sideways (a = (1 − S) L, the arm from the spring to the tip) and turns F a / k_rz. The
// displacements are about 1e-4 m and the solve is direct: 1e-12 m is round-off, 1e-8 of them.
TEST(NastranBush, ACbushBetweenGridsApartActsAtItsSpringPoint) {
  const double ky = 2e6, kz = 3e6, kry = 4e5, krz = 5e5, f = 100.0, length = 2.0;
  const auto deck = [&](const std::string& s, const std::string& force) {
    return "SOL 101\nCEND\nSPC = 1\nLOAD = 7\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,2.,0.,0.\n"
           "CONM2,20,2,,1.\n,1.,,1.,,,1.\nSPC1,1,123456,1\nCBUSH,10,11,1,2,,,,0\n," +
           s + "\nPBUSH,11,K,1.+7,2.+6,3.+6,1.+5,4.+5,5.+5\n" + force + "ENDDATA\n";
  };
  for (double s : {0.5, 0.0, 0.25}) {
    SCOPED_TRACE(s);
    const double a = (1 - s) * length;
    const NastranImport y = import_nastran_string(
        deck(fmt::format("{:.2f}", s), "FORCE,7,2,,100.,0.,1.,0.\n"), "bush.bdf", UnitSystem::SI);
    Vector fy = Vector::Zero(y.model.dof_count());
    for (const NodalLoad& l : y.load_sets.at(7)) fy[l.dof] += l.value;
    const Vector q = static_deflection(y.model, build_linear_system(y.model), fy);
    EXPECT_NEAR(q[global_dof(1, Dof::Uy)], f / ky + f * a * a / krz, 1e-12);
    EXPECT_NEAR(q[global_dof(1, Dof::Rz)], f * a / krz, 1e-12);
    const NastranImport z = import_nastran_string(
        deck(fmt::format("{:.2f}", s), "FORCE,7,2,,100.,0.,0.,1.\n"), "bush.bdf", UnitSystem::SI);
    Vector fz = Vector::Zero(z.model.dof_count());
    for (const NodalLoad& l : z.load_sets.at(7)) fz[l.dof] += l.value;
    const Vector qz = static_deflection(z.model, build_linear_system(z.model), fz);
    EXPECT_NEAR(qz[global_dof(1, Dof::Uz)], f / kz + f * a * a / kry, 1e-12);
    EXPECT_NEAR(qz[global_dof(1, Dof::Ry)], -f * a / kry, 1e-12);
    // Written as TOML, the support keeps its spring point.
    const std::string toml = model_to_toml(y.model, "bush.bdf");
    EXPECT_NE(toml.find("spring_point = ["), std::string::npos);
    const RotorModel back = read_model_string(toml, "bush.toml");
    EXPECT_LE(SparseMatrix(assemble(back).stiffness - assemble(y.model).stiffness).norm(),
              1e-9 * assemble(y.model).stiffness.norm());
  }
}

}  // namespace
}  // namespace rubdyn
