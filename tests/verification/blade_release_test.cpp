// A blade released during the run (theory.md §2.11): the disk loses the blade's mass and inertia
// and the rest of it becomes an unbalance m_b r_b opposite the blade. Checked against the
// sudden-unbalance model in the limit of a light blade, against the closed-form steady orbit of
// the rotor without the blade, and for the continuity of the state and of the spin at the event.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

constexpr double kMass = 10.0, kStiffness = 1e6, kDamping = 200.0;  // kg, N/m, N·s/m
constexpr double kSpeed = 250.0;                                    // rad/s

// A disk on springs and dampers (lateral), torsion free; SI.
std::shared_ptr<const RotorModel> disk() {
  SupportCoefficients s;
  for (int d = 0; d < 5; ++d) s.stiffness(d, d) = kStiffness;
  s.damping(0, 0) = s.damping(1, 1) = kDamping;
  return std::make_shared<const RotorModel>(
      "disk", UnitSystem::SI, std::vector<Node>{{1, 0.0}},
      std::vector<std::shared_ptr<const Element>>{
          std::make_shared<RigidDisk>(0, DiskProperties{kMass, 0.2, 0.1}),
          std::make_shared<SpringDamper>(0, s)},
      NoDamping{});
}

Study study(double duration, double h) {
  Study s;
  s.title = "release";
  s.model = disk();
  s.speed = SpeedProfile::constant(kSpeed);
  s.transient.duration = duration;
  s.transient.control.time_step = h;
  s.transient.probe_nodes = {0};
  return s;
}

BladeRelease blade(double mass, double radius, double time) {
  BladeRelease b;
  b.node = 0;
  b.time = time;
  b.mass = mass;
  b.radius = radius;
  b.angle = 0.3;
  return b;
}

// The largest |ux − ux_ref| over the run, relative to the largest |ux_ref|.
double difference(const TransientResult& a, const TransientResult& reference) {
  const Matrix& x = a.probe_displacement[0];
  const Matrix& r = reference.probe_displacement[0];
  EXPECT_EQ(x.rows(), r.rows());
  return (x.col(0) - r.col(0)).cwiseAbs().maxCoeff() / r.col(0).cwiseAbs().maxCoeff();
}

TEST(BladeRelease, ALightBladeTendsToTheSuddenUnbalanceOfTheSameAmount) {
  // The same U = m_b r_b at the phase opposite the blade, from the same time: the runs differ by
  // the mass the disk lost, which falls linearly with m_b (ratio 10 for a tenth of the blade, 8 to
  // 12 allowed for the higher-order terms). Its size, about 4.4 m_b / m (measured), comes from
  // the frequency the lost mass raises by m_b / 2m: √(k/m) m_b / 2m · 0.19 s = 0.3 rad of phase
  // in the free vibration for m_b = 0.1 kg, and the forced response near resonance
  // (m Ω² / (k − m Ω²) = 1.7 times m_b / m); below 10 m_b / m required.
  std::vector<double> differences;
  for (double mb : {0.1, 0.01}) {
    const double radius = 0.01 / mb;  // U = 1e-2 kg·m for both
    Study released = study(0.2, 1e-5);
    released.blade_releases.push_back(blade(mb, radius, 0.01));
    Study sudden = study(0.2, 1e-5);
    sudden.loads.unbalances.push_back({0, mb * radius, 0.3 + std::numbers::pi, 0.01});
    const TransientResult a = run(released), b = run(sudden);
    ASSERT_EQ(a.status, TransientResult::Status::Completed) << a.message;
    ASSERT_EQ(a.events.size(), 1u);
    EXPECT_DOUBLE_EQ(a.events[0].time, 0.01);
    const double d = difference(a, b);
    EXPECT_LT(d, 10 * mb / kMass) << "m_b = " << mb;
    differences.push_back(d);
  }
  EXPECT_GT(differences[0] / differences[1], 8.0);
  EXPECT_LT(differences[0] / differences[1], 12.0);
}

