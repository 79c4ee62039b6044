// A blade released from a disk during a run (docs/theory.md §2.11): at its time the disk loses
// the blade's mass and inertia, and the rest of the disk, whose centre of gravity has moved away
// from the blade, becomes an unbalance m_b r_b. The model's disk is the intact one.
#pragma once

#include <optional>
#include <string>

#include "rubdyn/model/loads.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct BladeRelease {
  Index node = 0;     ///< node position of the disk that loses the blade
  double time = 0;    ///< s
  double mass = 0;    ///< m_b (mass unit), > 0 and below the disk's mass
  double radius = 0;  ///< r_b: the blade's centre of gravity from the axis (length), ≥ 0
  double angle = 0;   ///< β_b (rad): where the blade is at ψ = 0
  /// The blade's own inertia about the spin axis and about a diameter through the disk centre
  /// (mass·length²). Default: a point mass, m_b r_b² and ½ m_b r_b² (the mean over diameters).
  std::optional<double> polar_inertia, diametral_inertia;

  double released_polar_inertia() const;
  double released_diametral_inertia() const;
  /// The unbalance the rest of the disk becomes: U = m_b r_b at the side opposite the blade
  /// (phase β_b + π), from the release on.
  Unbalance unbalance() const;
};

/// `model` with the disk at the release's node reduced by the blade (the disks there, if more
/// than one, are lumped into one). Throws ModelError naming the node if it has no disk, or if
/// the blade's mass or inertia is not below the disk's.
RotorModel release_blade(const RotorModel& model, const BladeRelease& release);

}  // namespace rubdyn
