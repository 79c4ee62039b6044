// Rub-strip wear (theory.md §6.10): a 16-blade disk whirling on its steady unbalance orbit wears
// the strip lining the casing. Immediate wear leaves the envelope of the tips (the stable
// clearance) and stops at the strip's depth; Archard wear removes the area the friction work
// implies (k N v = (k/μ) × friction power); a steady rub wears down to the stable clearance and
// stops rubbing. The wear survives rejected steps (it is the run's state) and blade releases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/rotor_transient_system.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/interaction/gap_ring.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/study/run.hpp"
#include "support/tangent_check.hpp"
#include "support/test_models.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;
// A 10-kg disk on 1e6 N/m at 200 rad/s (below its 316 rad/s), whirling on e = 1 mm: the
// unbalance U = e (k − mΩ²)/Ω². Blade tips at 0.3 m, 0.5 mm from the casing.
constexpr double kMass = 10, kStiffness = 1e6, kSpeed = 200, kOrbit = 1e-3;
constexpr double kTip = 0.3, kClearance = 5e-4;

// With damping c (N·s/m) the orbit lags the unbalance by φ = atan(cΩ/(k − mΩ²)) and the
// unbalance is U = e |k − mΩ² + i cΩ|/Ω².
Study steady_whirl(double duration, double damping) {
  const RotorModel model = test::disk_on_springs(kMass, 0.1, 0.05, kStiffness, damping, 1e5);
  const double dynamic = kStiffness - kMass * kSpeed * kSpeed;
  const double unbalance = kOrbit * std::hypot(dynamic, damping * kSpeed) / (kSpeed * kSpeed);
  const double lag = std::atan2(damping * kSpeed, dynamic);
  Study study = test::unbalanced_at_constant_speed(model, kSpeed, unbalance, duration, 200);
  // The steady orbit from the start: x = e cos(Ωt − φ), y = e sin(Ωt − φ).
  const Index node = model.node_index(1);
  study.transient.initial = TransientSettings::Initial::Given;
  study.transient.q0 = Vector::Zero(model.dof_count());
  study.transient.v0 = Vector::Zero(model.dof_count());
  study.transient.q0[global_dof(node, Dof::Ux)] = kOrbit * std::cos(lag);
  study.transient.q0[global_dof(node, Dof::Uy)] = -kOrbit * std::sin(lag);
  study.transient.v0[global_dof(node, Dof::Ux)] = kOrbit * kSpeed * std::sin(lag);
  study.transient.v0[global_dof(node, Dof::Uy)] = kOrbit * kSpeed * std::cos(lag);
  return study;
}

// The whirl rubbing 16 tips through `strip`.
Study whirling_disk(const RubStripParameters& strip, double friction, double duration,
                    double damping = 0) {
  Study study = steady_whirl(duration, damping);
  BladedDiskParameters p;
  p.blades = 16;
  p.tip_radius = kTip;
  p.casing_radius = kTip + kClearance;
  p.stiffness = 1e6;
  p.friction = PiecewiseLinear(friction);
  p.wear = strip;
  study.interactions.push_back({"fan", 1, std::nullopt, p});
  return study;
}

RubStripParameters immediate(double depth) {
  RubStripParameters s;
  s.law = RubStripParameters::Law::Immediate;
  s.sectors = 64;
  s.depth = depth;
  return s;
}

RubStripParameters archard(double coefficient) {
  RubStripParameters s;
  s.law = RubStripParameters::Law::Archard;
  s.sectors = 64;
  s.coefficient = coefficient;
  return s;
}

// The right-hand rectangle rule of an interaction's recorded friction power (every step
// recorded): the sum Archard's wear takes of k N v, over k/μ.
double power_rectangles(const TransientResult& r, const InteractionHistory& h) {
  double sum = 0;
  for (std::size_t i = 1; i < r.time.size(); ++i)
    sum += (r.time[i] - r.time[i - 1]) * h.dissipated_power[i];
  return sum;
}

