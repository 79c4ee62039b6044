// The linear rotor equations M q̈ + (C + Ω G) q̇ + (K + Ω̇ Kst) q = f of theory.md §2.1, with the
// damping model of the rotor turned into the matrix C.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct LinearRotorSystem {
  SparseMatrix mass;               ///< M
  SparseMatrix stiffness;          ///< K
  SparseMatrix damping;            ///< C: supports' dampers plus the damping model
  SparseMatrix gyroscopic;         ///< G (multiplies Ω q̇), scaled by the spools' speed ratios
  SparseMatrix spin_acceleration;  ///< Kst (multiplies Ω̇ q), likewise
  /// ω_ref used by structural damping (rad/s), when that model is chosen.
  std::optional<double> damping_reference_frequency;
  /// Independent DOF blocks (see solvers/dof_partition.hpp); no fixed DOF is in any block.
  std::vector<std::vector<Index>> blocks;
  /// The model's fixed DOFs, ascending: their rows and columns are zero in every matrix and no
  /// analysis solves for them (they stay at zero).
  std::vector<Index> fixed_dofs;
  /// The rigid links' map q = P q (RotorModel::constraint_map; empty without links): every
  /// matrix above is Pᵀ A P, so the dependent DOFs' rows and columns are zero and, like the
  /// fixed ones, they are in no block; their values follow from the others by expand().
  SparseMatrix constraint_map;
  std::vector<Index> dependent_dofs;
  /// The model's spools and each node position's spool (model/spool.hpp). Empty for a system
  /// built by hand: then every node turns at the reference speed.
  std::vector<Spool> spools;
  std::vector<int> node_spools;

  /// A support whose coefficients follow the speed (SpringDamper with a speed table). The
  /// matrices above hold it at rest; at the speed Ω it adds (1 − w) ΔK_i + w ΔK_{i+1} (and the
  /// same of ΔC), with ΔK_i its stiffness at the table's i-th speed less that at rest, assembled
  /// as the matrices above are (Pᵀ·P, the eliminated DOFs cleared), and {i, w} the table's
  /// bracket of Ω.
  struct SpeedDependentSupport {
    std::string name;
    SupportSpeedTable table;
    std::vector<SparseMatrix> stiffness, damping;  ///< ΔK_i, ΔC_i, one per table speed
    std::vector<Index> dofs;                       ///< the DOFs they reach, ascending
  };
  std::vector<SpeedDependentSupport> speed_dependent_supports;

  Index size() const { return mass.rows(); }
  /// K and C at the reference spool's speed Ω (rad/s): those above plus every speed-dependent
  /// support's change (the same matrices without such supports).
  SparseMatrix stiffness_at(double speed) const;
  SparseMatrix damping_at(double speed) const;
  /// Pᵀ f: a load on a dependent DOF carried to the DOFs it follows (a rigid link transmits it).
  Vector to_independent(const Vector& load) const;
  /// P q: the dependent DOFs set from the others (a full DOF vector; no change without links).
  Vector expand(const Vector& q) const;
  ComplexVector expand(const ComplexVector& q) const;
  /// The fixed and the dependent DOFs, ascending: those no analysis solves for.
  std::vector<Index> eliminated_dofs() const;
  /// Ω_spool / Ω at node position `node`: its spool's speed ratio, 0 if it does not turn, 1 if
  /// the system holds no spools.
  double speed_ratio(Index node) const;
};

/// Which matrix multiplies Ω̇ q (theory.md §2.3): how the torque that changes the spin acts.
enum class SpinAccelerationForm {
  /// Kst = G: the torque acts about the fixed z axis (dH/dt = M of theory.md §2.2). The default.
  FixedAxis,
  /// Kst = A, the part of G = A − Aᵀ that couples the x–z plane's DOFs (ux, ry) into the y–z
  /// plane's rows (uy, rx): Lagrange's equations with the spin as the third of the angles rx,
  /// ry, φ, prescribed, as Lalanne and Ferraris write them (and ROSS and others after them).
  LalanneFerraris,
};

struct LinearSystemOptions {
  SpinAccelerationForm spin_acceleration = SpinAccelerationForm::FixedAxis;
};

/// Assembles the model and forms its damping. Structural damping without a given ω_ref, and
/// modal damping, solve the undamped modes at rest first.
LinearRotorSystem build_linear_system(const RotorModel& model, LinearSystemOptions options = {});

/// The Lalanne–Ferraris Ω̇ matrix of a gyroscopic matrix (SpinAccelerationForm): the entries of G
/// in the rows of uy, rx and the columns of ux, ry; zero elsewhere.
SparseMatrix lalanne_ferraris_spin_acceleration(const SparseMatrix& gyroscopic);

/// Kinetic-energy shares of a DOF vector by motion type, weighted by the diagonal of M.
struct MotionShares {
  double lateral = 0.0;
  double axial = 0.0;
  double torsional = 0.0;
};
MotionShares motion_shares(const SparseMatrix& mass, const ComplexVector& shape);

/// The spool that holds the largest share of a DOF vector's kinetic energy, weighted by the
/// diagonal of M as motion_shares() is: `spool` indexes system.spools (kNoSpool if the nodes of
/// no spool hold more than any spool, or the system has no spools); `share` ∈ [0, 1] is its part.
struct SpoolShare {
  int spool = kNoSpool;
  double share = 0.0;
};
SpoolShare dominant_spool(const LinearRotorSystem& system, const ComplexVector& shape);

/// True if `shape` is a rigid-body motion as far as double precision can tell: its strain energy
/// |qᴴKq| is below 1e-12 · Σ_i k_i |q_i|², with k_i = |K_ii| (or, for a DOF no stiffness reaches,
/// the median |K_jj| of its kind: translations or rotations). Both sides change alike when a
/// DOF's unit does (a length in µm scales q_i and K_ii together), so the verdict is the same in
/// any consistent units, which a bound max K_ii ‖q‖² (mixing translations and rotations) is not.
/// Round-off leaves about 1e-17 of the bound on a true rigid motion; the lowest elastic mode of a
/// span of N beam elements has about (4.7/N)⁴/12 of it (3.8e-4 for 20 elements), so the test
/// holds up to some 2000 elements a span; a stiff clamp's diagonal does not enter it beyond the
/// clamp's own small motion. `dofs` gives the model DOF of each entry (a block's), for the
/// kinds; empty: the entries are model DOFs.
bool is_rigid_body(const SparseMatrix& stiffness, const ComplexVector& shape,
                   const std::vector<Index>& dofs = {});

}  // namespace rubdyn
