// Linear spring and viscous damper between a node and ground, or between two nodes (a support,
// bearing or mount). Translational and rotational, with cross-coupled lateral terms
// (kxy, kyx, cxy, cyx and their rotational counterparts).
#pragma once

#include <optional>
#include <string>

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

/// 6×6 coefficients on (ux, uy, uz, rx, ry, rz); only the blocks of docs/theory.md §2.7 are used:
/// the lateral 2×2 blocks (x,y) and (rx,ry) and the diagonal uz, rz terms.
struct SupportCoefficients {
  Eigen::Matrix<double, 6, 6> stiffness = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 6> damping = Eigen::Matrix<double, 6, 6>::Zero();
};

class SpringDamper final : public Element {
 public:
  /// Between `node` and ground. `name` (optional) names its load history in outputs.
  SpringDamper(Index node, SupportCoefficients coefficients, std::string name = {});
  /// Between `node_a` and `node_b`: the force depends on q_a − q_b.
  SpringDamper(Index node_a, Index node_b, SupportCoefficients coefficients, std::string name = {});

  std::string_view kind() const override { return "support"; }
  bool transmits_support_load() const override { return true; }
  Matrix stiffness() const override;
  Matrix damping() const override;
  const SupportCoefficients& coefficients() const { return coefficients_; }
  bool grounded() const { return nodes().size() == 1; }
  std::string_view name() const override { return name_; }

 private:
  Matrix expand(const Eigen::Matrix<double, 6, 6>& k) const;
  SupportCoefficients coefficients_;
  std::string name_;
};

}  // namespace rubdyn