TEST(RubStripWear, ImmediateWearLeavesTheEnvelopeOfTheTipsAndNoForce) {
  // Two turns. Blade 0 sweeps the casing at R_b + e, so every angle is worn to e − g after the
  // first turn; the strip never pushes back, so the orbit stays the free one.
  const TransientResult r = run(whirling_disk(immediate(1e-3), 0.1, 2 * 2 * kPi / kSpeed));
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const InteractionHistory& h = r.interactions.front();
  ASSERT_EQ(h.wear_angles.size(), 64u);
  ASSERT_EQ(h.state.cols(), 65);
  for (int c : h.contacts) EXPECT_EQ(c, 0);
  // What the tips' history implies: each angle takes the deepest penetration into the unworn
  // strip of a tip on either chord beside it, over the recorded (every) step.
  Vector implied = Vector::Zero(64);
  const Matrix& orbit = r.probe_displacement.front();
  for (std::size_t i = 0; i < r.time.size(); ++i)
    for (int j = 0; j < 16; ++j) {
      const double beta = r.angle[i] + 2 * kPi * j / 16;
      const Eigen::Vector2d tip = orbit.row(static_cast<Index>(i)).head<2>().transpose() +
                                  kTip * Eigen::Vector2d(std::cos(beta), std::sin(beta));
      const double raw = tip.norm() - kTip - kClearance;
      if (!(raw > 0)) continue;
      double x = std::atan2(std::sin(beta), std::cos(beta)) / (2 * kPi) * 64;
      x -= 64 * std::floor(x / 64);
      const auto a = static_cast<Index>(std::floor(x)) % 64;
      implied[a] = std::max(implied[a], raw);
      implied[(a + 1) % 64] = std::max(implied[(a + 1) % 64], raw);
    }
  const Vector last = h.state.row(h.state.rows() - 1).transpose();
  for (Index k = 0; k < 64; ++k) {
    // To the rounding of a tip's angle right at a node, which may put it on either chord.
    EXPECT_NEAR(last[k], implied[k], 1e-8) << k;
    // And that is e − g, but for Newmark's orbit: within (ω h)² ≈ 2.5e-3 of e (measured 4e-4).
    EXPECT_NEAR(last[k], kOrbit - kClearance, 1e-3 * kOrbit) << k;
  }
  EXPECT_EQ(last[64], 0.0);  // no elastic energy was ever in the strip
  // Halfway through the first turn blades 0 and ±1 (whose tips reach e cos 22.5° − g beyond the
  // strip, more than half of e − g) have worn beyond half the depth over 180° + 2 × 22.5°: 40 of
  // the 64 angles, give or take the chords at the ends.
  const Index half = h.state.rows() / 4;
  Index worn = 0;
  for (Index k = 0; k < 64; ++k) worn += h.state(half, k) > 0.5 * (kOrbit - kClearance);
  EXPECT_GE(worn, 37);
  EXPECT_LE(worn, 43);
}

TEST(RubStripWear, AGapRingsElementsWearToTheOrbitAtTheirOwnAngles) {
  // The same whirl in 8 gap elements (U0 = 0.5 mm, KA = 1e6), two turns: immediate wear leaves
  // each element opened to e (its strip worn to e − g, to Newmark's orbit error) and no force;
  // Archard wears each by k Ω R ∫ N dt over its arc (the law itself is checked per step in
  // GapRingWear.EachElementWearsItsOwnAngleByItsLaw), some by more than others: the contacts,
  // as stiff as the disk's springs, push the orbit off its circle.
  for (const RubStripParameters& strip : {immediate(1e-3), archard(3e-10)}) {
    Study study = steady_whirl(2 * 2 * kPi / kSpeed, 0.0);
    GapRingParameters p;
    p.count = 8;
    p.start_angle = 0.1;
    p.opening = kClearance;
    p.closed_stiffness = 1e6;
    p.radius = kTip;
    p.wear = strip;
    study.interactions.push_back({"gaps", 1, std::nullopt, p});
    const TransientResult r = run(study);
    ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
    const InteractionHistory& h = r.interactions.front();
    ASSERT_EQ(h.wear_angles.size(), 8u);
    EXPECT_NEAR(h.wear_angles[3], 0.1 + 2 * kPi * 3 / 8, 1e-15);
    const Vector last = h.state.row(h.state.rows() - 1).transpose();
    for (Index k = 0; k < 8; ++k) {
      if (strip.law == RubStripParameters::Law::Immediate) {
        EXPECT_NEAR(last[k], kOrbit - kClearance, 1e-3 * kOrbit) << k;
      } else {
        EXPECT_GT(last[k], 0.0) << k;
        EXPECT_LT(last[k], kOrbit - kClearance) << k;
      }
    }
    if (strip.law == RubStripParameters::Law::Immediate) {
      for (int c : h.contacts) EXPECT_EQ(c, 0);
    } else {
      EXPECT_GT(last[8], 0.0);  // the wear's work
    }
  }
}

