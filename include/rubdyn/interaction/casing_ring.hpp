// A flexible casing ring seen by a contact (theory.md §6.6): the ring's nodes around the rotor
// axis, joined by straight chords (its beam elements). A contact at the angle θ about the axis
// meets the chord between the two nodes around θ, at the fraction s of the way from the first to
// the second. The casing's motion there is (1 − s) u_a + s u_b, and a contact force F there is
// shared as (1 − s) F and s F: the weights are work-conjugate to that motion, and the shared
// forces have F's resultant and its moment about any point (they sit on the chord's ends).
#pragma once

#include <vector>

#include "rubdyn/core/types.hpp"

namespace rubdyn {

class CasingRing {
 public:
  /// `nodes` (node positions in the model) with their rest positions in the plane of the ring,
  /// relative to the rotor axis (length), in any order: sorted here by their angle about the
  /// axis. Throws ModelError for fewer than 3 nodes, a repeated node, a node on the axis, two
  /// at the same angle, or a gap of π or more between neighbours (the axis must lie inside).
  /// Its messages name the nodes by `labels` (the user's ids, in the order of `nodes`) if
  /// given, else by position.
  CasingRing(std::vector<Index> nodes, std::vector<Eigen::Vector2d> positions,
             const std::vector<int>& labels = {});

  /// Where a contact at angle θ (rad, any turn) meets the ring: the chord from node `a` to
  /// node `b` (indices into nodes()), the weight s of b (1 − s of a), and ds/dθ, d²s/dθ².
  struct Share {
    std::size_t a = 0, b = 0;
    double s = 0, ds = 0, dds = 0;
  };
  Share at(double theta) const;
  /// The same on the chord from node a to node a + 1 (the last to the first), for θ anywhere
  /// on it or at its ends (a contact pinned at a node, seen from either side).
  Share on_chord(std::size_t a, double theta) const;
  /// The angle (rad) from node a to the next node about the axis, in (0, π).
  double chord_angle(std::size_t a) const;

  std::size_t size() const { return nodes_.size(); }
  /// The node positions in the model, ascending by angle.
  const std::vector<Index>& nodes() const { return nodes_; }
  /// Their rest positions relative to the axis (length) and angles (rad, in (−π, π]).
  const std::vector<Eigen::Vector2d>& positions() const { return positions_; }
  const std::vector<double>& angles() const { return angles_; }
  /// The point of the chord where a contact at θ meets it (length, relative to the axis).
  Eigen::Vector2d point(double theta) const;

 private:
  std::vector<Index> nodes_;
  std::vector<Eigen::Vector2d> positions_;
  std::vector<double> angles_;
};

}  // namespace rubdyn
