// Bad model input gets a clear error: file, line, column, key and what was expected. These tests
// feed deliberately broken variants of a small valid model and check the message parts.
#include <gtest/gtest.h>

#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/model_writer.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

const std::string kValid = R"(name = "two-node"
[units]
system = "SI"
[[material]]
name = "steel"
E = 2.1e11
nu = 0.3
rho = 7800.0
[[node]]
id = 1
z = 0.0
[[node]]
id = 2
z = 0.5
[[shaft]]
nodes = [1, 2]
material = "steel"
outer_diameter = 0.05
[[disk]]
node = 2
mass = 10.0
polar_inertia = 0.1
diametral_inertia = 0.05
[[support]]
node = 1
kxx = 1e8
kyy = 1e8
[damping]
model = "none"
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// Parses `text` expecting an InputError; returns it for inspection.
InputError expect_error(const std::string& text) {
  try {
    read_model_string(text, "model.toml");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError({}, "", "");
}

TEST(ModelReader, ReadsAValidModel) {
  const RotorModel m = read_model_string(kValid, "model.toml");
  EXPECT_EQ(m.name(), "two-node");
  EXPECT_EQ(m.units(), UnitSystem::SI);
  EXPECT_EQ(m.nodes().size(), 2u);
  EXPECT_EQ(m.elements().size(), 3u);
  EXPECT_EQ(m.dof_count(), 12);
}

TEST(ModelReader, UnknownKeyIsAnErrorWithItsLine) {
  const InputError e = expect_error(replace(kValid, "mass = 10.0\n", "mass = 10.0\nmas = 3\n"));
  EXPECT_EQ(e.key(), "disk[1].mas");
  EXPECT_EQ(e.where().file, "model.toml");
  EXPECT_EQ(e.where().line, 22);
  EXPECT_NE(std::string(e.what()).find("model.toml:22:"), std::string::npos) << e.what();
  EXPECT_NE(e.detail().find("unknown key"), std::string::npos);
}

TEST(ModelReader, AnUnknownKeySuggestsTheKeyMeant) {
  // A typo within a third of the key's length, and the names other tools use for ours.
  const InputError typo = expect_error(replace(kValid, "mass = 10.0\n", "mass = 10.0\nmas = 3\n"));
  EXPECT_NE(typo.detail().find("did you mean 'mass'?"), std::string::npos) << typo.what();
  const InputError bearing = expect_error(replace(kValid, "[[support]]", "[[bearing]]"));
  EXPECT_EQ(bearing.key(), "bearing");
  EXPECT_NE(bearing.detail().find("did you mean 'support'?"), std::string::npos) << bearing.what();
  const InputError far =
      expect_error(replace(kValid, "mass = 10.0\n", "mass = 10.0\ncolour = 3\n"));
  EXPECT_EQ(far.detail().find("did you mean"), std::string::npos) << far.what();
}

TEST(ModelReader, UnknownTopLevelTableIsAnError) {
  const InputError e = expect_error(kValid + "[bearing]\nk = 1\n");
  EXPECT_EQ(e.key(), "bearing");
}

TEST(ModelReader, MissingRequiredKeyNamesIt) {
  const InputError e = expect_error(replace(kValid, "outer_diameter = 0.05\n", ""));
  EXPECT_EQ(e.key(), "shaft[1].outer_diameter");
  EXPECT_NE(e.detail().find("missing"), std::string::npos);
}

TEST(ModelReader, WrongTypeSaysWhatWasExpected) {
  const InputError e = expect_error(replace(kValid, "E = 2.1e11", "E = \"steel-ish\""));
  EXPECT_EQ(e.key(), "material[1].E");
  EXPECT_NE(e.detail().find("expected a positive number, got a string"), std::string::npos)
      << e.detail();
  EXPECT_EQ(e.where().line, 6);
  EXPECT_EQ(e.where().column, 5);
}

TEST(ModelReader, NegativeDiameterIsRejected) {
  const InputError e =
      expect_error(replace(kValid, "outer_diameter = 0.05", "outer_diameter = -0.05"));
  EXPECT_EQ(e.key(), "shaft[1].outer_diameter");
}

TEST(ModelReader, InnerDiameterMustBeBelowOuter) {
  const InputError e = expect_error(
      replace(kValid, "outer_diameter = 0.05", "outer_diameter = 0.05\ninner_diameter = 0.05"));
  EXPECT_EQ(e.key(), "shaft[1].inner_diameter");
}

TEST(ModelReader, UndefinedNodeIsNamed) {
  const InputError e = expect_error(replace(kValid, "node = 2\nmass", "node = 7\nmass"));
  EXPECT_EQ(e.key(), "disk[1].node");
  EXPECT_NE(e.detail().find("node 7 is not defined"), std::string::npos);
}

TEST(ModelReader, DuplicateNodeIsAnError) {
  const InputError e = expect_error(replace(kValid, "id = 2\n", "id = 1\n"));
  EXPECT_EQ(e.key(), "node[2].id");
}

TEST(ModelReader, ZeroLengthElementIsAnError) {
  const InputError e = expect_error(replace(kValid, "z = 0.5", "z = 0.0"));
  EXPECT_EQ(e.key(), "shaft[1].nodes");
  EXPECT_NE(e.detail().find("zero-length"), std::string::npos);
}

TEST(ModelReader, NodeOffTheShaftWithoutMassIsAnError) {
  const InputError e =
      expect_error(replace(kValid, "[[shaft]]", "[[node]]\nid = 3\nz = 1.0\n[[shaft]]"));
  EXPECT_EQ(e.key(), "node[3]");
  EXPECT_NE(e.detail().find("no mass"), std::string::npos);
}

TEST(ModelReader, UnitSystemMustBeNamed) {
  EXPECT_EQ(expect_error(replace(kValid, "system = \"SI\"", "system = \"imperial\"")).key(),
            "units.system");
  EXPECT_EQ(expect_error(replace(kValid, "[units]\nsystem = \"SI\"\n", "")).key(), "units");
}

TEST(ModelReader, DampingMustBeExplicit) {
  const InputError missing = expect_error(replace(kValid, "[damping]\nmodel = \"none\"\n", ""));
  EXPECT_EQ(missing.key(), "damping");
  EXPECT_NE(missing.detail().find("model = \"none\", \"structural\" (g), \"modal\" (zeta) or "
                                  "\"rayleigh\""),
            std::string::npos)
      << missing.what();
  EXPECT_EQ(expect_error(replace(kValid, "model = \"none\"", "model = \"structural\"")).key(),
            "damping.g");
}

TEST(ModelReader, PoissonRatioAndShearModulusAreExclusive) {
  const InputError e = expect_error(replace(kValid, "nu = 0.3", "nu = 0.3\nG = 8e10"));
  EXPECT_EQ(e.key(), "material[1]");
  EXPECT_EQ(expect_error(replace(kValid, "nu = 0.3", "nu = 0.7")).key(), "material[1].nu");
}

TEST(ModelReader, DensityInLbmNeedsTheInchSystem) {
  const InputError e = expect_error(replace(kValid, "rho = 7800.0", "rho_lbm_per_in3 = 0.283"));
  EXPECT_EQ(e.key(), "material[1].rho_lbm_per_in3");
}

TEST(ModelReader, DensityInLbmIsConvertedWithGc) {
  std::string text = replace(kValid, "system = \"SI\"", "system = \"in-lbf-s\"");
  text = replace(text, "rho = 7800.0", "rho_lbm_per_in3 = 0.283");
  const RotorModel m = read_model_string(text, "model.toml");
  ASSERT_FALSE(m.elements().empty());
  // 0.283 lbm/in³ = 7.33e-4 lbf·s²/in⁴ (docs/theory.md §8.1).
  const Matrix mass = m.elements().front()->mass();
  EXPECT_GT(mass(0, 0), 0.0);
  EXPECT_NEAR(0.283 / kGcInPerS2, 7.33e-4, 1e-6);
}

TEST(ModelReader, SupportNeedsACoefficientAndOneAttachment) {
  EXPECT_EQ(expect_error(replace(kValid, "kxx = 1e8\nkyy = 1e8\n", "")).key(), "support[1]");
  EXPECT_EQ(expect_error(replace(kValid, "node = 1\nkxx", "nodes = [1, 2]\nnode = 1\nkxx")).key(),
            "support[1]");
  EXPECT_EQ(expect_error(replace(kValid, "kxx = 1e8", "kxx = -1e8")).key(), "support[1].kxx");
}

TEST(ModelReader, SupportNamesLabelTheirLoadsAndMustBeUniqueAndPlain) {
  const RotorModel m = read_model_string(
      replace(kValid, "[[support]]\n", "[[support]]\nname = \"bearing-1\"\n"), "model.toml");
  ASSERT_EQ(m.elements().size(), 3u);
  EXPECT_EQ(m.elements()[2]->name(), "bearing-1");
  const InputError spaces =
      expect_error(replace(kValid, "[[support]]\n", "[[support]]\nname = \"front bearing\"\n"));
  EXPECT_EQ(spaces.key(), "support[1].name");
  EXPECT_NE(spaces.detail().find("letters, digits"), std::string::npos) << spaces.what();
  const std::string twice = replace(kValid, "[[support]]\n", "[[support]]\nname = \"b\"\n") +
                            "[[support]]\nname = \"b\"\nnode = 2\nkxx = 1.0\n";
  const InputError duplicate = expect_error(twice);
  EXPECT_EQ(duplicate.key(), "support[2].name");
  EXPECT_NE(duplicate.detail().find("defined twice"), std::string::npos) << duplicate.what();
}

TEST(ModelReader, SyntaxErrorCarriesThePosition) {
  const InputError e = expect_error(replace(kValid, "E = 2.1e11", "E = = 2"));
  EXPECT_EQ(e.where().line, 6);
  EXPECT_NE(e.detail().find("TOML syntax error"), std::string::npos);
}

TEST(ModelReader, InfiniteValuesAreRejected) {
  EXPECT_EQ(expect_error(replace(kValid, "E = 2.1e11", "E = inf")).key(), "material[1].E");
}

TEST(ModelReader, FiniteButExtremeValuesAreErrorsAtTheirElement) {
  // Each passed `check` with a total mass of -nan, then failed later as "singular".
  struct Case {
    std::string from, to, key, line_text;
  };
  const Case cases[] = {
      {"E = 2.1e11", "E = 1e308", "shaft[1]", "not finite"},
      {"nu = 0.3", "G = 1e-300", "shaft[1]", "not finite"},
      {"outer_diameter = 0.05", "outer_diameter = 1e200", "shaft[1]", "not finite"},
      {"z = 0.5", "z = 1e308", "shaft[1]", "not finite"},
      {"mass = 10.0", "mass = 1e300", "disk[1]", "beyond"},
      {"kxx = 1e8", "kxx = 1e200", "support[1]", "beyond"},
  };
  for (const Case& c : cases) {
    const InputError e = expect_error(replace(kValid, c.from, c.to));
    EXPECT_EQ(e.key(), c.key) << c.to;
    EXPECT_NE(e.detail().find(c.line_text), std::string::npos) << c.to << ": " << e.detail();
    EXPECT_NE(e.detail().find("too large or too small"), std::string::npos) << e.detail();
  }
}

// kValid with a third node (id 3, z = 0.5, a second spool's) joined to node 2 by a support, and
// the spool tables `spools` after the nodes.
std::string with_spools(const std::string& spools) {
  std::string text =
      replace(kValid, "[[shaft]]", "[[node]]\nid = 3\nz = 0.5\n" + spools + "[[shaft]]");
  text = replace(text, "[damping]",
                 "[[disk]]\nnode = 3\nmass = 4.0\npolar_inertia = 0.02\ndiametral_inertia = 0.01\n"
                 "[[support]]\nnodes = [3, 2]\nkxx = 1e7\nkyy = 1e7\n[damping]");
  return text;
}

const std::string kTwoSpools = R"([[spool]]
name = "LP"
nodes = [1, 2]
[[spool]]
name = "HP"
nodes = [3]
speed_ratio = -1.5
)";