TEST(RubStripWear, ImmediateWearStopsAtTheStripsDepthWhereTheCasingTakesOver) {
  // A strip of 0.2 mm: worn through everywhere, and the casing behind it carries the tips.
  const TransientResult r = run(whirling_disk(immediate(2e-4), 0.0, 2 * 2 * kPi / kSpeed));
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const InteractionHistory& h = r.interactions.front();
  const Vector last = h.state.row(h.state.rows() - 1).transpose();
  // The casing pushes the disk off its free orbit, so not every angle is reached; none is worn
  // beyond the strip, and most are worn through.
  Index through = 0;
  for (Index k = 0; k < 64; ++k) {
    EXPECT_LE(last[k], 2e-4) << k;
    through += last[k] == 2e-4;
  }
  EXPECT_GT(through, 32);
  int most = 0;
  for (int c : h.contacts) most = std::max(most, c);
  EXPECT_GE(most, 1);  // the tips rubbed the casing behind the strip
}

TEST(RubStripWear, ArchardWearRemovesTheAreaTheFrictionWorkImplies) {
  // With friction μ and no damping, a tip's friction power is μ N v and Archard's area rate
  // k N v: the strip's worn area Σ w_k 2πR/S must be (k/μ) × the rub work.
  // k = 3e-10 m/N: a step wears h k K v/(2πR/S) = 1e-4 of a penetration (the wear is explicit:
  // the force over a step meets the depths at its start; k 300 times larger wore about 2 %
  // more than the friction work implies).
  const RubStripParameters s = archard(3e-10);
  const double mu = 0.1;
  const TransientResult r = run(whirling_disk(s, mu, 0.05));
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const InteractionHistory& h = r.interactions.front();
  const Index last = h.state.rows() - 1;
  const double arc = 2 * kPi * (kTip + kClearance) / 64;
  const double area = h.state.row(last).head(64).sum() * arc;
  // The wear is the right-hand rectangle rule of k N v over the steps (the force at each step's
  // end): from the recorded friction power, every step recorded.
  const double implied = s.coefficient / mu * power_rectangles(r, h);
  ASSERT_GT(area, 0);
  // A step's wear meets the depths at its start, the recorded power those at its end: they
  // differ by a step's wear over the penetration, h k K v/(2πR/S) = 1e-4 (measured 6e-5).
  EXPECT_NEAR(area, implied, 2e-4 * implied);
  // The rub work is the trapezoid rule: the two differ by h (P(T) − P(0))/2 (the run starts in
  // contact).
  const double ends = 0.5 * (r.time[1] - r.time[0]) *
                      std::abs(h.dissipated_power.back() - h.dissipated_power.front());
  EXPECT_NEAR(area, s.coefficient / mu * h.work.back(), s.coefficient / mu * ends + 2e-4 * implied);
  // The wear took elastic energy out of the contacts.
  EXPECT_GT(h.state(last, 64), 0.0);
}

