// Stability of a steady rub, predicted by linearisation (the studies issue: "the plowing and
// friction forces act as cross-coupled stiffness"). On an axisymmetric rotor at constant speed Ω
// with a rotor-fixed unbalance and a circular casing, the synchronous whirl is an equilibrium in
// the frame spinning with the rotor, q = T(Ωt) p (T rotates each node's (ux, uy) and (rx, ry)
// by Ωt). With J the generator of T (Ṫ = Ω T J):
//   M p̈ + (C + ΩG + 2ΩMJ) ṗ + (K + Ω(C + ΩG)J + Ω²MJ²) p = f_u + g(p, ṗ),
// g(p, ṗ) = f_rub(q = p, q̇ = ṗ + ΩJp) at ψ = 0. The steady rub p₀ solves it with ṗ = 0 (Newton,
// continued in the unbalance from zero); its linearisation, with the elements' analytic
// tangents F_q, F_v,
//   M δp̈ + (C + ΩG + 2ΩMJ − F_v) δṗ + (K + Ω(C + ΩG)J + Ω²MJ² − F_q − ΩF_vJ) δp = 0,
// is unstable when an eigenvalue has Re λ > 0 (the real parts are those of the inertial frame).
// docs/theory.md §7.
#pragma once

#include <memory>
#include <vector>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/model/loads.hpp"

namespace rubdyn {

/// Growth below this share of |λ| is round-off, not instability: undamped modes (an axial or
/// torsional one without damping) come out with |Re λ| ~ 1e-12 |λ|.
inline constexpr double kNeutral = 1e-9;

struct RubStability {
  Vector steady;        ///< p₀: the steady displacements in the rotor frame at ψ = 0 (all DOFs)
  double residual = 0;  ///< |residual|∞ of p₀ relative to the unbalance force
  int newton_iterations = 0;
  int contacts = 0;            ///< blades or elements in contact at p₀ (all interactions)
  double max_penetration = 0;  ///< length
  double radius = 0;           ///< steady radial displacement of the first unbalance's node
  ComplexVector eigenvalues;   ///< λ of the linearisation (1/s), all 2n
  /// The fastest-growing eigenvalue with Re λ > kNeutral |λ|; if none, the largest Re λ.
  Complex critical{0, 0};
  double growth_rate = 0;  ///< Re of `critical` (1/s)
  bool unstable = false;   ///< some eigenvalue grows beyond round-off
  bool stable() const { return !unstable; }
};

/// The steady rub at speed Ω (rad/s) and its stability. Throws ModelError if the rotor is not
/// axisymmetric (M, C, G, K must commute with T) or an interaction is not
/// (ForceElement::axisymmetric: a ring of fixed gap elements, an offset casing, friction vs time),
/// if loads other than unbalances are given (they would rotate in the rotor frame), or if no
/// steady state is found.
/// Without `guess`, Newton is continued in the unbalance from a small share, which needs the
/// steady rub to grow smoothly with it; near a fold (a rotor below its in-contact critical speed
/// jumps between branches) pass a guess instead: a nearby steady state (continuation in another
/// parameter) or a settled transient state taken into the rotor frame (to_rotor_frame).
RubStability rub_stability(const LinearRotorSystem& linear, const LoadSet& loads,
                           const std::vector<std::shared_ptr<const ForceElement>>& interactions,
                           double speed, const Vector* guess = nullptr);

/// p = T(−ψ) q: an inertial-frame DOF vector seen in the rotor frame at spin angle ψ (rad).
Vector to_rotor_frame(const Vector& q, double angle);

}  // namespace rubdyn
