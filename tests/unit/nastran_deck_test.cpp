// NASTRAN bulk data read by NASTRAN's rules, and bad decks reported with file and line: the
// number forms, the three field formats and their continuations giving the same model, and
// each kind of error a deck can hold.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/detail/bulk_data.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/io/model_file.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/nastran_import.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

TEST(BulkNumbers, NastransRealFormsAreRead) {
  EXPECT_DOUBLE_EQ(*bulk::parse_real("7.4851-4"), 7.4851e-4);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("1.+5"), 1e5);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("2.D3"), 2000.0);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("-.5E-3"), -5e-4);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("+.5"), 0.5);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("5."), 5.0);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("1.0e+08"), 1e8);
  EXPECT_DOUBLE_EQ(*bulk::parse_real("-3.-2"), -0.03);
  for (const char* bad : {"1", "1.2.3", "E5", "1.-", "1.E", "abc", ".", "", "1.5x", "--1."})
    EXPECT_FALSE(bulk::parse_real(bad).has_value()) << bad;
  EXPECT_EQ(*bulk::parse_integer("+12"), 12);
  EXPECT_EQ(*bulk::parse_integer("-7"), -7);
  EXPECT_FALSE(bulk::parse_integer("1.").has_value());
  EXPECT_FALSE(bulk::parse_integer("+").has_value());
}

// A two-element cantilever of CBARs, in each field format.
const std::string kFree = R"(SOL 103
CEND
SPC = 1
BEGIN BULK
GRID,1,,0.,0.,0.
GRID,2,,1.,0.,0.
GRID,3,,2.,0.,0.
CBAR,1,10,1,2,0.,1.,0.
CBAR,2,10,2,3,0.,1.,0.
PBAR,10,20,0.01,8.3-6,2.1-6,1.-5,,,
,,,,,,,,
,.8333,.8333
MAT1,20,2.1+11,,.3,7800.
SPC1,1,123456,1
ENDDATA
)";

const std::string kSmall = R"(SOL 103
CEND
SPC = 1
BEGIN BULK
$-------2-------3-------4-------5-------6-------7-------8-------9-------
GRID           1              0.      0.      0.
GRID           2              1.      0.      0.
GRID           3              2.      0.      0.
CBAR           1      10       1       2      0.      1.      0.
CBAR           2      10       2       3      0.      1.      0.
PBAR          10      20    0.01  8.3-6   2.1-6   1.-5                    +PB1
+PB1                                                                      +PB2
+PB2       .8333   .8333
MAT1          20  2.1+11              .3   7800.
SPC1           1  123456       1
ENDDATA
)";

const std::string kLarge = R"(SOL 103
CEND
SPC = 1
BEGIN BULK
GRID*                  1                              0.              0.
*                     0.
GRID*                  2                              1.              0.
*                     0.
GRID*                  3                              2.              0.
*                     0.
CBAR           1      10       1       2      0.      1.      0.
CBAR           2      10       2       3      0.      1.      0.
PBAR*                 10              20            0.01           8.3-6
*                  2.1-6            1.-5
*
*
*                  .8333           .8333
MAT1*                 20          2.1+11                              .3
*                  7800.
SPC1           1  123456       1
ENDDATA
)";

Matrix dense(const SparseMatrix& m) { return Matrix(m); }

TEST(BulkFormats, FreeSmallAndLargeFieldsGiveTheSameModel) {
  const NastranImport free = import_nastran_string(kFree, "free.bdf", UnitSystem::SI);
  const AssembledMatrices a = assemble(free.model);
  EXPECT_EQ(free.model.fixed_dofs().size(), 6u);
  EXPECT_GT(a.stiffness.norm(), 0.0);
  for (const auto* text : {&kSmall, &kLarge}) {
    const NastranImport other = import_nastran_string(*text, "other.bdf", UnitSystem::SI);
    const AssembledMatrices b = assemble(other.model);
    EXPECT_EQ(other.model.fixed_dofs(), free.model.fixed_dofs());
    EXPECT_EQ((dense(b.stiffness) - dense(a.stiffness)).norm(), 0.0);
    EXPECT_EQ((dense(b.mass) - dense(a.mass)).norm(), 0.0);
  }
  // K1 = K2 = .8333 read from the third line: the bars are shear-flexible.
  const auto* bar = dynamic_cast<const FrameBeam*>(free.model.elements().front().get());
  ASSERT_NE(bar, nullptr);
  EXPECT_DOUBLE_EQ(*bar->section().shear_factor1, 0.8333);
  EXPECT_DOUBLE_EQ(bar->section().i2, 2.1e-6);
}