TEST(RubStripWear, ASteadyRubWearsToAStableClearanceAndStopsRubbing) {
  // A damped whirl (5 %: c = 2ζ√(km)) that lags its unbalance by φ = 6.0°, so blade 0's tip
  // reaches e cos φ − g = 4.945e-4 m beyond the strip, the deepest of the 16. Archard wear wears
  // it down: the rub lightens as it goes (the worn depth approaches the envelope, the rub
  // pushing the orbit in less and less) and fades out.
  const RubStripParameters s = archard(3e-7);
  const double damping = 0.1 * std::sqrt(kStiffness * kMass);
  const TransientResult r = run(whirling_disk(s, 0.1, 1.0, damping));
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  const InteractionHistory& h = r.interactions.front();
  const double lag = std::atan2(damping * kSpeed, kStiffness - kMass * kSpeed * kSpeed);
  const double envelope =
      std::sqrt(kOrbit * kOrbit + kTip * kTip + 2 * kOrbit * kTip * std::cos(lag)) - kTip -
      kClearance;
  EXPECT_NEAR(h.max_penetration.front(), envelope, 1e-12);
  // Over the last tenth (3 turns), the deepest touch is below 2 % of the first interference
  // (measured 1.1 %), and the worn depth is the envelope all round to 2 % (measured 0.2–0.8 %
  // below it).
  const std::size_t rows = h.max_penetration.size();
  double late = 0;
  for (std::size_t i = rows - rows / 10; i < rows; ++i) late = std::max(late, h.max_penetration[i]);
  EXPECT_LT(late, 0.02 * envelope);
  const Vector last = h.state.row(h.state.rows() - 1).transpose();
  EXPECT_GT(last.head(64).minCoeff(), 0.98 * envelope);
  EXPECT_LE(last.head(64).maxCoeff(), envelope);
}

TEST(RubStripWear, TheWearIsTheRunsStateKeptByAcceptedStepsOnly) {
  // The integrator's protocol on the system's coupled state: a trial step's wear is dropped
  // unless the step is accepted, and a blade release keeps the strip as worn.
  Study study = whirling_disk(archard(3e-7), 0.1, 0.02);
  const StudySystem built = build(study);
  const RotorTransientSystem& system = *built.transient;
  CoupledState* stepper = system.coupled_state();
  ASSERT_NE(stepper, nullptr);
  Vector q = system.restrict(study.transient.q0), v = system.restrict(study.transient.v0);
  const Vector a = Vector::Zero(system.size());
  Vector g = Vector::Zero(system.size());
  const Vector before = system.force_state(0);
  stepper->predict(0.0, 1e-4);
  stepper->update(0.0, 1e-4, q, v, a, g, nullptr, nullptr);
  EXPECT_EQ(system.force_state(0), before);  // a trial only
  stepper->predict(0.0, 1e-4);               // rejected: tried again from the same state
  stepper->update(0.0, 1e-4, q, v, a, g, nullptr, nullptr);
  stepper->accept(1e-4);
  const Vector after = system.force_state(0);
  EXPECT_GT(after.head(64).sum(), 0.0);
  // Once, not twice: the rejected trial left nothing.
  const auto local = [&](const Vector& x) {  // element 0's DOFs of an active-DOF vector
    const auto& dofs = system.forces()[0]->dofs();
    Vector l(static_cast<Index>(dofs.size()));
    for (std::size_t i = 0; i < dofs.size(); ++i)
      l[static_cast<Index>(i)] = x[system.local_index(dofs[i])];
    return l;
  };
  Vector single = before;
  system.forces()[0]->advance_state(system.force_kinematics(0, system.kinematics(1e-4)), local(q),
                                    local(v), 1e-4, before, single);
  EXPECT_EQ(after, single);

  // A run through a blade release: the worn depths never fall back.
  BladeRelease release;
  release.node = study.model->node_index(1);
  release.time = 0.01;
  release.mass = 0.05;
  release.radius = 0.25;
  study.blade_releases.push_back(release);
  study.transient.duration = 0.02;
  const TransientResult r = run(study);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  const Matrix& worn = r.interactions.front().state;
  for (Index i = 1; i < worn.rows(); ++i)
    for (Index k = 0; k < 64; ++k) ASSERT_GE(worn(i, k), worn(i - 1, k)) << i << " " << k;
}

