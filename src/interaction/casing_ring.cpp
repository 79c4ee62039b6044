#include "rubdyn/interaction/casing_ring.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace

CasingRing::CasingRing(std::vector<Index> nodes, std::vector<Eigen::Vector2d> positions,
                       const std::vector<int>& labels) {
  if (nodes.size() != positions.size() || (!labels.empty() && labels.size() != nodes.size()))
    throw ModelError(fmt::format("casing ring: {} nodes but {} positions and {} labels",
                                 nodes.size(), positions.size(), labels.size()));
  const auto name = [&](Index node) {
    if (labels.empty()) return fmt::format("node position {}", node);
    const auto at = std::find(nodes.begin(), nodes.end(), node) - nodes.begin();
    return fmt::format("node {}", labels[static_cast<std::size_t>(at)]);
  };
  if (nodes.size() < 3)
    throw ModelError(fmt::format("casing ring: expected at least 3 nodes, got {}", nodes.size()));
  std::vector<std::size_t> order(nodes.size());
  std::iota(order.begin(), order.end(), 0);
  std::vector<double> angle(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!positions[i].allFinite() || positions[i].norm() == 0)
      throw ModelError(
          fmt::format("casing ring: {} lies on the rotor axis (or is not finite)", name(nodes[i])));
    angle[i] = std::atan2(positions[i].y(), positions[i].x());
  }
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return angle[i] < angle[j]; });
  for (std::size_t i : order) {
    nodes_.push_back(nodes[i]);
    positions_.push_back(positions[i]);
    angles_.push_back(angle[i]);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const std::size_t j = (i + 1) % nodes_.size();
    if (std::count(nodes_.begin(), nodes_.end(), nodes_[i]) != 1)
      throw ModelError(fmt::format("casing ring: {} is given twice", name(nodes_[i])));
    const double gap =
        j == 0 ? angles_[0] + 2 * std::numbers::pi - angles_[i] : angles_[j] - angles_[i];
    if (!(gap > 1e-9))
      throw ModelError(fmt::format("casing ring: {} and {} lie at the same angle about the axis",
                                   name(nodes_[i]), name(nodes_[j])));
    if (!(gap < std::numbers::pi))
      throw ModelError(fmt::format(
          "casing ring: {} and {} are {:.1f} degrees apart about the axis: the ring must go "
          "around the axis with gaps below 180 degrees",
          name(nodes_[i]), name(nodes_[j]), gap * 180 / std::numbers::pi));
  }
}

CasingRing::Share CasingRing::at(double theta) const {
  // The chord whose ends' angles bracket θ (θ taken into [θ₀, θ₀ + 2π)).
  const double turn = 2 * std::numbers::pi;
  double t = theta - angles_.front();
  t -= turn * std::floor(t / turn);
  t += angles_.front();
  const auto upper = std::upper_bound(angles_.begin(), angles_.end(), t);
  return on_chord(upper == angles_.begin() ? angles_.size() - 1  // rounding just below θ₀
                                           : static_cast<std::size_t>(upper - angles_.begin()) - 1,
                  theta);
}

CasingRing::Share CasingRing::on_chord(std::size_t a, double theta) const {
  Share share;
  share.a = a;
  share.b = (a + 1) % angles_.size();
  // The ray at θ meets x_a + s d (d = x_b − x_a) where (x_a + s d) × e = 0: s = N/D with
  // N = x_a × e and D = e × d; e′ = e_t and e″ = −e give N″ = −N, D″ = −D, so
  // s′ = (N′D − N D′)/D² and s″ = −2 D′ s′/D.
  const Eigen::Vector2d& xa = positions_[share.a];
  const Eigen::Vector2d d = positions_[share.b] - xa;
  const Eigen::Vector2d e(std::cos(theta), std::sin(theta)), et(-e.y(), e.x());
  const double n = cross(xa, e), dn = cross(xa, et), den = cross(e, d), dden = cross(et, d);
  share.s = n / den;
  share.ds = (dn * den - n * dden) / (den * den);
  share.dds = -2 * dden * share.ds / den;
  return share;
}

double CasingRing::chord_angle(std::size_t a) const {
  const std::size_t b = (a + 1) % angles_.size();
  return b == 0 ? angles_[0] + 2 * std::numbers::pi - angles_[a] : angles_[b] - angles_[a];
}

Eigen::Vector2d CasingRing::point(double theta) const {
  const Share share = at(theta);
  return (1 - share.s) * positions_[share.a] + share.s * positions_[share.b];
}

}  // namespace rubdyn