TEST(BladeRelease, TheOrbitAfterwardsIsTheUnbalanceResponseOfTheRotorWithoutTheBlade) {
  // Steady state after the release: r = U Ω² / |k − (m − m_b) Ω² + i c Ω| (a Jeffcott disk, the
  // rest of the disk's mass). The free vibration the release starts decays as exp(−ζ ω t) with
  // ζ ω = c / 2m = 10 /s: after 1.5 s, e^{-15}. Matched to 1e-4 (the step's phase error
  // (Ω h)²/12 = 5e-7, the decay 3e-7); the intact disk's response is 28 % off, far outside it.
  const double mb = 1.0, radius = 0.02, U = mb * radius;
  Study s = study(1.5, 1e-5);
  s.blade_releases.push_back(blade(mb, radius, 0.02));
  const TransientResult r = run(s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const Matrix& q = r.probe_displacement[0];
  double steady = 0;
  for (Index i = 0; i < q.rows(); ++i)
    if (r.time[static_cast<std::size_t>(i)] > 1.4)
      steady = std::max(steady, std::hypot(q(i, 0), q(i, 1)));
  const auto response = [&](double m) {
    return U * kSpeed * kSpeed / std::hypot(kStiffness - m * kSpeed * kSpeed, kDamping * kSpeed);
  };
  EXPECT_NEAR(steady, response(kMass - mb), 1e-4 * response(kMass - mb));
  EXPECT_GT(std::abs(response(kMass) - response(kMass - mb)), 0.1 * response(kMass - mb));
}

TEST(BladeRelease, TheStateAndTheSpeedGoOnAcrossTheReleaseAndTheBudgetCloses) {
  // A free spin: at the release the displacement, velocity and Ω go on (the blade leaves with its
  // own momentum, so what stays keeps its velocity), J drops by m_b r_b², and the energy the blade
  // carries away is booked: the budget does not jump there (measured −1.86e-11 J before and
  // −1.87e-11 J after). Over the run it stays within Newton's tolerance: 1e-10 of the forces
  // (U Ω² = 6250 N) times the motion of a step, summed over 7000 steps, about 2e-8 J (measured
  // 1.5e-8 J); 1e-10 of the spin energy (6.25e-7 J) allowed.
  const double mb = 0.5, radius = 0.2;
  Study s = study(0.1, 1e-5);
  s.free_spin = SpoolTorques{};
  s.free_spin->drag_quadratic = 1e-5;
  s.blade_releases.push_back(blade(mb, radius, 0.03));
  const TransientResult r = run(s);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  std::size_t k = 0;
  while (r.time[k] < 0.03 - 1e-12) ++k;  // the row at the release: the rotor just before it
  ASSERT_LT(k + 1, r.time.size());
  // One step on: Ω changed only by its drag and unbalance torques over 1e-5 s.
  EXPECT_NEAR(r.speed[k + 1], r.speed[k], 1e-6 * kSpeed);
  EXPECT_NEAR(r.spin->kinetic_energy[k] - r.spin->kinetic_energy[k + 1],
              0.5 * mb * radius * radius * r.speed[k] * r.speed[k],
              1e-5 * r.spin->kinetic_energy[k]);
  const auto& e = r.spin->energy;
  double worst = 0;
  for (const EnergyBudgetRow& row : e) worst = std::max(worst, std::abs(row.residual));
  EXPECT_LT(worst, 1e-10 * e.front().spin_kinetic);
  EXPECT_LT(std::abs(e[k + 1].residual - e[k].residual), 1e-12 * e.front().spin_kinetic);
  EXPECT_GT(e.back().released, 0.5 * mb * radius * radius * r.speed[k] * r.speed[k] * 0.999);
}

TEST(BladeRelease, ABladeHeavierThanItsDiskIsRefusedNamingTheNode) {
  try {
    release_blade(*disk(), blade(kMass, 0.1, 0.0));
    FAIL() << "a blade as heavy as the disk was accepted";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("node 1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rubdyn