TEST(RubStripWear, AModalReductionRefusesAWearingStrip) {
  // The reduced system has no slot for the strip's state: refused, not run unworn.
  Study study = whirling_disk(immediate(1e-3), 0.0, 0.01);
  study.transient.initial = TransientSettings::Initial::Rest;
  study.transient.reduced_modes = 4;
  try {
    run(study);
    ADD_FAILURE() << "a reduced run took a wearing strip";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("keeps a state or DOFs of its"), std::string::npos)
        << e.what();
  }
}

// The same whirl in a radial gap of 0.5 mm (the rotor node itself rubs; rotor radius 0.3 m).
Study whirling_in_a_gap(const RubStripParameters& strip, double friction, double duration) {
  Study study = whirling_disk(strip, friction, duration);
  RadialGapParameters p;
  p.clearance = kClearance;
  p.stiffness = 1e7;
  p.friction = PiecewiseLinear(friction);
  p.radius = kTip;
  p.wear = strip;
  study.interactions = {{"rub", 1, std::nullopt, p}};
  return study;
}

TEST(RubStripWear, ARadialGapWearsTheStripToItsOrbitAndTheFrictionWorkImpliesTheArea) {
  // Immediate: one turn of the whirl wears every angle to e − g (the node sweeps them at e).
  const TransientResult a = run(whirling_in_a_gap(immediate(1e-3), 0.1, 2 * 2 * kPi / kSpeed));
  ASSERT_EQ(a.status, TransientResult::Status::Completed) << a.message;
  const InteractionHistory& h = a.interactions.front();
  const Vector last = h.state.row(h.state.rows() - 1).transpose();
  for (Index k = 0; k < 64; ++k) EXPECT_NEAR(last[k], kOrbit - kClearance, 1e-3 * kOrbit) << k;
  for (int c : h.contacts) EXPECT_EQ(c, 0);
  // Archard: the area is (k/μ) × the rectangle sum of the friction power, as for the blades.
  const RubStripParameters s = archard(3e-11);
  const double mu = 0.1;
  const TransientResult b = run(whirling_in_a_gap(s, mu, 0.05));
  ASSERT_EQ(b.status, TransientResult::Status::Completed) << b.message;
  const InteractionHistory& g = b.interactions.front();
  const double area = g.state.row(g.state.rows() - 1).head(64).sum() * 2 * kPi * kTip / 64;
  const double implied = s.coefficient / mu * power_rectangles(b, g);
  ASSERT_GT(area, 0);
  EXPECT_NEAR(area, implied, 2e-4 * implied);
}

// A force element in a fixed state of another's (for its tangents against central differences).
class InState final : public ForceElement {
 public:
  InState(const ForceElement& e, Vector state)
      : ForceElement(e.name(), e.dofs()), e_(e), state_(std::move(state)) {}
  std::string_view kind() const override { return e_.kind(); }
  int contact_points() const override { return 1; }

 private:
  void do_evaluate(const KinematicState& k, const Vector& q, const Vector& v,
                   ForceContribution& out) const override {
    e_.evaluate(k, q, v, state_, out);
  }
  const ForceElement& e_;
  Vector state_;
};

TEST(RubStripWear, AWornRadialGapsTangentsMatchFiniteDifferences) {
  // A worn profile is a profile: its slope between the strip's angles enters ν.
  RadialGapParameters p;
  p.clearance = 0.2;
  p.stiffness = 5e5;
  p.friction = PiecewiseLinear(0.1);
  p.radius = 10.0;
  p.wear.law = RubStripParameters::Law::Archard;
  p.wear.sectors = 16;
  p.wear.coefficient = 1e-9;
  const RadialGap gap("gap", 0, std::nullopt, p);
  Vector worn = Vector::Zero(17);
  for (Index k = 0; k < 16; ++k) worn[k] = 0.01 * (1 + std::sin(0.7 * static_cast<double>(k)));
  const InState e(gap, worn);
  Vector q(3), v(3);
  q << 0.19, -0.13, 0.0;
  v << 3.0, 7.0, 0.5;
  test::expect_tangents_match(e, {0, 0.3, 5.0, 0}, q, v, 0.2, 10.0);
}

