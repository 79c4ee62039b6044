// Checks of a force element's analytic tangents against central differences of its force.
#pragma once

#include "rubdyn/interaction/force_element.hpp"

namespace rubdyn::test {

// Central differences of the element force: the error is O(h²) ≈ 1e-10 relative at h = 1e-5 of
// the state scale. Each entry must agree to 1e-6 of itself plus 1e-9 of the largest force over
// the state scale (so small rows, such as the axial plowing terms, are checked too; the laws are
// smooth away from contact onset, where these states are kept).
void expect_tangents_match(const ForceElement& e, const KinematicState& s, const Vector& q,
                           const Vector& v, double scale_q, double scale_v);

}  // namespace rubdyn::test