TEST(ModelReader, ReadsSpoolsWithTheirNodesAndRatios) {
  const RotorModel m = read_model_string(with_spools(kTwoSpools), "model.toml");
  ASSERT_EQ(m.spools().size(), 2u);
  EXPECT_EQ(m.spools()[0].name, "LP");
  EXPECT_EQ(m.spools()[0].speed_ratio, 1.0);
  EXPECT_EQ(m.spools()[1].speed_ratio, -1.5);
  EXPECT_EQ(m.node_spools(), (std::vector<int>{0, 0, 1}));
  // Without [[spool]] the whole model is one spool of every node.
  const RotorModel one = read_model_string(with_spools(""), "model.toml");
  ASSERT_EQ(one.spools().size(), 1u);
  EXPECT_EQ(one.spools()[0].name, "rotor");
  EXPECT_EQ(one.node_spools(), (std::vector<int>{0, 0, 0}));
  // A node on no spool does not turn: the disk there loses its gyroscopic terms.
  const RotorModel still =
      read_model_string(with_spools("[[spool]]\nname = \"LP\"\nnodes = [1, 2]\n"), "model.toml");
  EXPECT_EQ(still.node_spools()[2], kNoSpool);
}

TEST(ModelReader, SpoolErrorsNameTheirKey) {
  struct Case {
    std::string spools, key, text;
  };
  const Case cases[] = {
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2]\nspeed_ratio = 2.0\n", "spool[1].speed_ratio",
       "its speed ratio is 1"},
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2]\n[[spool]]\nname = \"HP\"\nnodes = [3]\n",
       "spool[2]", "give its speed_ratio"},
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2]\n[[spool]]\nname = \"HP\"\nnodes = [3]\n"
       "speed_ratio = 0.0\n",
       "spool[2].speed_ratio", "other than 0"},
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2]\n[[spool]]\nname = \"LP\"\nnodes = [3]\n"
       "speed_ratio = 2.0\n",
       "spool[2].name", "defined twice"},
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2]\n[[spool]]\nname = \"HP\"\nnodes = [3, 2]\n"
       "speed_ratio = 2.0\n",
       "spool[2].nodes", "node 2 is already on spool \"LP\""},
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 9]\n", "spool[1].nodes", "node 9 is not defined"},
      // Found by the fuzzer: a node twice in one spool read past the spools stored so far.
      {"[[spool]]\nname = \"LP\"\nnodes = [1, 2, 1]\n", "spool[1].nodes", "node 1 is listed twice"},
      {"[[spool]]\nname = \"LP\"\nnodes = []\n", "spool[1].nodes", "at least one node"},
      // The shaft joins nodes 1 and 2: on two spools, it has no one speed.
      {"[[spool]]\nname = \"LP\"\nnodes = [1]\n[[spool]]\nname = \"HP\"\nnodes = [2, 3]\n"
       "speed_ratio = 2.0\n",
       "shaft[1].nodes", "a shaft turns with one spool"},
      {"[[spool]]\nname = \"LP\"\nnodes = [1]\n", "shaft[1].nodes", "on no spool"},
  };
  for (const Case& c : cases) {
    const InputError e = expect_error(with_spools(c.spools));
    EXPECT_EQ(e.key(), c.key) << c.spools;
    EXPECT_NE(e.detail().find(c.text), std::string::npos) << c.spools << ": " << e.detail();
  }
}

