// NASTRAN's DMIG (direct matrix input at grids) read from its cards: the deck importer's K2GG,
// M2GG and B2GG, and a TOML model's [[superelement]]. Private to the io library.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/detail/bulk_data.hpp"
#include "rubdyn/core/rotor_frame.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn::bulk {

struct DmigMatrix {
  std::vector<Index> nodes;  ///< node positions, in the order the cards name them
  SparseMatrix matrix;       ///< on the nodes' DOFs (6 each), symmetric forms completed
};

/// Grid ids read as the ids of a model's nodes (`index_of`: id → node position); a grid that is
/// not one is an error at its card.
GridLookup grids_as_nodes(const std::map<int, Index>& index_of);

/// The DMIG cards of a deck by their NAME (field 1), in input order.
std::map<std::string, std::vector<const Card*>> dmig_cards(const Deck& deck);

/// DMIG `name` from its cards (one header with field 2 = 0, then its columns): real (TIN 1, 2),
/// symmetric (IFO 6, one triangle) or square (IFO 1). InputError at the card and field for
/// anything else, a missing header, a term given twice in a symmetric matrix, or no entry.
/// The matrix is on the cards' components (ux … rz of each grid as the cards give them).
DmigMatrix read_dmig(const std::string& name, const std::vector<const Card*>& cards,
                     const GridLookup& grid);

/// The components a DMIG is written on: the global ones, or the model's rotor-frame ones (a
/// deck whose grids' displacement systems are the rotor frame).
enum class DmigComponents { Global, RotorFrame };

/// Matrix `m` (on all of `model`'s DOFs, rotor frame) as DMIG `name` in large field: symmetric
/// (IFO 6, the upper triangle in NASTRAN's (grid, component) order, of ½ (M + Mᵀ)) when it is
/// to round-off, else square (IFO 1); real double (TIN 2); a column card per column, an entry a
/// line, on the `components` chosen. Empty when `m` has no entry. ModelError for a node id
/// NASTRAN cannot hold or an entry that is not finite.
std::string dmig_text(const std::string& name, SparseMatrix m, const RotorModel& model,
                      DmigComponents components = DmigComponents::Global);

}  // namespace rubdyn::bulk
