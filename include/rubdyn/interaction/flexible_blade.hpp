// Flexible blades of a bladed disk (theory.md §6.11): each blade's first tangential bending mode
// as a modal oscillator at its tip, stiffened by the spin (Southwell's formula), and the rotating
// cantilever beam that gives its modal mass, frequency and Southwell coefficient.
#pragma once

#include "rubdyn/core/types.hpp"

namespace rubdyn {

/// A blade's first tangential (in the plane of rotation) bending mode, seen at its tip.
struct FlexibleBlade {
  /// m: the mode's mass at the tip (mass unit), the kinetic energy ½ m η̇² of a tip speed η̇.
  /// It is part of the disk node's mass, which must exceed the sum over its blades.
  double modal_mass = 0;
  double frequency = 0;  ///< ω₀ (rad/s): the mode at rest
  /// S in ω(Ω)² = ω₀² + S Ω², the rotating frame's frequency (the spin's softening of a mode in
  /// the plane of rotation included). About 0.19 for a uniform blade on a small hub.
  double southwell = 0;
  /// k_r (force/length): the blade along its span. Stiff: the tip's radial motion relative to
  /// the disk is the blade's stretch.
  double radial_stiffness = 0;
  double damping_ratio = 0;  ///< ζ of the tangential mode, at its frequency at speed
  /// The tangential stiffness k_t(Ω) = m (ω₀² + (S + 1) Ω²) on the tip's deflection in inertial
  /// components, where the spin softens it by m Ω² (force/length).
  double tangential_stiffness(double speed) const {
    return modal_mass * (frequency * frequency + (southwell + 1) * speed * speed);
  }
  /// ω(Ω) = √(ω₀² + S Ω²) (rad/s).
  double frequency_at(double speed) const;
  /// ModelError for a mass, frequency or radial stiffness not > 0, a ζ < 0, or a radial
  /// stiffness the spin would overcome below 10 times `max_speed` (rad/s).
  void check(double max_speed) const;
};

/// A uniform blade as an Euler–Bernoulli cantilever clamped at the hub radius, spinning about the
/// axis it stands on (consistent units).
struct BladeBeam {
  double hub_radius = 0;      ///< r₀ (length): the clamped root's radius
  double length = 0;          ///< L (length): the tip is at r₀ + L
  double youngs_modulus = 0;  ///< E (force/length²)
  double density = 0;         ///< ρ (mass/length³)
  double area = 0;            ///< A (length²)
  double inertia = 0;         ///< I (length⁴) for bending in the plane of rotation
  int elements = 24;          ///< cubic beam elements along the span
};

/// The plane a blade's bending frequencies are asked in: out of the plane of rotation (flap,
/// stiffened by the centrifugal tension) or in it (tangential: tension less the spin's
/// softening).
enum class BladeBending { Flap, Tangential };

/// The lowest `count` bending frequencies (rad/s, ascending) of the beam at spin Ω (rad/s) in
/// the rotating frame: K + Ω² (K_T − δ M) with K_T the centrifugal tension's stiffness,
/// T(r) = ρ A Ω² ((r₀ + L)² − r²) / 2, and δ = 1 in the plane of rotation (0 for flap).
/// ModelError for a beam whose values are not > 0 (r₀ ≥ 0) or fewer than 1 element.
Vector blade_beam_frequencies(const BladeBeam& beam, double speed, BladeBending plane, int count);

/// The first tangential mode of the beam at rest as a FlexibleBlade: ω₀, the tip-normalised
/// mode's mass m = φᵀ M φ (φ_tip = 1), the Southwell coefficient S = φᵀ K_T₁ φ / m − 1 of that
/// mode (Rayleigh's quotient: Southwell's formula) and k_r = E A / L; ζ as given.
FlexibleBlade flexible_blade_from_beam(const BladeBeam& beam, double damping_ratio);

}  // namespace rubdyn
