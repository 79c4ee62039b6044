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

/// Rows and columns `dofs` of `m`, as a sparse matrix.
SparseMatrix extract_block(const SparseMatrix& m, const std::vector<Index>& dofs);

}  // namespace rubdyn
