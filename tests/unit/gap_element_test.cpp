// The gap element (CGAP-like, interaction/gap_element.hpp): its law, tangents and two closed-form
// impacts — a mass on a gap to ground (a half sine of contact, elastic rebound) and two equal
// masses through a gap (they exchange velocities) — and its study input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/elements/node_mass.hpp"
#include "rubdyn/interaction/gap_element.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "support/tangent_check.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

const Eigen::Vector3d kAxis = Eigen::Vector3d(1, 2, 2) / 3.0;  // a skew unit direction

GapElementParameters gap(double opening, double ka, double kb = 0) {
  return {Eigen::Vector3d(1, 2, 2), opening, ka, kb};  // not unit: the element normalises it
}

TEST(GapElement, ItsLawIsContinuousAtTheOpeningAndCompressesAlongItsAxis) {
  const GapElement e("g", 0, gap(0.01, 2e4, 50));
  EXPECT_DOUBLE_EQ(e.compression(0.005), 50 * 0.005);               // open: KB δ
  EXPECT_DOUBLE_EQ(e.compression(0.01), 50 * 0.01);                 // continuous
  EXPECT_DOUBLE_EQ(e.compression(0.013), 2e4 * 0.003 + 50 * 0.01);  // KA (δ − U0) + KB U0
  ForceContribution out;
  const Vector q = 0.013 * kAxis;  // closing displacement 0.013 along the axis
  e.evaluate({}, q, Vector::Zero(3), out);
  const double f = 2e4 * 0.003 + 50 * 0.01;
  EXPECT_NEAR((out.force + f * kAxis).norm(), 0, 1e-12 * f);  // −F n on the node
  EXPECT_EQ(out.contacts, 1);
  EXPECT_NEAR(out.max_penetration, 0.003, 1e-15);
  for (double closing : {0.004, 0.016})  // open and closed, away from the kink
    test::expect_tangents_match(e, {}, closing * kAxis + Eigen::Vector3d(0.001, -0.002, 0.0005),
                                Vector::Zero(3), 0.01, 1.0);
}

TEST(GapElement, RefusesWhatHasNoMeaning) {
  EXPECT_THROW(GapElement("g", 0, {Eigen::Vector3d::Zero(), 0, 1e4, 0}), ModelError);
  EXPECT_THROW(GapElement("g", 0, gap(0, 0)), ModelError);
  EXPECT_THROW(GapElement("g", 0, gap(0, 1e4, -1)), ModelError);
  EXPECT_THROW(GapElement("g", 0, gap(0, 1e4, 2e4)), ModelError);
  // Only the translations the axis has a component on are its DOFs.
  EXPECT_EQ(GapElement("g", 2, {Eigen::Vector3d::UnitX(), 0, 1e4, 0}).dofs(),
            std::vector<Index>{global_dof(2, Dof::Ux)});
}

// Point masses of 2 kg (and unit inertia, their rotations held) at nodes 1 and 2, free to move.
Study free_masses(int count, const InteractionSpec& spec, double duration, double step) {
  std::vector<Node> nodes;
  std::vector<std::shared_ptr<const Element>> elements;
  std::vector<Index> fixed;
  for (int i = 0; i < count; ++i) {
    nodes.push_back({i + 1, 0.0, 0.0, 0.0});
    elements.push_back(std::make_shared<NodeMass>(
        i, rigid_body_mass(2.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero())));
    for (Dof d : {Dof::Rx, Dof::Ry, Dof::Rz}) fixed.push_back(global_dof(i, d));
  }
  Study s;
  s.title = "masses";
  s.model = std::make_shared<const RotorModel>("masses", UnitSystem::SI, nodes, elements,
                                               NoDamping{}, std::vector<Spool>{}, fixed);
  s.interactions = {spec};
  s.transient.duration = duration;
  s.transient.control.time_step = step;
  s.transient.initial = TransientSettings::Initial::Given;
  s.transient.q0 = Vector::Zero(s.model->dof_count());
  s.transient.v0 = Vector::Zero(s.model->dof_count());
  for (int i = 0; i < count; ++i) s.transient.probe_nodes.push_back(i);
  return s;
}

