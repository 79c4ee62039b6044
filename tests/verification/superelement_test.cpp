// A model condensed onto its attachment nodes (rubdyn export --boundary: Guyan's reduction, as
// DMIG) and used as a [[superelement]] of another model gives that model the full structure's
// behaviour: exactly in statics, and in dynamics where the condensed interior is massless. Here
// a clamped pylon of three beams carries a 40-kg rigid body at its tip, node 13.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/static_analysis.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/nastran_export.hpp"

namespace rubdyn {
namespace {

namespace fs = std::filesystem;

// The pylon: nodes 10 (clamped) to 13, steel beams of `density`, the body at 13.
std::string pylon(double density) {
  return fmt::format(R"(name = "pylon"
[units]
system = "SI"
[[material]]
name = "steel"
E = 2.1e11
nu = 0.3
rho = {}
[[node]]
id = 10
z = 0.0
[[node]]
id = 11
z = 0.0
y = 0.4
[[node]]
id = 12
z = 0.3
y = 0.8
[[node]]
id = 13
z = 0.3
y = 1.2
[[beam]]
nodes = [10, 11, 12, 13]
material = "steel"
orientation = [1.0, 0.0, 0.0]
outer_diameter = 0.08
inner_diameter = 0.06
[[rigid_mass]]
node = 13
mass = 40.0
inertia = [0.8, 0.5, 0.9]
offset = [0.05, 0.0, 0.1]
[[fixed]]
nodes = [10]
dofs = ["all"]
[damping]
model = "none"
)",
                     density);
}

// The body alone on the pylon's DMIG.
constexpr const char* kOnSuperelement = R"(name = "body"
[units]
system = "SI"
[[node]]
id = 13
z = 0.3
y = 1.2
[[rigid_mass]]
node = 13
mass = 40.0
inertia = [0.8, 0.5, 0.9]
offset = [0.05, 0.0, 0.1]
[[superelement]]
name = "pylon"
file = "pylon.bdf"
stiffness = "KRUBDYN"
[damping]
model = "none"
)";

class Superelement : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("rubdyn-superelement-" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  // The pylon of `density` condensed onto node 13 (its body's mass goes into M), and the body
  // model on its stiffness DMIG.
  RotorModel condensed(const RotorModel& full) {
    NastranExportOptions o;
    o.boundary = {13};
    std::ofstream(dir / "pylon.bdf") << model_to_bulk_data(full, o);
    std::ofstream(dir / "body.toml") << kOnSuperelement;
    return read_model_file((dir / "body.toml").string());
  }
  fs::path dir;
};

TEST_F(Superelement, AMasslessPylonCondensedIsExactInItsModes) {
  const RotorModel full = read_model_string(pylon(0.0), "pylon.toml");
  const RotorModel body = condensed(full);
  ModalOptions options;
  options.count = 6;
  const ModalResult a = ModalSolver(build_linear_system(full), options).solve(0.0);
  const ModalResult b = ModalSolver(build_linear_system(body), options).solve(0.0);
  ASSERT_EQ(a.modes.size(), 6u);
  ASSERT_EQ(b.modes.size(), 6u);
  // The six modes of the body on its massless pylon, to the digits the DMIG keeps.
  for (std::size_t k = 0; k < 6; ++k)
    EXPECT_NEAR(b.modes[k].natural_frequency, a.modes[k].natural_frequency,
                1e-9 * a.modes[k].natural_frequency)
        << k;
}

TEST_F(Superelement, AMassivePylonCondensedIsExactInStatics) {
  const RotorModel full = read_model_string(pylon(7800.0), "pylon.toml");
  const RotorModel body = condensed(full);
  // A force and a moment at node 13: the same deflection there (statics do not see the mass).
  const auto deflection = [](const RotorModel& m) {
    const LinearRotorSystem s = build_linear_system(m);
    Vector f = Vector::Zero(s.size());
    const Index n = m.node_index(13);
    f[global_dof(n, Dof::Ux)] = 1e3;
    f[global_dof(n, Dof::Uz)] = -2e3;
    f[global_dof(n, Dof::Ry)] = 150.0;
    const Vector q = static_deflection(m, s, f);
    return Vector(q.segment(global_dof(n, Dof::Ux), 6));
  };
  const Vector a = deflection(full), b = deflection(body);
  EXPECT_LT((a - b).norm(), 1e-10 * a.norm());
  EXPECT_GT(a.norm(), 1e-6);  // it does deflect
}

TEST_F(Superelement, ItsErrorsNameItsTableAndCards) {
  const RotorModel full = read_model_string(pylon(0.0), "pylon.toml");
  condensed(full);
  const auto error = [&](const std::string& text) {
    std::ofstream(dir / "bad.toml") << text;
    try {
      read_model_file((dir / "bad.toml").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string text = kOnSuperelement;
  EXPECT_NE(error(std::string(text).replace(text.find("\"KRUBDYN\""), 9, "\"KX\""))
                .find("has no DMIG named KX"),
            std::string::npos);
  EXPECT_NE(error(std::string(text).replace(text.find("pylon.bdf"), 9, "nothing.bdf"))
                .find("superelement[1].file"),
            std::string::npos);
  // The DMIG's grid 13 is not in a model whose node is 14.
  std::string other = text;
  other.replace(other.find("id = 13"), 7, "id = 14");
  other.replace(other.find("node = 13"), 9, "node = 14");
  EXPECT_NE(error(other).find("grid 13 is not a node of the model"), std::string::npos)
      << error(other);
  // A boundary node the model lacks, or one listed twice.
  NastranExportOptions o;
  o.boundary = {99};
  EXPECT_THROW(model_to_bulk_data(full, o), ModelError);
  o.boundary = {13, 13};
  EXPECT_THROW(model_to_bulk_data(full, o), ModelError);
}

// The engine system's pylon (examples/engine_system) is committed as the DMIG its model reads:
// it must stay the export of pylon.toml.
TEST(ExamplePylon, TheCommittedDeckIsTheExportOfItsModel) {
  const std::string dir = std::string(RUBDYN_EXAMPLES_DIR) + "/engine_system/";
  NastranExportOptions o;
  o.source = "pylon.toml";
  o.boundary = {201, 205, 216};
  std::ifstream in(dir + "pylon.bdf");
  const std::string committed(std::istreambuf_iterator<char>(in), {});
  EXPECT_EQ(committed, model_to_bulk_data(read_model_file(dir + "pylon.toml"), o))
      << "regenerate: rubdyn export pylon.toml --boundary 201,205,216 -o pylon.bdf";
}

}  // namespace
}  // namespace rubdyn
