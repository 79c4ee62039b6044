// Squeeze-film damper (theory.md §6.8): an oil film of radial clearance c between a journal (the
// rotor node, or its bearing housing) and the housing (ground, or a case node), of land radius R
// and length L, not rotating. Short-bearing Reynolds equation: the film's axially integrated
// pressure at the angle θ is μ L³ (n·u̇) / h³, with n = (cos θ, sin θ) and h = c − n·u; the
// force on the journal is F = −μ R L³ ∫ (n·u̇) n / h³ dθ, over the whole film or, cavitated
// (π film, Gümbel), over the half where the film is squeezed (n·u̇ > 0). A centring spring is a
// [[support]] beside it (linear, so the modal analyses see it too).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn {

struct SqueezeFilmDamperParameters {
  double radius = 0;     ///< R, the damper land's radius (length)
  double length = 0;     ///< L, the land's axial length (length)
  double clearance = 0;  ///< c, the radial clearance (length)
  double viscosity = 0;  ///< μ, the oil's dynamic viscosity (force·s/length²: reyn, Pa·s)
  enum class Film { Cavitated, Full };
  /// Cavitated: negative pressures are dropped (π film, the usual open-ended damper).
  /// Full: the whole film carries pressure (2π film, a sealed, pressurised damper).
  Film film = Film::Cavitated;
};

class SqueezeFilmDamper final : public ForceElement {
 public:
  /// Acts on the ux, uy DOFs of node position `node` (relative to a case node through
  /// CasingCoupled).
  SqueezeFilmDamper(std::string name, Index node, SqueezeFilmDamperParameters parameters);
  std::string_view kind() const override { return "squeeze_film_damper"; }
  int contact_points() const override { return 0; }
  /// Turns with nothing and depends on |u| and the whirl only: a synchronous circular whirl is
  /// an equilibrium in the rotating frame.
  bool axisymmetric() const override { return true; }
  std::vector<Eigen::Vector2d> clearance_outline() const override;
  const SqueezeFilmDamperParameters& parameters() const { return p_; }

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  SqueezeFilmDamperParameters p_;
  std::vector<double> nodes_, weights_;  ///< Gauss–Legendre on [−1, 1]
};

}  // namespace rubdyn
