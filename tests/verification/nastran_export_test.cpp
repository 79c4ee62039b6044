// A model written as a NASTRAN deck (io/nastran_export.hpp) and read back: the same matrices to
// the digits written (12 or 13, so 1e-11 of the largest entry), the same fixed DOFs and rigid
// links, and, at a spin speed, the same modes — the deck at rest with Ω G in its damping DMIG
// is the rotor at Ω.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/nastran_export.hpp"
#include "rubdyn/io/nastran_import.hpp"

namespace rubdyn {
namespace {

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

RotorModel round_trip(const RotorModel& model, double speed) {
  const std::string deck = model_to_bulk_data(model, {speed, "test"});
  return import_nastran_string(deck, "exported.bdf", model.units()).model;
}

// max |a − b| over max |b|: the digits the deck kept.
double difference(const SparseMatrix& a, const SparseMatrix& b) {
  const double scale = Matrix(b).cwiseAbs().maxCoeff();
  return scale == 0 ? Matrix(a).cwiseAbs().maxCoeff() : Matrix(a - b).cwiseAbs().maxCoeff() / scale;
}

TEST(NastranExport, TheReferenceRotorAtSpeedIsItsDeckAtRest) {
  const RotorModel rotor =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  const double speed = 523.6;  // 5000 rpm
  const RotorModel back = round_trip(rotor, speed);
  const LinearRotorSystem a = build_linear_system(rotor), b = build_linear_system(back);
  EXPECT_LT(difference(b.mass, a.mass), 1e-11);
  EXPECT_LT(difference(b.stiffness, a.stiffness_at(speed)), 1e-11);
  const SparseMatrix c = a.damping_at(speed) + speed * a.gyroscopic;
  EXPECT_LT(difference(b.damping, c), 1e-11);
  EXPECT_EQ(b.gyroscopic.nonZeros(), 0);  // a deck's elements do not spin: Ω G is in B2GG
  // The modes of the deck at rest are the rotor's at 5000 rpm, forward and backward apart, to
  // 1e-9 (measured: 4.1e-10 on the highest of the eight; the digits written, 1e-12 of each
  // entry, times the matrices' spread from axial to bending stiffness).
  ModalOptions options;
  options.count = 8;
  const ModalResult ra = ModalSolver(a, options).solve(speed);
  const ModalResult rb = ModalSolver(b, options).solve(0.0);
  ASSERT_EQ(ra.modes.size(), rb.modes.size());
  for (std::size_t k = 0; k < ra.modes.size(); ++k) {
    EXPECT_NEAR(rb.modes[k].natural_frequency, ra.modes[k].natural_frequency,
                1e-9 * ra.modes[k].natural_frequency);
    EXPECT_EQ(rb.modes[k].whirl, ra.modes[k].whirl) << k;
  }
}

TEST(NastranExport, FixedDofsRigidLinksAndDampingComeBack) {
  // The engine-physics rotor (clamped DOFs, structural damping) with a rigid body on a node of
  // its own, linked to node 3 by a rigid link.
  const std::string path = std::string(RUBDYN_EXAMPLES_DIR) + "/engine_physics/rotor.toml";
  const RotorModel model =
      read_model_string(text_of(path) +
                            "[[node]]\nid = 900\nz = 24.0\nx = 3.0\n[[rigid_mass]]\nnode = 900\n"
                            "mass = 0.05\ninertia = [0.2, 0.3, 0.4]\n[[rigid_link]]\nnode = 3\n"
                            "nodes = [900]\ndofs = [\"all\"]\n",
                        "linked.toml");
  ASSERT_FALSE(model.fixed_dofs().empty());
  const RotorModel back = round_trip(model, 0.0);
  EXPECT_EQ(back.fixed_dofs(), model.fixed_dofs());
  EXPECT_EQ(back.dependent_dofs(), model.dependent_dofs());
  ASSERT_EQ(back.nodes().size(), model.nodes().size());
  for (std::size_t i = 0; i < model.nodes().size(); ++i) {
    EXPECT_EQ(back.nodes()[i].id, model.nodes()[i].id);
    EXPECT_NEAR(back.nodes()[i].x, model.nodes()[i].x, 1e-12);
    EXPECT_NEAR(back.nodes()[i].z, model.nodes()[i].z, 1e-12);
  }
  const LinearRotorSystem a = build_linear_system(model), b = build_linear_system(back);
  EXPECT_LT(difference(b.mass, a.mass), 1e-11);
  EXPECT_LT(difference(b.stiffness, a.stiffness), 1e-11);
  EXPECT_LT(difference(b.damping, a.damping), 1e-11);
  EXPECT_GT(a.damping.nonZeros(), 0);
}

TEST(NastranExport, RefusesANodeIdNastranCannotHold) {
  const RotorModel rotor =
      read_model_file(std::string(RUBDYN_EXAMPLES_DIR) + "/reference_rotor/rotor.toml");
  std::vector<Node> nodes = rotor.nodes();
  nodes[0].id = 0;
  const RotorModel zero("zero", rotor.units(), nodes, rotor.elements(), rotor.damping());
  EXPECT_THROW(model_to_bulk_data(zero), ModelError);
}

}  // namespace
}  // namespace rubdyn
