#include "rubdyn/interaction/squeeze_film_damper.hpp"

#include <fmt/format.h>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

constexpr double kPi = std::numbers::pi;

// Gauss–Legendre points per piece of the film. The integrand peaks where the film is thinnest;
// with the pieces split there the peak sits at an end, where 48 points integrate it to rounding
// up to ε = 0.95 and to 1e-12 at ε = 0.98 (theory.md §6.8).
constexpr int kQuadraturePoints = 48;

// The journal is refused this close to the housing: h = c (1 − ε) must stay well above 0.
constexpr double kLargestEccentricity = 0.995;

// Gauss–Legendre nodes and weights on [−1, 1]: Newton on P_n from Chebyshev's guesses.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(static_cast<std::size_t>(n), 0.0);
  w.assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), derivative = 0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1, p1 = 0;
      for (int k = 1; k <= n; ++k) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2.0 * k - 1) * z * p1 - (k - 1.0) * p2) / k;
      }
      derivative = n * (z * p0 - p1) / (z * z - 1);
      const double step = p0 / derivative;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    const auto lo = static_cast<std::size_t>(i), hi = static_cast<std::size_t>(n - 1 - i);
    x[lo] = -z;
    x[hi] = z;
    w[lo] = w[hi] = 2 / ((1 - z * z) * derivative * derivative);
  }
}

}  // namespace

SqueezeFilmDamper::SqueezeFilmDamper(std::string name, Index node,
                                     SqueezeFilmDamperParameters parameters)
    : ForceElement(std::move(name), {global_dof(node, Dof::Ux), global_dof(node, Dof::Uy)}),
      p_(parameters) {
  for (auto [value, what] : {std::pair{p_.radius, "the radius R"},
                             {p_.length, "the length L"},
                             {p_.clearance, "the clearance c"},
                             {p_.viscosity, "the viscosity"}})
    if (!(value > 0 && std::isfinite(value)))
      throw ModelError(fmt::format("squeeze-film damper: {} must be > 0, got {}", what, value));
  gauss_legendre(kQuadraturePoints, nodes_, weights_);
}

void SqueezeFilmDamper::do_evaluate(const KinematicState&, const Vector& q, const Vector& qdot,
                                    ForceContribution& out) const {
  using Vec2 = Eigen::Vector2d;
  using Mat2 = Eigen::Matrix2d;
  const Vec2 u(q[0], q[1]), ud(qdot[0], qdot[1]);
  const double c = p_.clearance, e = u.norm();
  if (!(e < kLargestEccentricity * c))
    throw RecoverableError(fmt::format(
        "squeeze-film damper \"{}\": the journal reaches the housing (eccentricity {:.4g} of the "
        "clearance); a stop at the clearance is a radial_gap beside it",
        name(), e / c));
  const double scale = p_.viscosity * p_.radius * std::pow(p_.length, 3);
  const bool full = p_.film == SqueezeFilmDamperParameters::Film::Full;
  const double speed = ud.norm();
  // The squeezed half (n·u̇ > 0) is centred on u̇'s direction; at rest, take the whole film at
  // half weight for the tangent (the mean over directions of the π film's).
  const bool whole = full || speed == 0;
  const double centre =
      whole ? (e > 0 ? std::atan2(u.y(), u.x()) : 0.0) : std::atan2(ud.y(), ud.x());
  const double half = whole ? kPi : kPi / 2, weight = full || speed > 0 ? 1.0 : 0.5;
  // Pieces ending at the thinnest film (θ = direction of u) when it lies inside.
  double ends[3] = {centre - half, centre + half, 0};
  int pieces = 1;
  if (e > 0) {
    const double thinnest = centre + std::remainder(std::atan2(u.y(), u.x()) - centre, 2 * kPi);
    if (std::abs(thinnest - centre) < half - 1e-12) {
      ends[2] = ends[1];
      ends[1] = thinnest;
      pieces = 2;
    }
  }
  Vec2 force = Vec2::Zero();
  Mat2 damping = Mat2::Zero(), stiffness = Mat2::Zero();
  double power = 0;
  for (int piece = 0; piece < pieces; ++piece) {
    const double a = ends[piece], b = ends[piece + 1], mid = 0.5 * (a + b), span = 0.5 * (b - a);
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const double theta = mid + span * nodes_[i], w = span * weights_[i];
      const Vec2 n(std::cos(theta), std::sin(theta));
      const double h = c - n.dot(u), squeeze = n.dot(ud);
      const double inv3 = 1 / (h * h * h);
      const Mat2 nn = n * n.transpose();
      force += (w * squeeze * inv3) * n;
      damping += (w * inv3) * nn;
      stiffness += (3 * w * squeeze * inv3 / h) * nn;
      power += w * squeeze * squeeze * inv3;
    }
  }
  // F = −μRL³ ∫ (n·u̇) n/h³; ∂F/∂u̇ = −μRL³ ∫ n nᵀ/h³ (the squeezed half's ends move with u̇,
  // but the integrand is 0 there); ∂F/∂u = −3μRL³ ∫ (n·u̇) n nᵀ/h⁴ (∂h/∂u = −n).
  out.force.head<2>() = -scale * force;
  out.d_force_d_qdot.topLeftCorner<2, 2>() = -scale * weight * damping;
  out.d_force_d_q.topLeftCorner<2, 2>() = -scale * stiffness;
  out.dissipated_power = scale * power;
  out.active = true;  // its damping is a tangent even at rest
}

std::vector<Eigen::Vector2d> SqueezeFilmDamper::clearance_outline() const {
  return circle_outline(p_.clearance, Eigen::Vector2d::Zero());
}

}  // namespace rubdyn
