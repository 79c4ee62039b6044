// Global assembly of the element matrices (sparse; dense views are taken where a solver wants
// them).
#pragma once

#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct AssembledMatrices {
  SparseMatrix mass;                  ///< M
  SparseMatrix stiffness;             ///< K (all elements)
  SparseMatrix structural_stiffness;  ///< the part of K that structural damping g acts on (shafts)
  SparseMatrix damping;               ///< C of the elements (supports, shafts' own Rayleigh)
  /// Σ g_e K_e of the elements with a loss factor of their own (Element::loss_factor): C gains
  /// it divided by the reference frequency.
  SparseMatrix loss_factor_stiffness;
  /// G (multiplies the reference speed's Ω q̇): each spinning element's matrix times its spool's
  /// speed ratio, so that Ω G = Σ Ω_spool G_spool (model/spool.hpp).
  SparseMatrix gyroscopic;
  SparseMatrix spin_acceleration;  ///< Kst (multiplies Ω̇ q), scaled by the spool ratios as G
};

/// Throws ModelError (naming the element's kind and nodes) unless every entry of the element's
/// matrices is finite and within ±kMatrixEntryLimit.
AssembledMatrices assemble(const RotorModel& model);

/// The largest magnitude an element matrix entry may have: beyond it, the products and sums of
/// the solvers would overflow (a stiffness of 1e200 squared is infinite). Finite inputs can still
/// produce infinite or NaN entries (E = 1e308, G = 1e-300, a diameter of 1e200).
inline constexpr double kMatrixEntryLimit = 1e150;

/// One element's local matrix (on its nodes' DOFs) scattered into an n × n sparse matrix.
SparseMatrix assemble_element_matrix(Index dof_count, const Element& element, const Matrix& local);
/// The same from a sparse local matrix.
SparseMatrix assemble_element_matrix(Index dof_count, const Element& element,
                                     const SparseMatrix& local);
/// Checks one element as assemble() does; `nodes` gives the ids of the model's nodes for the
/// message. Throws ModelError.
void check_element_matrices(const Element& element, const std::vector<Node>& nodes);

}  // namespace rubdyn