TEST(ModelReader, MissingFileIsAnInputError) {
  try {
    read_model_file("/nonexistent/rotor.toml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rotor.toml"), std::string::npos);
  }
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// The structure's tables on the valid model: a strut from node 2 to a node 3 off the axis, a
// rigid mass there, a scalar spring and a clamp.
const std::string kStructure = R"(
[[node]]
id = 3
z = 0.5
x = 0.3
[[beam]]
nodes = [2, 3]
material = "steel"
orientation = [0.0, 0.0, 1.0]
area = 1e-4
i1 = 1e-9
i2 = 2e-9
j = 3e-9
[[rigid_mass]]
node = 3
mass = 2.0
inertia = [0.1, 0.1, 0.1]
offset = [0.0, 0.05, 0.0]
[[scalar_spring]]
node = 3
dof = "uy"
k = 1e6
[[fixed]]
nodes = [1]
dofs = ["uz", "rz"]
)";

TEST(ModelReader, ReadsTheStructuresTables) {
  const RotorModel m = read_model_string(kValid + kStructure, "model.toml");
  EXPECT_EQ(m.nodes().size(), 3u);
  EXPECT_EQ(m.nodes()[2].x, 0.3);
  EXPECT_EQ(m.elements().size(), 6u);
  EXPECT_EQ(m.fixed_dofs(), (std::vector<Index>{2, 5}));
}

