#include "rubdyn/validation/annular_rub.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <complex>

#include "rubdyn/analysis/rub_stability.hpp"
#include "rubdyn/interaction/radial_gap.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/reference_models.hpp"

namespace rubdyn::validation {
namespace {

RotorModel rotor(const JeffcottRub& p) { return disk_on_springs(p.m, 0.02, 0.01, p.k, p.c, p.k); }

RadialGapParameters casing_parameters(const JeffcottRub& p, double mu) {
  RadialGapParameters gp;
  gp.clearance = p.g;
  gp.stiffness = p.kc;
  gp.friction = PiecewiseLinear(mu);
  return gp;
}

// The casing on the disk node (position 0).
std::shared_ptr<const ForceElement> casing(const JeffcottRub& p, double mu) {
  return std::make_shared<RadialGap>("casing", 0, std::nullopt, casing_parameters(p, mu));
}
InteractionSpec casing_spec(const RotorModel& model, const JeffcottRub& p, double mu) {
  return {"casing", model.nodes()[0].id, std::nullopt, casing_parameters(p, mu)};
}

LoadSet unbalance(const JeffcottRub& p) {
  LoadSet loads;
  loads.unbalances.push_back({0, p.u, 0.0, 0.0});
  return loads;
}

}  // namespace

std::vector<double> closed_form_rub_radii(const JeffcottRub& p, double w, double mu) {
  const double A = p.k - p.m * w * w + p.kc, B = p.c * w + mu * p.kc, C = p.kc * p.g,
               D = mu * p.kc * p.g, F = p.u * w * w;
  const double a = A * A + B * B, b = -2 * (A * C + B * D), cc = C * C + D * D - F * F;
  const double disc = b * b - 4 * a * cc;
  std::vector<double> r;
  if (disc < 0) return r;
  for (double s : {-1.0, 1.0}) {
    const double x = (-b + s * std::sqrt(disc)) / (2 * a);
    if (x > p.g) r.push_back(x);
  }
  return r;
}

double closed_form_rub_phase(const JeffcottRub& p, double w, double mu, double r) {
  const double A = p.k - p.m * w * w + p.kc, B = p.c * w + mu * p.kc;
  return std::atan2(B * r - mu * p.kc * p.g, A * r - p.kc * p.g);
}

ClosedFormStability closed_form_rub_stability(const JeffcottRub& p, double w, double mu, double r) {
  using C = std::complex<double>;
  const C w0 = r * std::exp(C(0, -closed_form_rub_phase(p, w, mu, r)));
  auto rhs = [&](const Eigen::Vector4d& x) {  // x = (Re w, Im w, Re ẇ, Im ẇ)
    const C z(x[0], x[1]), zd(x[2], x[3]);
    const double a = std::abs(z);
    const C contact = a > p.g ? -p.kc * (a - p.g) * C(1, mu) * z / a : C(0);
    const C zdd = (p.u * w * w + contact - p.c * (zd + C(0, w) * z) - p.k * z) / p.m -
                  C(0, 2 * w) * zd + w * w * z;
    return Eigen::Vector4d(x[2], x[3], zdd.real(), zdd.imag());
  };
  const Eigen::Vector4d x0(w0.real(), w0.imag(), 0, 0);
  Eigen::Matrix4d jac;
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector4d dx = Eigen::Vector4d::Zero();
    dx[j] = 1e-9 * (j < 2 ? r : r * w);
    jac.col(j) = (rhs(x0 + dx) - rhs(x0 - dx)) / (2 * dx[j]);
  }
  return {Eigen::EigenSolver<Eigen::Matrix4d>(jac).eigenvalues().real().maxCoeff() < 0,
          rhs(x0).norm() / (p.u * w * w / p.m)};
}

SettledRub settled_rub(const JeffcottRub& p, double w, double mu) {
  Study study;
  study.title = "Jeffcott rotor in an annular rub";
  study.model = std::make_shared<const RotorModel>(rotor(p));
  study.speed = SpeedProfile::constant(w);
  study.loads = unbalance(p);
  study.interactions = {casing_spec(*study.model, p, mu)};
  TransientSettings& t = study.transient;
  t.duration = 1.5;
  t.control.time_step = 2e-5;
  t.probe_nodes = {0};
  t.record_every = 5;
  const TransientResult r = run(study);
  double sum = 0, lo = 1e300, hi = 0;
  int n = 0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    if (r.time[i] < 1.3) continue;
    const auto row = static_cast<Index>(i);
    const double rad = std::hypot(r.probe_displacement[0](row, 0), r.probe_displacement[0](row, 1));
    sum += rad;
    lo = std::min(lo, rad);
    hi = std::max(hi, rad);
    ++n;
  }
  return {r.status, sum / n, hi - lo};
}

