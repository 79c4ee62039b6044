// A deck's analysis set (NASTRAN's a-set): ASET, ASET1, OMIT and OMIT1 condense the model onto
// the DOFs they keep by Guyan's static reduction, a component at a time. The condensed DOFs of a
// kept grid follow the a-set statically as linear constraints. Checked against the closed form
// of a two-mass chain condensed by hand, between the ASET and OMIT ways of saying the same set,
// and for the errors of sets that break their rules.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

// Grid 1 (2 kg) on k1 = 1e4 to ground along x and ky = 5e4 along y; grid 2 (3 kg) on k2 = 3e4
// from grid 1 along x; everything else held.
std::string chain(const std::string& set, const std::string& more = "") {
  return "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n"
         "CONM2,11,1,,2.\nCONM2,12,2,,3.\nCELAS2,21,1.+4,1,1\nCELAS2,22,3.+4,1,1,2,1\n"
         "CELAS2,23,5.+4,1,2\nSPC1,1,3456,1\nSPC1,1,23456,2\n" +
         set + more + "ENDDATA\n";
}

NastranImport deck(const std::string& text) {
  return import_nastran_string(text, "aset.bdf", UnitSystem::SI);
}

std::string error(const std::string& text) {
  try {
    deck(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// Closed form of the chain with grid 1's x omitted: u1 = t u2 with t = k2 / (k1 + k2), so the
// a-set's x stiffness is k1 k2 / (k1 + k2) and its mass m2 + t² m1; grid 1's y stays, ky / m1.
TEST(DeckAnalysisSet, OmittingOneComponentGivesTheHandCondensedChain) {
  const double k1 = 1e4, k2 = 3e4, ky = 5e4, m1 = 2, m2 = 3, t = k2 / (k1 + k2);
  const NastranImport omitted = deck(chain("OMIT,1,1\n"));
  const RotorModel& m = omitted.model;
  EXPECT_EQ(m.nodes().size(), 2u);
  ASSERT_EQ(m.constraints().size(), 1u);
  const LinearConstraint& c = m.constraints()[0];
  EXPECT_EQ(m.describe_dof(c.dependent), "node 1 ux");
  ASSERT_EQ(c.terms.size(), 1u);
  EXPECT_EQ(m.describe_dof(c.terms[0].first), "node 2 ux");
  EXPECT_NEAR(c.terms[0].second, t, 1e-14);
  ModalOptions o;
  o.count = 2;
  const ModalResult r = ModalSolver(build_linear_system(m), o).solve(0.0);
  ASSERT_EQ(r.modes.size(), 2u);
  const double wx = std::sqrt(k1 * k2 / (k1 + k2) / (m2 + t * t * m1)), wy = std::sqrt(ky / m1);
  EXPECT_NEAR(r.modes[0].natural_frequency, wx, 1e-12 * wx);
  EXPECT_NEAR(r.modes[1].natural_frequency, wy, 1e-12 * wy);

  // The same a-set named by ASET, ASET1 or OMIT1: the same matrices.
  for (const std::string& same :
       {std::string("ASET,1,2,2,1\n"), std::string("ASET1,1,2\nASET1,2,1\n"),
        std::string("OMIT1,1,1\n")}) {
    SCOPED_TRACE(same);
    const RotorModel other = deck(chain(same)).model;
    const SparseMatrix a = assemble(m).stiffness, b = assemble(other).stiffness;
    EXPECT_LE(SparseMatrix(a - b).norm(), 1e-12 * a.norm());
    const SparseMatrix ma = assemble(m).mass, mb = assemble(other).mass;
    EXPECT_LE(SparseMatrix(ma - mb).norm(), 1e-12 * ma.norm());
    EXPECT_EQ(other.constraints().size(), 1u);
  }
}

// An RBE2's dependent grid is neither kept nor condensed: it stays, following the a-set through
// its link (here grid 3 on grid 2, 1 m further along x, so its ux is grid 2's).
TEST(DeckAnalysisSet, ADependentGridFollowsTheASetThroughItsLink) {
  const RotorModel m = deck(chain("OMIT,1,1\n", "GRID,3,,2.,0.,0.\nRBE2,31,2,123456,3\n")).model;
  EXPECT_EQ(m.nodes().size(), 3u);
  const Vector q = [&] {
    Vector independent = Vector::Zero(m.dof_count());
    independent[global_dof(m.node_index(2), Dof::Ux)] = 1.0;
    return Vector(m.constraint_map() * independent);
  }();
  EXPECT_NEAR(q[global_dof(m.node_index(3), Dof::Ux)], 1.0, 1e-14);
  EXPECT_NEAR(q[global_dof(m.node_index(1), Dof::Ux)], 0.75, 1e-14);
}

// The condensed model goes out as TOML with its matrix element as a [[superelement]] whose
// DMIGs are in the matrices file beside it; read back, the same matrices and constraints.
TEST(DeckAnalysisSet, TheCondensedModelIsWrittenWithItsMatricesFile) {
  const RotorModel m = deck(chain("OMIT,1,1\n")).model;
  EXPECT_THROW(model_to_toml(m, "aset.bdf"), ModelError);  // a matrix element needs the file
  const ModelText text = model_to_toml_files(m, "aset.bdf", "aset.dmig.bdf");
  EXPECT_NE(text.toml.find("[[superelement]]"), std::string::npos);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rubdyn_aset_written";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "aset.dmig.bdf") << text.matrices;
  std::ofstream(dir / "aset.toml") << text.toml;
  const RotorModel back = read_model_file((dir / "aset.toml").string());
  std::filesystem::remove_all(dir);
  const AssembledMatrices a = assemble(m), b = assemble(back);
  EXPECT_LE(SparseMatrix(a.stiffness - b.stiffness).norm(), 1e-12 * a.stiffness.norm());
  EXPECT_LE(SparseMatrix(a.mass - b.mass).norm(), 1e-12 * a.mass.norm());
  EXPECT_LE(SparseMatrix(back.constraint_map() - m.constraint_map()).norm(), 1e-14);
}

// A middle grid condensed out: the grids after it renumber, and what acts on them (a FORCE, a
// TIC) follows. Grid 2 carries no mass, so the condensed chain is exact: k2 and k3 in series.
TEST(DeckAnalysisSet, WhatActsOnTheGridsAfterACondensedOneFollowsThem) {
  const NastranImport d = deck(
      "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nGRID,1,,0.,0.,0.\nGRID,2,,1.,0.,0.\n"
      "GRID,3,,2.,0.,0.\nCONM2,11,1,,2.\nCONM2,13,3,,3.\nCELAS2,21,1.+4,1,1\n"
      "CELAS2,22,3.+4,1,1,2,1\nCELAS2,23,6.+4,2,1,3,1\nSPC1,1,23456,1,THRU,3\nOMIT1,1,2\n"
      "FORCE,5,3,,10.,1.,0.,0.\nTIC,6,3,1,.01\nENDDATA\n");
  EXPECT_EQ(d.model.nodes().size(), 2u);
  ASSERT_EQ(d.load_sets.at(5).size(), 1u);
  EXPECT_EQ(d.model.describe_dof(d.load_sets.at(5)[0].dof), "node 3 ux");
  EXPECT_EQ(d.model.describe_dof(d.initial_sets.at(6)[0].dof), "node 3 ux");
  // Two masses on k1 and k = k2 k3 / (k2 + k3) = 2e4: ω² from det(K − ω² M) = 0.
  const double k1 = 1e4, k = 2e4, m1 = 2, m3 = 3;
  const double b = (k1 + k) / m1 + k / m3, c = k1 * k / (m1 * m3);
  ModalOptions o;
  o.count = 2;
  const ModalResult r = ModalSolver(build_linear_system(d.model), o).solve(0.0);
  ASSERT_EQ(r.modes.size(), 2u);
  const double w1 = std::sqrt((b - std::sqrt(b * b - 4 * c)) / 2),
               w2 = std::sqrt((b + std::sqrt(b * b - 4 * c)) / 2);
  // To 1e-10: the eigensolver's round-off on a stiffness spread of 6 (and the root's).
  EXPECT_NEAR(r.modes[0].natural_frequency, w1, 1e-10 * w1);
  EXPECT_NEAR(r.modes[1].natural_frequency, w2, 1e-10 * w2);
}

TEST(DeckAnalysisSet, ASetThatBreaksARuleIsAnErrorAtItsCard) {
  // A TIC on a condensed component of a kept grid: a transient could not give it its own.
  EXPECT_NE(error(chain("OMIT,1,1\n", "TIC,6,1,1,.01\n")).find("node 1 ux is condensed out"),
            std::string::npos);
  EXPECT_NE(error(chain("OMIT,1,1\nASET,2,1\n")).find("give one of them"), std::string::npos);
  EXPECT_NE(error(chain("ASET,1,2,2,13\n")).find("node 2 uz is fixed (SPC, GRID PS or AUTOSPC)"),
            std::string::npos);
  EXPECT_NE(error(chain("OMIT1,12,1\n", "FORCE,5,1,,10.,1.,0.,0.\n")).find("out of the a-set"),
            std::string::npos)
      << error(chain("OMIT1,12,1\n", "FORCE,5,1,,10.,1.,0.,0.\n"));
  EXPECT_NE(error(chain("OMIT1,1,9\n")).find("there is no GRID 9"), std::string::npos);
}

}  // namespace
}  // namespace rubdyn
