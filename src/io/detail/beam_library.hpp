// The cross-sections of MSC's beam library (PBARL and PBEAML's TYPE with its DIMi) as the
// section properties a PBAR or PBEAM would give: A, I1, I2, J and the shear factors K1, K2.
// Private to the io library; the importer reads the cards, this file only does the geometry.
#pragma once

#include <span>
#include <string>

#include "rubdyn/elements/frame_beam.hpp"

namespace rubdyn::bulk {

/// The types library_section() knows, for messages: "ROD, TUBE, TUBE2 and BAR".
std::string library_types();

/// How many DIMi a type takes (0: a type library_section() does not know).
std::size_t library_dimension_count(const std::string& type);

/// The section of `type` with dimensions `dims` (length, library_dimension_count of them, all
/// > 0, in the element's y-z plane as NASTRAN draws them), for a material of Poisson's ratio
/// `poisson` (used by TUBE's shear factor only). Throws std::invalid_argument naming the
/// dimension that makes no section (a tube's inner radius at or past its outer one).
/// - ROD: DIM1 the radius; K = 0.9 in both planes (NASTRAN's value for ROD).
/// - TUBE: DIM1 the outer and DIM2 the inner radius; TUBE2: DIM1 the outer radius and DIM2
///   the wall. K from Cowper's hollow circle, 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²)
///   with m the ratio of the radii.
/// - BAR: DIM1 the width along the element's z, DIM2 the height along its y: I1 = DIM1 DIM2³/12
///   (plane 1 bends along y), I2 = DIM2 DIM1³/12, J = b h³ (1/3 − 0.21 (h/b)(1 − h⁴/(12 b⁴)))
///   with b ≥ h (Roark's fit to Saint-Venant's rectangle, within 0.5 %), K = 5/6 both planes.
/// Nonstructural mass is the card's, not set here.
BeamSection library_section(const std::string& type, std::span<const double> dims, double poisson);

}  // namespace rubdyn::bulk
