// The radial gap (radial_gap.hpp) against a flexible casing ring (casing_ring.hpp, theory.md
// §6.6): the casing's surface at the angle θ about the axis moves with the ring's chord there,
// u_c(θ) = (1 − s) u_a + s u_b, and the clearance is g + Δ_c(θ), Δ_c the casing profile taken at
// the ring's nodes and shared the same way. The rotor node (at u) touches where the gap
//   h(θ) = g + Δ_c(θ) − e_r(θ)·(u − o − u_c(θ))
// is least: the penetration is δ = −min_θ h. For a ring that moves rigidly by u_c this is the
// rigid casing's δ = |u − o − u_c| − g exactly. The contact force acts along e_r(θ*) (and
// friction along e_t) on the rotor, and its reaction is shared by the ring's two nodes with the
// weights 1 − s and s, the gradient of δ by the envelope theorem. Tangents include how θ* moves.
#pragma once

#include "rubdyn/interaction/casing_ring.hpp"
#include "rubdyn/interaction/contact_law.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/interaction/radial_gap.hpp"

namespace rubdyn {

class RingRadialGap final : public ForceElement {
 public:
  /// `rotor_node` is a node position; the ring's nodes are structure nodes (their ux, uy are
  /// read and loaded). The parameters are the radial gap's; a casing profile is sampled at the
  /// ring's node angles. With a radius R > 0 the friction torque loads the rotor's rz.
  RingRadialGap(std::string name, Index rotor_node, CasingRing ring,
                RadialGapParameters parameters);
  std::string_view kind() const override { return "radial_gap"; }
  int contact_points() const override { return 1; }
  std::vector<Eigen::Vector2d> clearance_outline() const override;
  const RadialGapParameters& parameters() const { return p_; }
  const CasingRing& ring() const { return ring_; }
  /// Where the rotor touches at a state (or would: the angle of least gap), for checks.
  struct Contact {
    double angle = 0;        ///< θ* (rad)
    double penetration = 0;  ///< δ = −h(θ*) (length); ≤ 0: no contact
    CasingRing::Share share;
    bool at_node = false;  ///< θ* sits at a ring node (a kink of h): it does not move with q
  };
  Contact contact(const Vector& q) const;

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  RadialGapParameters p_;
  ContactLaw law_;
  CasingRing ring_;
  std::vector<double> node_change_;  // Δ at each ring node (length)
  bool has_torque_;
  Index ring_base_;  // local position of the first ring node's ux
};

}  // namespace rubdyn