// The message of the InputError `text` raises, or "" if it raises none.
std::string import_error(const std::string& text) {
  try {
    import_nastran_string(text, "bad.bdf", UnitSystem::SI);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string with_line(const std::string& line) {
  std::string deck = kFree;
  deck.insert(deck.find("ENDDATA"), line + "\n");
  return deck;
}

TEST(BadDecks, EachErrorNamesFileLineAndCard) {
  // Line 15 is the inserted card's (the deck's ENDDATA moves down).
  const struct {
    std::string deck, expect;
  } cases[] = {
      {with_line("CFOO,1,2,3"), "bad.bdf:15:1: 'CFOO 1': unknown or unsupported card 'CFOO'"},
      {with_line("RBE2,5,1,123456,2"), "bad.bdf:15:1: 'RBE2 5': the RBE2 card is not supported"},
      {with_line("GRID,2,,5.,0.,0."),
       "bad.bdf:15:1: 'GRID 2 field 2 (ID)': grid 2 is defined "
       "twice (first at bad.bdf:6)"},
      {with_line("CBAR,3,11,2,3,0.,1.,0."), "'CBAR 3 field 3 (PID)': there is no PBAR 11"},
      {with_line("CBAR,3,10,2,9,0.,1.,0."), "'CBAR 3 field 5 (GB)': there is no GRID 9"},
      {with_line("CONM2,7,3,,1"),
       "'CONM2 7 field 5 (M)': expected a real number, got the "
       "integer '1' (NASTRAN's reals have a decimal point: '1.')"},
      {with_line("CONM2,7,3,,1.2.3"), "'CONM2 7 field 5 (M)': expected a real number, got '1.2.3'"},
      {with_line("SPC,1,3,7,0.1"), "'SPC 1 field 5 (D)': enforced displacements"},
      {with_line("CBAR,3,10,2,2,0.,1.,0."), "'CBAR 3': beam element: its ends must be apart"},
      {with_line("CBAR,3,10,2,3,1.,0.,0."),
       "the orientation vector (1, 0, 0) is along the beam's "
       "axis"},
      {with_line("CELAS2,9,1.,3,7"),
       "'CELAS2 9 field 5 (C)': expected DOF components, digits "
       "1-6"},
      {with_line("GRID,4,1,5.,0.,0."),
       "'GRID 4 field 3 (CP)': grid positions in a coordinate "
       "system other than the basic one"},
  };
  for (const auto& c : cases) {
    const std::string message = import_error(c.deck);
    EXPECT_NE(message.find(c.expect), std::string::npos) << "got: " << message;
  }
  // A case control's SPC set that does not exist, and SPC sets with no case control to choose.
  std::string deck = kFree;
  deck.replace(deck.find("SPC = 1"), 7, "SPC = 4");
  EXPECT_NE(import_error(deck).find("there is no SPC, SPC1 or SPCADD set 4"), std::string::npos);
  const std::string bulk_only = kFree.substr(kFree.find("BEGIN BULK"));
  EXPECT_NE(import_error(bulk_only).find("no case control SPC = n chooses one"), std::string::npos)
      << import_error(bulk_only);
  EXPECT_NE(import_error(bulk_only).find("bad.bdf:11:1"), std::string::npos)
      << import_error(bulk_only);  // at the SPC1 card
  std::string orphan = kFree;
  orphan.insert(orphan.find("GRID,1"), ",1.,2.\n");
  EXPECT_NE(import_error(orphan).find("bad.bdf:5:1: a continuation line with no card before it"),
            std::string::npos)
      << import_error(orphan);
}

TEST(BadDecks, IncludeFilesAreFollowedAndTheirErrorsNameTheirOwnLines) {
  const auto dir = std::filesystem::temp_directory_path() / "rubdyn_nastran_include";
  std::filesystem::create_directories(dir);
  const std::string bulk =
      kFree.substr(kFree.find("GRID"), kFree.find("ENDDATA") - kFree.find("GRID"));
  std::ofstream(dir / "part.bdf") << bulk;
  std::ofstream(dir / "main.dat")
      << "SOL 103\nCEND\nSPC = 1\nBEGIN BULK\nINCLUDE 'part.bdf'\nENDDATA\n";
  const NastranImport deck = import_nastran_deck((dir / "main.dat").string(), UnitSystem::SI);
  EXPECT_EQ(deck.model.nodes().size(), 3u);
  std::ofstream(dir / "part.bdf") << bulk << "CFOO,1\n";
  try {
    import_nastran_deck((dir / "main.dat").string(), UnitSystem::SI);
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("part.bdf:11:1: 'CFOO 1'"), std::string::npos) << e.what();
  }
  std::ofstream(dir / "part.bdf") << "INCLUDE 'part.bdf'\n";
  EXPECT_THROW(import_nastran_deck((dir / "main.dat").string(), UnitSystem::SI), InputError);
  std::ofstream(dir / "main.dat") << "BEGIN BULK\nINCLUDE 'missing.bdf'\nENDDATA\n";
  EXPECT_THROW(import_nastran_deck((dir / "main.dat").string(), UnitSystem::SI), InputError);
  std::filesystem::remove_all(dir);
}

TEST(BulkModel, WtmassScalesEveryMassAndConm2sProductsOfInertiaChangeSign) {
  std::string deck = with_line("CONM2,7,3,,2.,0.,0.,0.\n,1.,0.5,2.,0.,0.,3.\nPARAM,WTMASS,0.5");
  const NastranImport scaled = import_nastran_string(deck, "w.bdf", UnitSystem::SI);
  const NastranImport plain = import_nastran_string(
      with_line("CONM2,7,3,,2.,0.,0.,0.\n,1.,0.5,2.,0.,0.,3."), "p.bdf", UnitSystem::SI);
  EXPECT_NEAR((dense(assemble(scaled.model).mass) - 0.5 * dense(assemble(plain.model).mass)).norm(),
              0.0, 1e-12 * dense(assemble(plain.model).mass).norm());
  // The CONM2 on grid 3 (DOFs 12-17): I21 = 0.5 enters the tensor as −0.5.
  const Matrix m = dense(assemble(plain.model).mass);
  const Matrix bars =
      dense(assemble(import_nastran_string(kFree, "b.bdf", UnitSystem::SI).model).mass);
  EXPECT_DOUBLE_EQ(m(12 + 3, 12 + 4) - bars(12 + 3, 12 + 4), -0.5);
  EXPECT_DOUBLE_EQ(m(12, 12) - bars(12, 12), 2.0);
}

TEST(BulkModel, MaterialsFollowNastransRulesForABlankConstant) {
  // E and NU: G = E/(2(1+NU)); E and G: NU from them; G and NU: E.
  const auto shear_modulus = [](const std::string& mat1) {
    std::string deck = kFree;
    deck.replace(deck.find("MAT1"), deck.find('\n', deck.find("MAT1")) - deck.find("MAT1"), mat1);
    const NastranImport d = import_nastran_string(deck, "m.bdf", UnitSystem::SI);
    const auto* bar = dynamic_cast<const FrameBeam*>(d.model.elements().front().get());
    return std::make_pair(bar->material().youngs_modulus, bar->material().shear_modulus);
  };
  EXPECT_DOUBLE_EQ(shear_modulus("MAT1,20,2.6,,.3,7800.").second, 1.0);
  EXPECT_DOUBLE_EQ(shear_modulus("MAT1,20,2.6,1.,,7800.").second, 1.0);
  EXPECT_DOUBLE_EQ(shear_modulus("MAT1,20,,1.,.3,7800.").first, 2.6);
  EXPECT_NE(import_error(with_line("MAT1,21,,,.3")).find("E and G may not both be blank"),
            std::string::npos);
}

TEST(ModelFiles, ADeckNeedsItsUnitsAndATomlModelStatesItsOwn) {
  const auto dir = std::filesystem::temp_directory_path() / "rubdyn_model_file";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "c.bdf") << kFree;
  try {
    read_model_or_deck((dir / "c.bdf").string(), std::nullopt);
    ADD_FAILURE() << "expected an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a NASTRAN deck carries no units"), std::string::npos);
  }
  const ModelFile f = read_model_or_deck((dir / "c.bdf").string(), UnitSystem::InLbfS);
  EXPECT_EQ(f.model.units(), UnitSystem::InLbfS);
  std::ofstream(dir / "m.toml") << "[units]\nsystem = \"SI\"\n";
  EXPECT_THROW(read_model_or_deck((dir / "m.toml").string(), UnitSystem::SI), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rubdyn