AnnularRubMeasurement measure_annular_rub(const ValidationInputs&) {
  const JeffcottRub p;
  AnnularRubMeasurement m;
  const double w = m.speed;
  for (double mu : {0.0, 0.02, 0.05, 0.1}) {
    AnnularRubCase c{mu, closed_form_rub_radii(p, w, mu), {}, {}};
    if (c.roots.size() == 1) {
      c.stability = closed_form_rub_stability(p, w, mu, c.roots[0]);
      c.settled = settled_rub(p, w, mu);
    }
    m.transients.push_back(c);
  }
  const LinearRotorSystem linear = build_linear_system(rotor(p));
  auto analyse = [&](double mu) { return rub_stability(linear, unbalance(p), {casing(p, mu)}, w); };
  auto closed_stable = [&](double mu, double r) {
    const ClosedFormStability c = closed_form_rub_stability(p, w, mu, r);
    m.worst_equilibrium_residual = std::max(m.worst_equilibrium_residual, c.equilibrium_residual);
    return c.stable;
  };
  for (double mu : {0.0, 0.05, 0.1}) {
    const RubStability s = analyse(mu);
    const double r = closed_form_rub_radii(p, w, mu).at(0);
    m.analysed.push_back({mu, s.radius, r, s.contacts, std::atan2(-s.steady[1], s.steady[0]),
                          closed_form_rub_phase(p, w, mu, r), s.stable(), closed_stable(mu, r)});
  }
  double lo = 0.05, hi = 0.1, lo_ref = 0.05, hi_ref = 0.1;
  for (int i = 0; i < 10; ++i) {
    const double mu = 0.5 * (lo + hi), mu_ref = 0.5 * (lo_ref + hi_ref);
    (analyse(mu).stable() ? lo : hi) = mu;
    (closed_stable(mu_ref, closed_form_rub_radii(p, w, mu_ref).at(0)) ? lo_ref : hi_ref) = mu_ref;
  }
  m.threshold = lo;
  m.closed_threshold = lo_ref;
  return m;
}

std::vector<ClaimResult> annular_rub_claims(const AnnularRubMeasurement& m) {
  // Stable rubs: circular (spread below 1e-3 of the radius) at the closed-form radius to 1e-4;
  // unstable ones not settled on (spread over 10 %); three stable and one unstable case.
  bool transient = true;
  int stable = 0, unstable = 0;
  std::vector<ClaimNumber> numbers;
  for (const AnnularRubCase& c : m.transients) {
    transient = transient && c.roots.size() == 1 && c.stability.equilibrium_residual < 1e-6 &&
                c.settled.status == TransientResult::Status::Completed;
    if (c.roots.size() != 1) continue;
    const double r = c.roots[0];
    if (c.stability.stable) {
      ++stable;
      transient = transient && std::abs(c.settled.radius - r) <= 1e-4 * r &&
                  c.settled.spread < 1e-3 * c.settled.radius;
      numbers.push_back({fmt::format("settled / closed-form radius - 1, mu = {}", c.mu),
                         c.settled.radius / r - 1, ""});
    } else {
      ++unstable;
      transient = transient && c.settled.spread > 0.1 * r;
      numbers.push_back({fmt::format("spread / closed-form radius, mu = {} (unstable)", c.mu),
                         c.settled.spread / r, ""});
    }
  }
  transient = transient && stable == 3 && unstable == 1;
  // rub_stability: radius to 1e-9, phase to 1e-9, stability as the closed form's; the threshold
  // to the bisection's width 1e-4, at the quoted 0.084.
  bool analysis = m.worst_equilibrium_residual < 1e-6 &&
                  std::abs(m.threshold - m.closed_threshold) <= 1e-4 &&
                  std::abs(m.threshold - 0.084) <= 0.001;
  double worst_radius = 0;
  for (const AnalysedRub& a : m.analysed) {
    analysis = analysis && std::abs(a.radius - a.closed_radius) <= 1e-9 * a.closed_radius &&
               a.contacts == 1 && std::abs(a.phase - a.closed_phase) <= 1e-9 &&
               a.stable == a.closed_stable;
    worst_radius = std::max(worst_radius, std::abs(a.radius / a.closed_radius - 1));
  }
  return {
      ClaimResult{
          .id = "annular-rub-transient",
          .figure = "Jeffcott full annular rub",
          .claim = "The steady synchronous full annular rub of a Jeffcott rotor in a rigid casing "
                   "(Black 1968; Choy & Padovan 1987): the transient settles on the closed-form "
                   "radius where that rub is stable, and not where it is unstable.",
          .measure = "Omega = 250 rad/s, mu = 0, 0.02, 0.05, 0.1; mean and spread of the radius "
                     "over the last 0.2 s of 1.5 s: stable roots to 1e-4 and circular to 1e-3, "
                     "the unstable one (mu = 0.1) spread over 10 %.",
          .numbers = numbers,
          .ours =
              fmt::format("{} stable rubs matched, {} unstable not settled on", stable, unstable),
          .reference = "closed-form radius |(A r - C) + i(B r - D)| = U Omega^2",
          .status = status_of(transient),
          .passed = transient,
          .note = "",
          .pictures = {}},
      ClaimResult{
          .id = "annular-rub-stability",
          .figure = "Jeffcott full annular rub",
          .claim = "rub_stability (the full model linearised in the rotor frame) reproduces the "
                   "closed-form steady rub, its phase and its friction threshold of instability.",
          .measure = "Radius and phase to 1e-9 at mu = 0, 0.05, 0.1; the threshold by bisection "
                     "on each, to 1e-4, at the quoted 0.084 to 1e-3.",
          .numbers = {{"largest radius error", worst_radius, ""},
                      {"threshold mu, rub_stability", m.threshold, ""},
                      {"threshold mu, closed form", m.closed_threshold, ""}},
          .ours = fmt::format("threshold mu = {:.4f} (closed form {:.4f})", m.threshold,
                              m.closed_threshold),
          .reference = "closed form, mu* = 0.084",
          .status = status_of(analysis),
          .passed = analysis,
          .note = "",
          .pictures = {}}};
}

}  // namespace rubdyn::validation
