// Linear spring and viscous damper between a node and ground, or between two nodes (a support,
// bearing or mount). Translational and rotational, with cross-coupled lateral terms
// (kxy, kyx, cxy, cyx and their rotational counterparts).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

/// 6×6 coefficients on (ux, uy, uz, rx, ry, rz); only the blocks of docs/theory.md §2.7 are used:
/// the lateral 2×2 blocks (x,y) and (rx,ry) and the diagonal uz, rz terms.
struct SupportCoefficients {
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
};

/// Coefficients that follow the spin speed Ω of the reference spool (a fluid-film bearing's, as
/// ROSS's bearing elements take them): linear in Ω between the table's speeds, held beyond its
/// ends.
struct SupportSpeedTable {
  std::vector<double> speeds;                     ///< Ω (rad/s), ≥ 0, strictly ascending
  std::vector<SupportCoefficients> coefficients;  ///< one set per speed
  /// The coefficients at Ω (rad/s).
  SupportCoefficients at(double speed) const;
  /// Where Ω falls: the coefficients at Ω are (1 − w) set[i] + w set[i + 1] (w = 0 and i the
  /// first or last set outside the speeds). Returns {i, w}.
  std::pair<std::size_t, double> bracket(double speed) const;
};

/// A load-reduction device (a "fuse"): in a transient, once the support's radial load
/// √(fx² + fy²) at its first node reaches `load`, its coefficients drop to `residual` of
/// themselves over `time` (linearly; at once for 0). The linear analyses see it intact.
struct SupportFuse {
  double load = 0;      ///< the radial load that breaks it (force), > 0
  double residual = 0;  ///< the share of K and C left after the failure, in [0, 1)
  double time = 0;      ///< how long the drop takes (s), ≥ 0
};

class SpringDamper final : public Element {
 public:
  /// Between `node` and ground. `name` (optional) names its load history in outputs.
  SpringDamper(Index node, SupportCoefficients coefficients, std::string name = {});
  /// Between `node_a` and `node_b`: the force depends on q_a − q_b.
  SpringDamper(Index node_a, Index node_b, SupportCoefficients coefficients, std::string name = {});
  /// Coefficients that follow the speed: stiffness() and damping() are then those at rest
  /// (Ω = 0); the analyses at a speed add the change (stiffness_at, damping_at). Throws
  /// ModelError for a table without speeds, of unequal sizes or with speeds not ascending ≥ 0.
  SpringDamper(std::vector<Index> nodes, SupportSpeedTable table, std::string name = {});

  std::string_view kind() const override { return "support"; }
  bool transmits_support_load() const override { return true; }
  Matrix stiffness() const override;
  Matrix damping() const override;
  /// The coefficients (at rest, for a speed table).
  const SupportCoefficients& coefficients() const { return coefficients_; }
  bool speed_dependent() const { return !table_.speeds.empty(); }
  /// The fuse, if it has one (set_fuse). Throws ModelError for a load ≤ 0, a residual outside
  /// [0, 1) or a time < 0.
  const std::optional<SupportFuse>& fuse() const { return fuse_; }
  void set_fuse(SupportFuse fuse);
  const SupportSpeedTable& speed_table() const { return table_; }
  /// The spring's point p apart from its two nodes (a CBUSH between grids apart): rigid arms
  /// r_a = p − x_a and r_b = p − x_b (length, rotor frame) carry each node's motion to p, where
  /// the coefficients act on the difference, d = T_a q_a − T_b q_b with T = [I −S(r); 0 I]
  /// (u_p = u + θ × r). Throws ModelError on a grounded support or a non-finite arm.
  void set_arms(const Eigen::Vector3d& arm_a, const Eigen::Vector3d& arm_b);
  /// The arms (set_arms); none: the coefficients act at the nodes themselves.
  const std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& arms() const { return arms_; }
  /// K_e and C_e at the speed Ω (rad/s); those of stiffness() and damping() without a table.
  Matrix stiffness_at(double speed) const;
  Matrix damping_at(double speed) const;
  bool grounded() const { return nodes().size() == 1; }
  std::string_view name() const override { return name_; }

 private:
  Matrix expand(const Eigen::Matrix<double, 6, 6>& k) const;
  SupportCoefficients coefficients_;
  SupportSpeedTable table_;
  std::optional<SupportFuse> fuse_;
  std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>> arms_;
  std::string name_;
};

}  // namespace rubdyn
