// An abradable rub strip lining the casing (theory.md §6.10): its worn depth w(θ) (length) kept
// at S equally spaced angles θ_k = θ₀ + 2πk/S about the casing centre, linear between them, so the
// casing's radius at θ is the unworn one plus w(θ). A contact removes strip material by a wear
// law, up to the strip's depth:
// - immediate: the two angles around a contact at θ take the deepest penetration into the
//   unworn strip seen there (so the worn clearance is the envelope of the rotor's excursions);
//   the strip offers no force, only the casing behind it (at the strip's depth) does;
// - Archard: the worn profile's area grows at k N v (N the normal force, v the sliding speed),
//   shared between the two angles with the weights of θ between them, as depth over the arc
//   2πR/S of each.
// The depths are a force element's state (force_element.hpp), advanced at each step.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/interaction/contact_law.hpp"

namespace rubdyn {

struct RubStripParameters {
  enum class Law { None, Immediate, Archard };
  Law law = Law::None;
  int sectors = 64;  ///< S ≥ 3: the angles where the depth is kept
  /// The strip's thickness (length): wear stops there, at the casing behind it.
  double depth = std::numeric_limits<double>::infinity();
  /// Archard's k (length/force): area of the worn profile removed per unit normal force and
  /// unit sliding distance (the wear coefficient over the hardness, per unit axial width).
  double coefficient = 0;
  double radius = 0;  ///< the strip's radius (length), for the arc of each angle
  /// θ₀ (rad): the first angle, θ_k = θ₀ + 2πk/S (a gap ring's first element; 0 otherwise).
  double first_angle = 0;
};

class RubStrip {
 public:
  RubStrip() = default;  ///< no strip: nothing wears
  /// Throws ModelError naming `element` for S < 3 or above 100000, a depth ≤ 0, or an Archard
  /// law without k > 0 and a radius > 0.
  RubStrip(RubStripParameters p, std::string_view element);
  bool wears() const { return p_.law != RubStripParameters::Law::None; }
  const RubStripParameters& parameters() const { return p_; }
  /// The element state it keeps: the S depths, then the work the wear has taken from the
  /// contact (force·length: the elastic energy of the penetration it removed).
  Index state_size() const { return wears() ? p_.sectors + 1 : 0; }
  Vector initial_state() const { return Vector::Zero(state_size()); }
  /// The angles θ_k (rad).
  std::vector<double> angles() const;
  /// The worn depth at θ (rad) in `state`.
  double depth(const Vector& state, double theta) const;
  /// The depth a contact's force meets at θ: the worn depth, or with immediate wear the whole
  /// strip (removed the moment it is touched, it never pushes back; the casing behind does).
  double force_depth(const Vector& state, double theta) const {
    return p_.law == RubStripParameters::Law::Immediate ? p_.depth : depth(state, theta);
  }
  /// d/dθ of force_depth() at θ (length/rad): the worn profile's slope between its angles.
  double force_depth_slope(const Vector& state, double theta) const;
  /// A contact at θ whose penetration into the unworn strip is `raw` (length) with normal force
  /// N and sliding speed v, over a step of h (s): wears `next` (depths only).
  void wear(double theta, double raw, double normal_force, double slip_speed, double h,
            Vector& next) const;
  /// The worn depth at angle k itself, and the depth a contact's force meets there.
  double depth_at(const Vector& state, Index k) const { return wears() ? state[k] : 0.0; }
  double force_depth_at(const Vector& state, Index k) const {
    return p_.law == RubStripParameters::Law::Immediate ? p_.depth : depth_at(state, k);
  }
  /// wear() for a contact at angle k exactly (a gap element): angle k alone wears.
  void wear_at(Index k, double raw, double normal_force, double slip_speed, double h,
               Vector& next) const;
  /// The share of a penetration an Archard step of h wears under a contact of stiffness K at
  /// sliding speed v, h k K v S / (2π R), which the explicit step needs ≪ 1; 0 for other laws.
  double step_share(double h, double contact_stiffness, double slip_speed) const;
  /// A warning naming `element` when step_share() exceeds 0.01 under a linear contact law
  /// (its k as K; the wear's work is then off by more than a few per cent of itself); none
  /// otherwise.
  std::vector<std::string> step_warnings(std::string_view element, double h, const ContactLaw& law,
                                         double slip_speed) const;

 private:
  struct Share {
    Index a = 0, b = 0;
    double t = 0;  // the weight of b
  };
  Share at(double theta) const;
  RubStripParameters p_;
};

}  // namespace rubdyn
