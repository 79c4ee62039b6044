// Splits DOFs into independent blocks: groups that no matrix couples. A rotor's lateral, axial and
// torsional motions usually decouple, so eigen-solving each block separately is exact and cheaper.
#pragma once

#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

/// Connected components of the union of the sparsity patterns (ascending DOF lists, ordered by
/// their smallest DOF).
std::vector<std::vector<Index>> coupled_blocks(Index size,
                                               const std::vector<const SparseMatrix*>& matrices);

/// `m` with the rows and columns of `dofs` (ascending) removed from its pattern: zero.
void clear_dofs(SparseMatrix& m, const std::vector<Index>& dofs);

/// `blocks` without the DOFs `dofs` (ascending); blocks left empty are dropped.
std::vector<std::vector<Index>> without_dofs(std::vector<std::vector<Index>> blocks,
                                             const std::vector<Index>& dofs);

/// Rows and columns `dofs` of `m`, as a sparse matrix.
SparseMatrix extract_block(const SparseMatrix& m, const std::vector<Index>& dofs);
/// Rows `rows` and columns `cols` of `m` (positions in those lists), as a sparse matrix.
SparseMatrix extract_block(const SparseMatrix& m, const std::vector<Index>& rows,
                           const std::vector<Index>& cols);

}  // namespace rubdyn