// A 2-kg mass flies at 0.5 m/s along the gap's axis (and 0.3 m/s across it) into a gap of
// 0.01 m to ground with KA = 2e4 N/m: contact lasts π √(m/KA) = 0.0314 s, the penetration
// peaks at v √(m/KA) = 0.005 m, and it leaves at −0.5 m/s; across the axis nothing changes.
// Average acceleration conserves the spring's energy, so the rebound speed is off only by the
// steps that straddle contact and release: 1e-3 at h = T/3000.
TEST(GapElement, AMassReboundsFromTheGapAsAHalfSine) {
  const double m = 2, ka = 2e4, v = 0.5, t_contact = std::numbers::pi * std::sqrt(m / ka);
  InteractionSpec spec{"gap", 1, std::nullopt, gap(0.01, ka)};
  Study s = free_masses(1, spec, 0.08, 1e-5);
  const Eigen::Vector3d across = Eigen::Vector3d(2, -1, 0).normalized();
  s.transient.v0.head(3) = v * kAxis + 0.3 * across;
  const TransientResult r = run(s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const InteractionHistory& h = r.interactions.at(0);
  double first = -1, last = -1, deepest = 0;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    if (h.contacts[k] == 0) continue;
    if (first < 0) first = r.time[k];
    last = r.time[k];
    deepest = std::max(deepest, h.max_penetration[k]);
  }
  EXPECT_NEAR(first, 0.01 / v, 2e-5);
  EXPECT_NEAR(last - first, t_contact, 3e-5);
  EXPECT_NEAR(deepest, v * std::sqrt(m / ka), 1e-3 * 0.005);
  const Eigen::Vector3d out = r.probe_velocity[0].row(r.time.size() - 1).head<3>().transpose();
  EXPECT_NEAR(out.dot(kAxis), -v, 1e-3 * v);
  EXPECT_NEAR(out.dot(across), 0.3, 1e-12);
}

// Mass 1 strikes mass 2 (at rest, equal mass) through the gap: momentum is conserved to
// round-off, and after the elastic impact they have exchanged velocities (to 1e-3, as above).
TEST(GapElement, TwoEqualMassesExchangeTheirVelocitiesThroughIt) {
  InteractionSpec spec{"gap", 1, 2, gap(0.002, 2e4)};
  Study s = free_masses(2, spec, 0.05, 1e-5);
  s.transient.v0.head(3) = 0.4 * kAxis;
  const TransientResult r = run(s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const Index last = static_cast<Index>(r.time.size()) - 1;
  const Eigen::Vector3d v1 = r.probe_velocity[0].row(last).head<3>().transpose();
  const Eigen::Vector3d v2 = r.probe_velocity[1].row(last).head<3>().transpose();
  EXPECT_NEAR((v1 + v2 - 0.4 * kAxis).norm(), 0, 1e-12);
  EXPECT_NEAR(v1.norm(), 0, 1e-3 * 0.4);
  EXPECT_NEAR(v2.dot(kAxis), 0.4, 1e-3 * 0.4);
  // The load recorded is the gap's on node 1: pushing it back along −n while closed.
  const InteractionHistory& h = r.interactions.at(0);
  for (Index k = 0; k <= last; ++k) {
    if (h.contacts[static_cast<std::size_t>(k)] > 0) {
      EXPECT_LE(h.load.row(k).head<3>().dot(kAxis), 0.0);
    }
  }
}

TEST(GapElement, IsReadFromAStudy) {
  const std::string head = test::disk_on_springs_model_table() +
                           "[speed]\nprofile = \"constant\"\nrpm = 0\n[transient]\nduration = "
                           "0.01\ntime_step = 1e-4\n[[interaction]]\ntype = \"gap_element\"\n"
                           "node = 1\n";
  const Study s = read_study_string(head +
                                        "direction = [0, 1, 0]\nopening = 1e-4\n"
                                        "closed_stiffness = 1e7\n",
                                    "gap.toml");
  const auto& p = std::get<GapElementParameters>(s.interactions.at(0).parameters);
  EXPECT_EQ(p.direction, Eigen::Vector3d::UnitY());
  EXPECT_EQ(p.opening, 1e-4);
  EXPECT_EQ(p.closed_stiffness, 1e7);
  EXPECT_EQ(p.open_stiffness, 0.0);
  for (const char* bad : {"direction = [0, 0, 0]\nclosed_stiffness = 1e7\n",
                          "direction = [0, 1]\nclosed_stiffness = 1e7\n", "direction = [0, 1, 0]\n",
                          "direction = [0, 1, 0]\nclosed_stiffness = 1e7\nopen_stiffness = 2e7\n",
                          "direction = [0, 1, 0]\nclosed_stiffness = 1e7\nfriction = 0.1\n"})
    test::expect_study_error(head + bad);
}

}  // namespace
}  // namespace rubdyn
