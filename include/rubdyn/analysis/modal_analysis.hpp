// Modes of the rotor at a given spin speed: complex eigenvalues of the state-space system, with
// natural and damped frequency, damping ratio, log decrement, whirl direction and motion type.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/core/types.hpp"

namespace rubdyn {

enum class Whirl {
  Forward,       ///< orbit in the direction of spin
  Backward,      ///< orbit against spin
  Planar,        ///< straight-line orbit (|whirl ratio| < 1e-3)
  Undetermined,  ///< repeated eigenvalue: any combination of the pair is a mode (e.g. Ω = 0)
  None,          ///< not a whirling mode (axial, torsional, overdamped)
};
enum class ModeKind { Lateral, Axial, Torsional, Coupled };

std::string_view to_string(Whirl whirl);
std::string_view to_string(ModeKind kind);

struct Mode {
  Complex eigenvalue;            ///< λ (1/s); q(t) = Re(shape·e^{λt})
  double natural_frequency = 0;  ///< ωn = |λ| (rad/s)
  double damped_frequency = 0;   ///< ωd = Im λ (rad/s)
  double damping_ratio = 0;      ///< ζ = −Re λ / |λ|
  double log_decrement = 0;      ///< δ = −2π Re λ / Im λ (infinite when ωd = 0)
  ModeKind kind = ModeKind::Lateral;
  MotionShares shares;  ///< kinetic-energy shares by motion type
  Whirl whirl = Whirl::None;
  double whirl_ratio = 0;  ///< +1 circular forward … −1 circular backward
  Index whirl_node = -1;   ///< node position where the whirl was read
  /// The spool that holds most of the mode's kinetic energy (an index into the system's spools;
  /// kNoSpool: the non-rotating nodes) and its share of that energy.
  SpoolShare spool;
  bool rigid_body = false;  ///< a shape without strain energy (is_rigid_body(), theory.md §4.1.5);
                            ///< not counted in ModalOptions::count
  bool overdamped = false;  ///< real eigenvalue
  bool stable = true;   ///< Re λ ≤ 1e-7 |λ| (round-off below that), or rigid-body or spurious
  double residual = 0;  ///< ‖(λ²M + λD + K)q‖ relative to the matrices' norms
  /// Numerically unreliable: the residual above 1e-6 relative to the matrices' norms or (for an
  /// elastic mode) above 1e-2 relative to its own terms ‖|λ|²|M||q| + |λ||D||q| + |K||q|‖, which
  /// flags the modes of nearly massless DOFs (modal_analysis.cpp, relative_residuals). Not
  /// counted in stability; no Campbell branch.
  bool spurious = false;
  ComplexVector shape;  ///< full DOF vector, largest entry scaled to 1
};

struct ModalResult {
  double speed = 0;                      ///< Ω (rad/s) of the reference spool
  std::vector<Mode> modes;               ///< ascending ωn; one per complex-conjugate pair
  std::vector<std::string> spool_names;  ///< the system's spools, which Mode::spool indexes
};

struct ModalOptions {
  enum class Method { Automatic, Dense, Sparse };
  /// Elastic modes to report; the rigid-body modes below the last of them are reported as well,
  /// labelled (Mode::rigid_body), and not counted.
  Index count = 12;
  Method method = Method::Automatic;
  /// Blocks up to this many DOFs are solved densely (QZ on the whole state space); larger ones
  /// by shift-invert Arnoldi for the lowest modes only. Measured crossover (bench/modal_bench,
  /// ModesByMethod, one 12-mode solve): equal at a 20-DOF block, sparse 2.2 times faster at 40
  /// and 66 times at 400. A block is also solved densely when the modes asked for need most of
  /// its state space (Arnoldi would gain nothing).
  Index dense_limit = 24;
};

/// Solves modes at any speed; blocks that do not depend on speed are solved once, here.
class ModalSolver {
 public:
  ModalSolver(LinearRotorSystem system, ModalOptions options);

  /// The options.count lowest modes at speed Ω (rad/s).
  ModalResult solve(double speed) const { return solve(speed, options_.count); }
  ModalResult solve(double speed, Index count) const;

  /// The mode continuing `guess` (a mode at a nearby speed) at speed Ω, by Newton iteration on
  /// that one eigenpair: much cheaper than a full solve. std::nullopt if it does not converge
  /// to a mode of the same shape (MAC ≥ 0.8); callers then fall back to solve().
  std::optional<Mode> follow(const Mode& guess, double speed) const;

  const LinearRotorSystem& system() const { return system_; }
  const ModalOptions& options() const { return options_; }

 private:
  struct Block {
    std::vector<Index> dofs;
    SparseMatrix mass, stiffness, damping, gyroscopic;
    bool speed_tables = false;  // a support's coefficients follow the speed here
    bool speed_dependent = false;
    bool dense = true;
    std::vector<Mode> cached;  // for speed-independent blocks
  };
  std::vector<Mode> solve_block(const Block& block, double speed, Index count) const;
  SparseMatrix damping_at(const Block& block, double speed) const;
  SparseMatrix stiffness_at(const Block& block, double speed) const;
  Mode describe(const Block& block, const SparseMatrix& damping, const SparseMatrix& stiffness,
                Complex lambda, const ComplexVector& q) const;

  LinearRotorSystem system_;
  ModalOptions options_;
  std::vector<Block> blocks_;
  Index cache_count_;
};

/// Complex modal assurance criterion |aᴴb|² / (aᴴa · bᴴb) ∈ [0, 1].
double modal_assurance(const ComplexVector& a, const ComplexVector& b);

}  // namespace rubdyn