TEST(RubStripWear, TheRubsWorkSplitsIntoFrictionAndWearOnceTheTipsLeave) {
  // A free spin at 300 rad/s: the damped disk (ζ = 0.3) thrown at 0.3 m/s into 16 tips at
  // 0.3 mm clearance, friction 0.1, an Archard strip (k = 1e-7). The disk bounces, rubs a few
  // times and settles inside the clearance. Once no tip touches, the work of the contacts on the
  // rotor and its spin (the energy budget's, closed to 1e-9 of the spin energy) has all gone
  // into friction and wear, W = ∫ μ N v dt + the wear's work, with no elastic energy left in
  // the contacts. Measured: W = 15.79 J, friction 15.74 J, wear 0.050 J (0.3 % of W), the split
  // off by 5.4e-5 of W: 1.7 % of the wear's work. That is the explicit wear step: the wear's work
  // is the elastic energy its new depths remove at the step's end, while the scheme meets them
  // from the next step on (h k K v S/(2πR) = 3e-3 here; 1e-6 left 46 %). Required: within a
  // tenth of the wear's work, which is more than a thousandth of W.
  const RotorModel model = test::sprung_disk(1e6, 0.0, 2000.0);
  const auto thrown = [&](double coefficient) {
    BladedDiskParameters p;
    p.blades = 16;
    p.tip_radius = kTip;
    p.casing_radius = kTip + 3e-4;
    p.stiffness = 1e6;
    p.friction = PiecewiseLinear(0.1);
    p.wear = archard(coefficient);
    const RotorTransientSystem system(build_linear_system(model), SpeedProfile::constant(0.0),
                                      LoadSet{}, {std::make_shared<BladedDisk>("fan", 0, p)}, {},
                                      FreeSpin{300.0, {}, std::nullopt});
    TransientSettings settings;
    settings.duration = 0.1;
    settings.control.time_step = 1e-5;
    settings.initial = TransientSettings::Initial::Given;
    settings.q0 = Vector::Zero(model.dof_count());
    settings.v0 = settings.q0;
    settings.v0[global_dof(0, Dof::Ux)] = 0.3;
    return run_transient(model, system, settings);
  };
  const TransientResult r = thrown(1e-7);
  ASSERT_EQ(r.status, TransientResult::Status::Completed) << r.message;
  EXPECT_TRUE(r.warnings.empty());
  // Ten times the wear per step (h k K v S/(2πR) = 0.0305, v = Ω R_b, R = R_c): warned of.
  const TransientResult coarse = thrown(1e-6);
  ASSERT_EQ(coarse.warnings.size(), 1u);
  EXPECT_NE(coarse.warnings[0].find("wears 0.0305 of a penetration"), std::string::npos)
      << coarse.warnings[0];
  const InteractionHistory& h = r.interactions.front();
  ASSERT_GT(*std::max_element(h.contacts.begin(), h.contacts.end()), 0);
  ASSERT_EQ(h.contacts.back(), 0);
  const double rub = -r.spin->energy.back().interactions;
  const double friction = h.work.back(), wear = h.state(h.state.rows() - 1, h.state.cols() - 1);
  EXPECT_GT(wear, 1e-3 * rub);
  EXPECT_GT(friction, 0.0);
  EXPECT_NEAR(friction + wear, rub, 0.1 * wear) << friction << " " << wear;
  double worst = 0;
  for (const EnergyBudgetRow& row : r.spin->energy) worst = std::max(worst, std::abs(row.residual));
  EXPECT_LT(worst, 1e-9 * r.spin->energy.front().spin_kinetic);
}

}  // namespace
}  // namespace rubdyn
