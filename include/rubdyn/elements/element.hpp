// The element interface: every element contributes constant matrices on the 6 DOFs of each of its
// nodes. Speed enters only through the global combination (C + Ω G) and (K + Ω̇ Kst), which the
// linear system forms (see model/linear_system.hpp), so elements stay speed-independent.
#pragma once

#include <string_view>
#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

/// The matrices an element contributes.
enum class MatrixKind { Mass, Stiffness, Damping, Gyroscopic, SpinAcceleration };

class Element {
 public:
  virtual ~Element() = default;

  /// Short name of the element type ("shaft", "disk", ...), for messages and listings.
  virtual std::string_view kind() const = 0;

  /// Indices into the model's node list; local DOF 6·i + d belongs to nodes()[i], DOF d.
  const std::vector<Index>& nodes() const { return nodes_; }
  Index local_size() const { return static_cast<Index>(nodes_.size()) * kDofsPerNode; }

  /// Mass matrix M (model mass unit; inertia unit on rotational DOFs).
  virtual Matrix mass() const;
  /// Stiffness matrix K (force/length, moment/rad on rotational DOFs).
  virtual Matrix stiffness() const;
  /// Viscous damping matrix C, independent of speed (force·s/length).
  virtual Matrix damping() const;
  /// Gyroscopic matrix G: the term Ω G q̇ of the equation of motion (skew-symmetric).
  virtual Matrix gyroscopic() const;
  /// Kst: the term Ω̇ Kst q. For a body of revolution H = Ip Ω n + ..., so d/dt gives the same
  /// matrix as G (docs/theory.md §2.2); elements override only if that is not so.
  virtual Matrix spin_acceleration_stiffness() const { return gyroscopic(); }

  /// The element's matrix of `kind` as a sparse one on its local DOFs, for an element whose
  /// matrices are large and mostly zero (a DMIG superelement): assembly reads it in place of
  /// the dense accessor. Null (the default): the dense accessor is the matrix.
  virtual const SparseMatrix* sparse_matrix(MatrixKind kind) const {
    (void)kind;
    return nullptr;
  }

  /// The user's name of this element, if it has one (a support's names its load history).
  virtual std::string_view name() const { return {}; }

  /// True for a support (spring/damper to ground or between nodes): its load K q + C q̇ at its
  /// first node is recorded as a support load history in transient runs.
  virtual bool transmits_support_load() const { return false; }

  /// True if the element spins with the spool its nodes are on (a shaft, a disk): only such
  /// elements carry gyroscopic terms, scaled by the spool's speed ratio (model/spool.hpp).
  virtual bool spins() const { return false; }

  /// True if structural damping g (docs/theory.md §3.1) applies to this element's stiffness.
  virtual bool carries_structural_damping() const { return false; }

  /// The element's own structural loss factor g_e, beyond the model's damping: it adds
  /// (g_e / ω_ref) K_e to C, with the model's reference frequency ω_ref (docs/theory.md §3.5).
  virtual double loss_factor() const { return 0.0; }

 protected:
  explicit Element(std::vector<Index> nodes) : nodes_(std::move(nodes)) {}
  Matrix zero() const { return Matrix::Zero(local_size(), local_size()); }

 private:
  std::vector<Index> nodes_;
};

}  // namespace rubdyn
