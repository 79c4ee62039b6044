// Rigid bladed disk rubbing a casing (theory.md §6.4–§6.5, the paper's P1–P19): N rigid blades at
// β_j = ψ + β₀ + 2πj/N, tips p_j = u + R_b (cos β_j, sin β_j) − c (c: casing centre offset),
// penetration r_p = |p_j| − R_c. A blade in contact gets the radial force −k r_p e_r (P18) and a
// tangential force: Coulomb friction −μ k r_p e_t opposing spin, or the hydrodynamic plowing
// force f = D V² γ_t c r_p (P5) with its circumferential part f sin γ₀ against rotation and its
// axial part f cos γ₀ along +z, which also gives the moments M_rx = f_a R_b sin β,
// M_ry = −f_a R_b cos β (P12–P17). Tip forces are summed at the disk node as forces and moments.
#pragma once

#include <optional>
#include "rubdyn/core/piecewise_linear.hpp"

#include "rubdyn/interaction/casing_profile.hpp"
#include "rubdyn/interaction/casing_ring.hpp"
#include "rubdyn/interaction/contact_law.hpp"
#include "rubdyn/interaction/flexible_blade.hpp"
#include "rubdyn/interaction/force_element.hpp"
#include "rubdyn/interaction/rub_strip.hpp"

namespace rubdyn {

struct PlowingParameters {
  double coefficient = 0;  ///< D, a mass density in the model's consistent unit (theory.md §6.5)
  double chord = 0;        ///< c, blade tip chord (length): rub area A = c r_p
  double incidence = 0;    ///< γ₀ (rad)
  bool vibratory_incidence = true;  ///< γ_t = γ₀ − (ṙy cos β − ṙx sin β)/Ω (P10); else γ₀
  /// The axial part f cos γ₀ and its moments (P12, P16, P17); false drops them (to see what the
  /// plowing moment does, the paper's Fig. 15b), keeping the circumferential part.
  bool axial_force = true;
};

struct BladedDiskParameters {
  int blades = 16;
  double blade_phase = 0;    ///< β₀ (rad)
  double tip_radius = 0;     ///< R_b (length)
  double casing_radius = 0;  ///< R_c (length); clearance R_c − R_b
  double stiffness = 0;      ///< k per blade (force/lengthᵉ)
  /// Each tip's radial law (contact_law.hpp): k r_pᵉ or a table of force vs r_p, plus c ṙ_p
  /// (ṙ_p: the tip's radial speed into the casing), floored at 0.
  double exponent = 1;  ///< e ≥ 1 (1: the paper's linear k r_p)
  std::optional<PiecewiseLinear> force_table;
  double contact_damping = 0;                               ///< c per blade (force·s/length)
  PiecewiseLinear friction{0.0};                            ///< μ, constant or vs time
  Eigen::Vector2d casing_offset = Eigen::Vector2d::Zero();  ///< casing centre (length)
  /// An out-of-round casing: the casing radius is R_c + Δ(θ) at a tip's angle θ about the
  /// casing centre (casing_profile.hpp); round when empty.
  CasingProfile profile;
  bool plowing = false;
  PlowingParameters plow;
  /// An abradable rub strip that the tips wear (rub_strip.hpp), at the blades' angles β_j; its
  /// radius defaults to R_c.
  RubStripParameters wear;
  /// Flexible blades (flexible_blade.hpp, theory.md §6.11): each tip deflects in the plane of
  /// rotation by d_j (two own DOFs, inertial components) from where a rigid blade's would be;
  /// rigid when empty.
  std::optional<FlexibleBlade> flexible = {};
};

class BladedDisk final : public ForceElement {
 public:
  /// `node` is the disk's node position. On a flexible casing `ring` (casing_ring.hpp,
  /// theory.md §6.9) each tip meets the ring's chord at the blade's angle β_j, whose motion
  /// (1 − s) u_a + s u_b it reads, and the two nodes take the reaction with the same weights on
  /// ux, uy and uz; the profile is then taken at the ring's node angles.
  BladedDisk(std::string name, Index node, BladedDiskParameters parameters,
             std::optional<CasingRing> ring = std::nullopt);
  std::string_view kind() const override { return "bladed_disk"; }
  int contact_points() const override { return p_.blades; }
  /// A centred, rigid casing that does not wear, constant friction (the blades turn with ψ) and
  /// rigid blades.
  bool axisymmetric() const override {
    return !ring_ && !strip_.wears() && !p_.flexible && p_.casing_offset.isZero() &&
           p_.friction.is_constant();
  }
  /// Flexible blades: each tip's in-plane deflection d_j = (d_x, d_y), blade by blade, after
  /// the disk's and ring's DOFs (length).
  Index own_dof_count() const override { return p_.flexible ? 2 * p_.blades : 0; }
  /// The tips' modal masses m, coupled to the disk's ux, uy: the kinetic energy of a blade is
  /// ½ m |u̇ + ḋ_j|², within the disk node's mass.
  std::vector<Eigen::Triplet<double>> own_mass() const override;
  /// A rub strip's Archard step too coarse (the linear law's k, the tips' speed Ω R_b), and
  /// flexible blades whose span mode √(k_r/m) is above 100/h under an undamped scheme.
  std::vector<std::string> step_warnings(const KinematicState& start, double h,
                                         bool undamped_scheme) const override;
  /// η_j = d_j · e_β at blade j's angle β_j (length): the tips' deflections along their motion.
  Vector own_dof_report(const KinematicState& state, const Vector& own) const override;
  /// The first own DOF's local position (the tip deflections follow blade by blade).
  Index first_own_dof() const { return static_cast<Index>(dofs().size()); }
  /// The flexible casing ring, if the blades rub one.
  const std::optional<CasingRing>& ring() const { return ring_; }
  std::vector<Eigen::Vector2d> clearance_outline() const override;
  const BladedDiskParameters& parameters() const { return p_; }

