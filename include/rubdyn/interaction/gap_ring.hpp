// A ring of N one-dimensional gap elements (NASTRAN CGAP-like, theory.md §6.3) around a rotor node:
// element i at θ_i = θ₀ + 2πi/N along n_i = (cos θ_i, sin θ_i). With δ_u = u·n_i the axial force
// is KB δ_u while open (δ_u ≤ U0) and KA (δ_u − U0) + KB U0 once closed (continuous, as CGAP);
// a closed element adds friction −μ F t_i, t_i = (−sin θ_i, cos θ_i).
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "rubdyn/interaction/casing_profile.hpp"
#include "rubdyn/interaction/casing_ring.hpp"
#include "rubdyn/interaction/contact_law.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/interaction/rub_strip.hpp"

namespace rubdyn {

struct GapRingParameters {
  int count = 8;                ///< N
  double start_angle = 0;       ///< θ₀ (rad)
  double opening = 0;           ///< U0 (length)
  double closed_stiffness = 0;  ///< KA per element (force/lengthᵉ)
  /// A closed element's law beyond U0 (contact_law.hpp): KA (δ_u − U0)ᵉ or a table of force vs
  /// δ_u − U0, plus c δ̇_u, floored at 0; then + KB U0.
  double exponent = 1;  ///< e ≥ 1 (1: CGAP's linear KA)
  std::optional<PiecewiseLinear> force_table;
  double contact_damping = 0;  ///< c per element (force·s/length), on δ̇_u = u̇·n_i
  double open_stiffness = 0;   ///< KB per element (force/length)
  double friction = 0;         ///< μ
  /// The ring's centre relative to the rotor axis at rest (length): element i reads
  /// (u − offset)·n_i.
  Eigen::Vector2d casing_offset = Eigen::Vector2d::Zero();
  /// An out-of-round casing: element i opens at U0 + Δ(θ_i) (casing_profile.hpp); round when
  /// empty.
  CasingProfile profile;
  /// R: the rotor's radius at the contact (length): the sliding speed Ω R and the arc of an
  /// Archard strip; 0: none.
  double radius = 0;
  /// An abradable strip each element wears at its own angle (rub_strip.hpp): the element's
  /// opening grows by its worn depth. Its angles are the elements' (sectors = N).
  RubStripParameters wear = {};

  /// KA from an equivalent radial stiffness k, the paper's "zero gap" match: with zero opening
  /// only the elements in compression act, whose radial stiffness Σ KA cos² = N KA / 4, so
  /// KA = 4 k / N (docs/theory.md §6.3).
  static double closed_stiffness_for_radial(double radial_stiffness, int count) {
    return 4.0 * radial_stiffness / count;
  }
};

class GapRing final : public ForceElement {
 public:
  /// `node` is the rotor node's position. On a flexible casing `ring` (casing_ring.hpp,
  /// theory.md §6.9) element i reads the rotor's motion relative to the ring's chord at θ_i,
  /// (1 − s_i) u_a + s_i u_b, and the two nodes take its reaction with the same weights.
  GapRing(std::string name, Index node, GapRingParameters parameters,
          std::optional<CasingRing> ring = std::nullopt);
  std::string_view kind() const override { return "gap_ring"; }
  int contact_points() const override { return p_.count; }
  std::vector<Eigen::Vector2d> clearance_outline() const override;
  // Not axisymmetric: the elements stay at fixed angles while the rotor turns.
  const GapRingParameters& parameters() const { return p_; }
  /// The rub strip's worn depths at the elements and the wear's work, when it wears.
  Index state_size() const override { return strip_.state_size(); }
  Vector initial_state() const override { return strip_.initial_state(); }
  void advance_state(const KinematicState& state, const Vector& q, const Vector& qdot, double h,
                     const Vector& accepted, Vector& next) const override;
  const RubStrip* rub_strip() const override { return strip_.wears() ? &strip_ : nullptr; }
  /// An Archard step too coarse (the linear law's KA, the sliding speed Ω R).
  std::vector<std::string> step_warnings(const KinematicState& start, double h,
                                         bool undamped_scheme) const override;

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  void do_evaluate_in_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                            const Vector& element_state, ForceContribution& out) const override;
  /// The elements' loads on a strip worn as `wear` (null: unworn).
  void evaluate_gaps(const KinematicState& state, const Vector& q, const Vector& qdot,
                     const Vector* wear, ForceContribution& out) const;
  /// Element i's view of the rotor: its motion relative to the ring's centre, less the chord's
  /// on a ring (length, length/s), the chord's two nodes (local DOF, weight), and n_i.
  struct ElementMotion {
    Eigen::Vector2d u, ud, n;
    std::array<std::pair<Index, double>, 2> nodes{};
  };
  ElementMotion element_motion(int i, const Vector& q, const Vector& qdot) const;
  GapRingParameters p_;
  ContactLaw law_;
  std::vector<double> openings_;  ///< U0 + Δ(θ_i) of each element (length)
  std::optional<CasingRing> ring_;
  std::vector<CasingRing::Share> shares_;  ///< each element's chord on the ring
  RubStrip strip_;
};

}  // namespace rubdyn
