#include "rubdyn/elements/spring_damper.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "rubdyn/core/error.hpp"

namespace rubdyn {

SpringDamper::SpringDamper(Index node, SupportCoefficients coefficients, std::string name)
    : Element({node}), coefficients_(coefficients), name_(std::move(name)) {}

SpringDamper::SpringDamper(Index node_a, Index node_b, SupportCoefficients coefficients,
                           std::string name)
    : Element({node_a, node_b}), coefficients_(coefficients), name_(std::move(name)) {}

std::pair<std::size_t, double> SupportSpeedTable::bracket(double speed) const {
  if (speeds.size() == 1 || speed <= speeds.front()) return {0, 0.0};
  if (speed >= speeds.back()) return {speeds.size() - 1, 0.0};
  const auto upper = std::upper_bound(speeds.begin(), speeds.end(), speed);
  const auto i = static_cast<std::size_t>(upper - speeds.begin()) - 1;
  return {i, (speed - speeds[i]) / (speeds[i + 1] - speeds[i])};
}

SupportCoefficients SupportSpeedTable::at(double speed) const {
  const auto [i, w] = bracket(speed);
  if (w == 0) return coefficients[i];
  const SupportCoefficients &a = coefficients[i], &b = coefficients[i + 1];
  return {(1 - w) * a.stiffness + w * b.stiffness, (1 - w) * a.damping + w * b.damping};
}

SpringDamper::SpringDamper(std::vector<Index> nodes, SupportSpeedTable table, std::string name)
    : Element(std::move(nodes)), table_(std::move(table)), name_(std::move(name)) {
  if (this->nodes().size() != 1 && this->nodes().size() != 2)
    throw ModelError("a support joins one node to ground or two nodes");
  if (table_.speeds.empty() || table_.speeds.size() != table_.coefficients.size())
    throw ModelError(
        fmt::format("a support's speed table needs one set of coefficients per "
                    "speed (got {} speeds and {} sets)",
                    table_.speeds.size(), table_.coefficients.size()));
  for (std::size_t i = 0; i < table_.speeds.size(); ++i)
    if (!(table_.speeds[i] >= 0 && std::isfinite(table_.speeds[i])) ||
        (i > 0 && !(table_.speeds[i] > table_.speeds[i - 1])))
      throw ModelError("a support's table speeds must be >= 0 and strictly ascending");
  coefficients_ = table_.at(0.0);
}

void SpringDamper::set_fuse(SupportFuse fuse) {
  if (speed_dependent())
    throw ModelError(
        "a fuse on a support whose coefficients follow the speed is not taken: give the fuse to "
        "a support of constant coefficients (a bearing in two [[support]] entries)");
  if (!(fuse.load > 0 && std::isfinite(fuse.load)))
    throw ModelError(fmt::format("a support fuse's load must be > 0, got {}", fuse.load));
  if (!(fuse.residual >= 0 && fuse.residual < 1))
    throw ModelError(
        fmt::format("a support fuse's residual share must be in [0, 1), got {}", fuse.residual));
  if (!(fuse.time >= 0 && std::isfinite(fuse.time)))
    throw ModelError(fmt::format("a support fuse's drop time must be >= 0, got {}", fuse.time));
  fuse_ = fuse;
}

Matrix SpringDamper::stiffness_at(double speed) const {
  return speed_dependent() ? expand(table_.at(speed).stiffness) : stiffness();
}

Matrix SpringDamper::damping_at(double speed) const {
  return speed_dependent() ? expand(table_.at(speed).damping) : damping();
}

void SpringDamper::set_arms(const Eigen::Vector3d& arm_a, const Eigen::Vector3d& arm_b) {
  if (grounded()) throw ModelError("a support to ground has no arms: it acts at its node");
  if (!arm_a.allFinite() || !arm_b.allFinite()) throw ModelError("a support's arms must be finite");
  arms_ = std::make_pair(arm_a, arm_b);
}

namespace {

// T = [I −S(r); 0 I]: a node's motion carried rigidly to a point r away (u + θ × r, θ).
Eigen::Matrix<double, 6, 6> arm(const Eigen::Vector3d& r) {
  Eigen::Matrix<double, 6, 6> t = Eigen::Matrix<double, 6, 6>::Identity();
  t.topRightCorner<3, 3>() << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  return t;
}

}  // namespace

Matrix SpringDamper::expand(const Eigen::Matrix<double, 6, 6>& k) const {
  if (grounded()) return k;
  Matrix out(12, 12);
  if (!arms_) {
    out << k, -k, -k, k;
    return out;
  }
  // d = T_a q_a − T_b q_b: K_e = Bᵀ k B with B = [T_a, −T_b].
  Eigen::Matrix<double, 6, 12> b;
  b << arm(arms_->first), -arm(arms_->second);
  out = b.transpose() * k * b;
  return out;
}

Matrix SpringDamper::stiffness() const { return expand(coefficients_.stiffness); }
Matrix SpringDamper::damping() const { return expand(coefficients_.damping); }

}  // namespace rubdyn