  /// One blade's contact at a state, for outputs and hand checks.
  struct BladeContact {
    double angle = 0;          ///< β_j (rad)
    double penetration = 0;    ///< r_p (length); ≤ 0 means no contact
    double plowing_force = 0;  ///< f (force), 0 without plowing or contact
  };
  std::vector<BladeContact> blade_contacts(const KinematicState& state, const Vector& q,
                                           const Vector& qdot) const;
  /// The rub strip's worn depths and the wear's work (rub_strip.hpp), when it wears.
  Index state_size() const override { return strip_.state_size(); }
  Vector initial_state() const override { return strip_.initial_state(); }
  void advance_state(const KinematicState& state, const Vector& q, const Vector& qdot, double h,
                     const Vector& accepted, Vector& next) const override;
  const RubStrip* rub_strip() const override { return strip_.wears() ? &strip_ : nullptr; }

 private:
  void do_evaluate(const KinematicState& state, const Vector& q, const Vector& qdot,
                   ForceContribution& out) const override;
  void do_evaluate_in_state(const KinematicState& state, const Vector& q, const Vector& qdot,
                            const Vector& element_state, ForceContribution& out) const override;
  /// The blades' loads, on a strip worn as `wear` (null: unworn).
  void evaluate_blades(const KinematicState& state, const Vector& q, const Vector& qdot,
                       const Vector* wear, ForceContribution& out) const;
  /// cos and sin of β_j = ψ + β₀ + 2πj/N by rotating the blade's fixed offset β₀ + 2πj/N by ψ
  /// (one sincos per evaluation instead of N).
  Eigen::Vector2d blade_direction(double cos_psi, double sin_psi, int j) const;
  /// A tip (blade direction `dir`) relative to the casing under it: its position from the
  /// casing centre and its in-plane velocity without the spin's R_b (Ω + ṙz) e_β (length,
  /// length/s), the ring's chord there (on a ring) and the casing's change there: the
  /// profile's Δ plus the strip's worn depth (`worn`, at β; `wear` null: unworn).
  struct TipOnCasing {
    Eigen::Vector2d tip, velocity;
    CasingRing::Share share;
    CasingProfile::Value shape;
    double worn = 0;
  };
  /// Blade j's tip deflection is added for flexible blades.
  TipOnCasing tip_on_casing(const Vector& q, const Vector& qdot, const Eigen::Vector2d& dir, int j,
                            const Vector* wear) const;
  /// The flexible blades' springs and damping on their own DOFs (theory.md §6.11).
  void add_blade_springs(const KinematicState& state, const Vector& q, const Vector& qdot,
                         ForceContribution& out) const;
  BladedDiskParameters p_;
  ContactLaw law_;
  RubStrip strip_;
  std::optional<CasingRing> ring_;
  std::vector<double> ring_change_;               ///< Δ at each ring node (length)
  double ring_least_change_ = 0;                  ///< min(0, min Δ at the ring nodes)
  std::vector<Eigen::Vector2d> offsets_;          ///< (cos, sin) of β₀ + 2πj/N
  double sin_incidence_ = 0, cos_incidence_ = 0;  ///< of γ₀ (cos 0 without the axial force)
};

}  // namespace rubdyn