TEST(ModelReader, TheStructuresTablesReportTheirErrorsAtTheirKeys) {
  const std::string s = kValid + kStructure;
  const struct {
    std::string from, to, key, detail;
  } cases[] = {
      {"orientation = [0.0, 0.0, 1.0]", "orientation = [0.3, 0.0, 0.0]", "beam[1].nodes",
       "is along the beam's axis"},
      {"orientation = [0.0, 0.0, 1.0]", "orientation = [1.0]", "beam[1].orientation",
       "expected [vx, vy, vz]"},
      {"area = 1e-4", "outer_diameter = 0.02\narea = 1e-4", "beam[1].area", "not both"},
      {"dofs = [\"uz\", \"rz\"]", "dofs = [\"uz\", \"uz\"]", "fixed[1].dofs", "listed twice"},
      {"dofs = [\"uz\", \"rz\"]", "dofs = [\"w\"]", "fixed[1].dofs", "'w' is not a DOF"},
      {"dofs = [\"uz\", \"rz\"]", "dofs = [\"all\", \"uz\"]", "fixed[1].dofs", "stands alone"},
      {"dof = \"uy\"\nk = 1e6", "dof = \"uy\"", "scalar_spring[1]", "needs k and/or c"},
      {"dof = \"uy\"\nk = 1e6", "dof = \"uy\"\nto_dof = \"ux\"\nk = 1.0", "scalar_spring[1].to_dof",
       "needs to_node"},
      {"inertia = [0.1, 0.1, 0.1]", "inertia = [0.1, 0.1, 0.1]\nproducts = [5.0, 0.0, 0.0]",
       "rigid_mass[1]", "negative eigenvalue"},
      {"x = 0.3", "x = 0.3\n[[shaft]]\nnodes = [2, 3]\nmaterial = \"steel\"\nouter_diameter = 0.05",
       "shaft[2].nodes", "are not on one line along the rotor axis (z)"},
  };
  for (const auto& c : cases) {
    const InputError e = expect_error(replace(s, c.from, c.to));
    EXPECT_EQ(e.key(), c.key) << e.what();
    EXPECT_NE(e.detail().find(c.detail), std::string::npos) << e.what();
  }
  // A rigid link: its node and nodes, and a fixed dependent DOF reported at the links.
  const RotorModel linked = read_model_string(
      s + "[[rigid_link]]\nnode = 2\nnodes = [3]\ndofs = [\"all\"]\n", "model.toml");
  EXPECT_EQ(linked.dependent_dofs().size(), 6u);
  const InputError self =
      expect_error(s + "[[rigid_link]]\nnode = 2\nnodes = [2]\ndofs = [\"ux\"]\n");
  EXPECT_EQ(self.key(), "rigid_link[1].nodes") << self.what();
  const InputError clamped =
      expect_error(s + "[[rigid_link]]\nnode = 2\nnodes = [1]\ndofs = [\"uz\"]\n");
  EXPECT_EQ(clamped.key(), "rigid_link") << clamped.what();
  EXPECT_NE(clamped.detail().find("is fixed"), std::string::npos) << clamped.what();
  // A node off every shaft and beam, without a rigid mass, and not clamped, has no mass.
  const InputError massless =
      expect_error(replace(s, "mass = 2.0\ninertia = [0.1, 0.1, 0.1]", "mass = 2.0") +
                   "[[node]]\nid = 9\nz = 1.0\n");
  EXPECT_EQ(massless.key(), "node[4]") << massless.what();
  EXPECT_NO_THROW(read_model_string(
      s + "[[node]]\nid = 9\nz = 1.0\n[[fixed]]\nnodes = [9]\ndofs = [\"all\"]\n", "model.toml"));
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(ModelReader, AShaftsOwnDampingIsReadAndItsErrorsNameTheirKey) {
  const auto shaft_with = [](const std::string& damping) {
    return replace(kValid, "outer_diameter = 0.05", "outer_diameter = 0.05\ndamping = " + damping);
  };
  const RotorModel rayleigh = read_model_string(
      shaft_with("{ model = \"rayleigh\", alpha = 1.5, beta = 2e-5 }"), "model.toml");
  const auto& shaft = dynamic_cast<const TimoshenkoShaft&>(*rayleigh.elements().front());
  EXPECT_EQ(shaft.own_damping().alpha, 1.5);
  EXPECT_EQ(shaft.own_damping().beta, 2e-5);
  EXPECT_TRUE(shaft.damping().isApprox(1.5 * shaft.mass() + 2e-5 * shaft.stiffness()));
  const RotorModel structural =
      read_model_string(shaft_with("{ model = \"structural\", g = 0.03 }"), "model.toml");
  EXPECT_EQ(structural.elements().front()->loss_factor(), 0.03);
  struct Case {
    std::string damping, key;
  };
  for (const Case& c : {Case{"{ model = \"rayleigh\", alpha = 1.0 }", "shaft[1].damping.beta"},
                        Case{"{ model = \"modal\", zeta = 0.1 }", "shaft[1].damping.model"},
                        Case{"{ model = \"structural\", g = -0.1 }", "shaft[1].damping.g"},
                        Case{"{ model = \"structural\", g = 0.1, reference_frequency_hz = 50 }",
                             "shaft[1].damping.reference_frequency_hz"}})
    EXPECT_EQ(expect_error(shaft_with(c.damping)).key(), c.key) << c.damping;
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// ROSS's tutorial disk, DiskElement.from_geometry(material=steel (ρ = 7810 kg/m³), width=0.07,
// i_d=0.05, o_d=0.28), which ROSS prints as m = 32.58972765, Id = 0.17808928, Ip = 0.32956362:
// the same to the half unit of its last printed digit.
TEST(ModelReader, ADiskFromGeometryHasTheInertiasRossGivesIt) {
  const std::string geometry =
      "[[disk]]\nnode = 2\nmaterial = \"ross_steel\"\nwidth = 0.07\ninner_diameter = 0.05\n"
      "outer_diameter = 0.28\n";
  const std::string material =
      "[[material]]\nname = \"ross_steel\"\nE = 211e9\nG = 81.2e9\nrho = 7810.0\n[[node]]";
  std::string text = replace(kValid, "[[node]]", material);
  text = replace(text,
                 "[[disk]]\nnode = 2\nmass = 10.0\npolar_inertia = 0.1\ndiametral_inertia = 0.05\n",
                 geometry);
  const RotorModel m = read_model_string(text, "model.toml");
  const auto& disk = dynamic_cast<const RigidDisk&>(*m.elements()[1]);
  EXPECT_NEAR(disk.properties().mass, 32.58972765, 5e-9);
  EXPECT_NEAR(disk.properties().diametral_inertia, 0.17808928, 5e-9);
  EXPECT_NEAR(disk.properties().polar_inertia, 0.32956362, 5e-9);
  // Both forms at once, or a hole wider than the disk, are errors at their keys.
  EXPECT_EQ(expect_error(replace(text, "width = 0.07\n", "width = 0.07\nmass = 3.0\n")).key(),
            "disk[1].material");
  EXPECT_EQ(expect_error(replace(text, "inner_diameter = 0.05", "inner_diameter = 0.3")).key(),
            "disk[1].inner_diameter");
  EXPECT_EQ(expect_error(replace(text, "width = 0.07\n", "")).key(), "disk[1].width");
  EXPECT_EQ(expect_error(replace(text, "\"ross_steel\"\nwidth", "\"brass\"\nwidth")).key(),
            "disk[1].material");
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

// A support with coefficients per speed: arrays with `speed_rpm`, numbers for every speed; the
// table is read, errors name the key, and the model written back reads to the same matrices.
TEST(ModelReader, ASupportsCoefficientsMayFollowTheSpeed) {
  const std::string table = replace(kValid, "kxx = 1e8\nkyy = 1e8\n",
                                    "speed_rpm = [0.0, 3000.0]\nkxx = [1e8, 3e8]\nkyy = 1e8\n"
                                    "kxy = [0.0, 2e7]\ncxx = [100.0, 50.0]\n");
  const RotorModel m = read_model_string(table, "model.toml");
  const SpringDamper* s = nullptr;
  for (const auto& e : m.elements())
    if (auto* d = dynamic_cast<const SpringDamper*>(e.get())) s = d;
  ASSERT_NE(s, nullptr);
  ASSERT_TRUE(s->speed_dependent());
  const double mid = rpm_to_rad_s(1500.0);
  EXPECT_DOUBLE_EQ(s->stiffness_at(mid)(0, 0), 2e8);
  EXPECT_DOUBLE_EQ(s->stiffness_at(mid)(1, 1), 1e8);
  EXPECT_DOUBLE_EQ(s->stiffness_at(mid)(0, 1), 1e7);
  EXPECT_DOUBLE_EQ(s->damping_at(mid)(0, 0), 75.0);
  EXPECT_DOUBLE_EQ(s->stiffness_at(rpm_to_rad_s(9000.0))(0, 0), 3e8);  // held beyond the table
  EXPECT_DOUBLE_EQ(s->stiffness()(0, 0), 1e8);                         // at rest
  // Written back (the writer takes structure models: a disk on the bearing): the same table.
  const RotorModel disk = read_model_string(
      test::jeffcott_model("speed_rpm = [0.0, 3000.0]\nkxx = [1e8, 3e8]\nkyy = 1e8\n"
                           "kxy = [0.0, 2e7]\ncxx = [100.0, 50.0]\n"),
      "disk.toml");
  const RotorModel again = read_model_string(model_to_toml(disk, "disk.toml"), "again.toml");
  const LinearRotorSystem a = build_linear_system(disk), b = build_linear_system(again);
  for (double rpm : {0.0, 1000.0, 2500.0, 4000.0}) {
    EXPECT_EQ(Matrix(a.stiffness_at(rpm_to_rad_s(rpm))), Matrix(b.stiffness_at(rpm_to_rad_s(rpm))))
        << rpm;
    EXPECT_EQ(Matrix(a.damping_at(rpm_to_rad_s(rpm))), Matrix(b.damping_at(rpm_to_rad_s(rpm))))
        << rpm;
  }

  InputError e = expect_error(replace(table, "kxx = [1e8, 3e8]", "kxx = [1e8, 2e8, 3e8]"));
  EXPECT_EQ(e.key(), "support[1].kxx");
  EXPECT_NE(e.detail().find("expected 2 values, one per speed"), std::string::npos) << e.what();
  e = expect_error(replace(kValid, "kxx = 1e8", "kxx = [1e8, 3e8]"));
  EXPECT_EQ(e.key(), "support[1].kxx");
  EXPECT_NE(e.detail().find("give 'speed_rpm' too"), std::string::npos) << e.what();
  e = expect_error(replace(table, "speed_rpm = [0.0, 3000.0]", "speed_rpm = [3000.0, 0.0]"));
  EXPECT_EQ(e.key(), "support[1].speed_rpm");
  e = expect_error(replace(table, "kxx = [1e8, 3e8]", "kxx = [1e8, -3e8]"));
  EXPECT_EQ(e.key(), "support[1].kxx");
}

}  // namespace
}  // namespace rubdyn

namespace rubdyn {
namespace {

TEST(ModelReader, ASupportFuseIsReadWithItsRules) {
  const std::string fused = replace(kValid, "kxx = 1e8\nkyy = 1e8\n",
                                    "kxx = 1e8\nkyy = 1e8\nfuse_load = 5e4\nfuse_residual = 0.1\n"
                                    "fuse_time = 0.002\n");
  const RotorModel m = read_model_string(fused, "model.toml");
  const SpringDamper* s = nullptr;
  for (const auto& e : m.elements())
    if (auto* d = dynamic_cast<const SpringDamper*>(e.get())) s = d;
  ASSERT_TRUE(s && s->fuse());
  EXPECT_EQ(s->fuse()->load, 5e4);
  EXPECT_EQ(s->fuse()->residual, 0.1);
  EXPECT_EQ(s->fuse()->time, 0.002);
  EXPECT_EQ(expect_error(replace(fused, "fuse_load = 5e4", "fuse_load = 0.0")).key(),
            "support[1].fuse_load");
  EXPECT_EQ(expect_error(replace(fused, "fuse_residual = 0.1", "fuse_residual = 1.0")).key(),
            "support[1].fuse_residual");
  EXPECT_EQ(expect_error(replace(fused, "fuse_time = 0.002", "fuse_time = -1.0")).key(),
            "support[1].fuse_time");
  const InputError e = expect_error(replace(fused, "fuse_load = 5e4\n", ""));
  EXPECT_EQ(e.key(), "support[1].fuse_residual");
  EXPECT_NE(e.detail().find("give 'fuse_load' too"), std::string::npos) << e.what();
  EXPECT_EQ(expect_error(replace(fused, "kxx = 1e8\n", "speed_rpm = [0.0]\nkxx = [1e8]\n")).key(),
            "support[1].fuse_load");
}

}  // namespace
}  // namespace rubdyn
