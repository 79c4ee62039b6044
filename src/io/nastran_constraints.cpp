#include "io/detail/nastran_constraints.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

namespace rubdyn::bulk {
namespace {

using Vector3 = Eigen::Vector3d;

// "RBE3 12 (engine.bdf:40)": the card and where it is, for the model's messages.
std::string constraint_name(const Card& c) {
  return fmt::format("{} ({}:{})", c.label(), c.where().file, c.where().line);
}

// The equation's terms of a component's value: component c (0-5) of `node` along its direction.
void add_component(std::map<Index, double>& equation, Index node, int c, const Vector3& n,
                   double factor, std::vector<Index>* dofs = nullptr) {
  for (int k = 0; k < 3; ++k) {
    if (n[k] == 0.0) continue;
    const Index dof = global_dof(node, static_cast<Dof>(c / 3 * 3 + k));
    equation[dof] += factor * n[k];
    if (dofs) dofs->push_back(dof);
  }
}

}  // namespace

LinearConstraint solve_for_largest(const std::map<Index, double>& equation,
                                   const std::vector<Index>& candidates, std::string name,
                                   const Card& card, std::size_t field, std::string_view what) {
  double scale = 0.0;
  for (const auto& [dof, a] : equation) scale = std::max(scale, std::abs(a));
  std::optional<std::pair<Index, double>> chosen;
  for (Index d : candidates) {
    const auto it = equation.find(d);
    if (it != equation.end() && (!chosen || std::abs(it->second) > std::abs(chosen->second)))
      chosen = *it;
  }
  if (!chosen || !(std::abs(chosen->second) > 1e-12 * scale))
    card.fail(field, what,
              "the dependent DOF's coefficient is zero (or its terms cancel): the equation "
              "cannot be solved for it");
  LinearConstraint out{std::move(name), chosen->first, {}};
  for (const auto& [dof, a] : equation)
    if (dof != chosen->first && a != 0.0) out.terms.emplace_back(dof, -a / chosen->second);
  return out;
}

std::vector<LinearConstraint> solve_on_triplet(const std::vector<Vector3>& n,
                                               const std::vector<std::map<Index, double>>& rhs,
                                               const std::array<Index, 3>& dofs,
                                               const std::string& name) {
  const auto m = static_cast<int>(n.size());
  // The m columns of N (m × 3) with the largest |det|: those DOFs depend on the others.
  std::vector<int> best;
  double best_det = -1;
  for (int mask = 0; mask < 8; ++mask) {
    std::vector<int> cols;
    for (int k = 0; k < 3; ++k)
      if (mask & (1 << k)) cols.push_back(k);
    if (static_cast<int>(cols.size()) != m) continue;
    Matrix a(m, m);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        a(i, j) = n[static_cast<std::size_t>(i)][cols[static_cast<std::size_t>(j)]];
    const double det = std::abs(a.determinant());
    if (det > best_det) {
      best_det = det;
      best = cols;
    }
  }
  Matrix a(m, m);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      a(i, j) = n[static_cast<std::size_t>(i)][best[static_cast<std::size_t>(j)]];
  const Matrix inverse = a.inverse();
  // u_D = A⁻¹ (rhs − N_F u_F).
  std::vector<LinearConstraint> out;
  for (int j = 0; j < m; ++j) {
    std::map<Index, double> row;
    for (int i = 0; i < m; ++i) {
      const double w = inverse(j, i);
      for (const auto& [dof, v] : rhs[static_cast<std::size_t>(i)]) row[dof] += w * v;
      for (int k = 0; k < 3; ++k)
        if (std::find(best.begin(), best.end(), k) == best.end())
          row[dofs[static_cast<std::size_t>(k)]] -= w * n[static_cast<std::size_t>(i)][k];
    }
    LinearConstraint c{name, dofs[static_cast<std::size_t>(best[static_cast<std::size_t>(j)])], {}};
    for (const auto& [dof, v] : row)
      if (std::abs(v) > 1e-15) c.terms.emplace_back(dof, v);
    out.push_back(std::move(c));
  }
  return out;
}

LinearConstraint multipoint_constraint(const Card& c, const ConstraintGrids& grids) {
  std::map<Index, double> equation;
  std::vector<Index> dependent;
  bool first = true;
  // G C A triplets: fields 2-4 and 5-7 of the first line, and of each continuation (whose
  // field 1, NASTRAN's field 2, is blank).
  for (std::size_t line = 0; 8 * line + 2 <= c.size(); ++line) {
    if (line > 0 && !c.blank(8 * line + 1))
      c.fail(8 * line + 1, "blank", "expected a blank field before a continuation's G C A");
    for (const std::size_t f : {8 * line + 2, 8 * line + 5}) {
      if (c.blank(f)) {
        if (first) c.fail(f, "G1", "expected the dependent grid");
        if (!c.blank(f + 1) || !c.blank(f + 2))
          c.fail(f, "G", "a component and coefficient need their grid");
        continue;
      }
      const Index g = grids.grid(c, f, first ? "G1" : "G");
      const std::vector<int> comps = c.components(f + 1, first ? "C1" : "C");
      if (comps.size() != 1) c.fail(f + 1, "C", "expected one component (1-6)");
      const double a = c.real(f + 2, first ? "A1" : "A");
      add_component(equation, g, comps[0], grids.direction(g, comps[0]), a,
                    first ? &dependent : nullptr);
      first = false;
    }
  }
  if (first) c.fail(2, "G1", "expected at least one term (G1 C1 A1)");
  return solve_for_largest(equation, dependent, constraint_name(c), c, 4, "A1");
}

std::vector<LinearConstraint> interpolation_constraints(const Card& c,
                                                        const ConstraintGrids& grids) {
  if (!c.blank(2)) c.fail(2, "blank", "expected field 3 blank (RBE3 EID, blank, REFGRID, REFC)");
  const Index ref = grids.grid(c, 3, "REFGRID");
  const std::vector<int> refc = c.components(4, "REFC");
  // The independent components, each with its weight: WTi Ci Gi,1 Gi,2 ... repeated.
  struct Entry {
    Index node;
    int component;
    double weight;
  };
  std::vector<Entry> entries;
  std::optional<double> weight;
  std::vector<int> comps;
  for (std::size_t f = 5; f <= c.size();) {
    if (c.blank(f)) {
      ++f;
      continue;
    }
    const std::string t = c.text(f);
    if (t == "UM")
      c.fail(f, "UM",
             "UM (dependent DOFs moved off the reference grid) is not supported: make the "
             "reference grid's REFC components the dependent ones");
    if (t == "ALPHA") break;  // thermal expansion: not used
    if (!c.is_integer(f)) {
      weight = c.real(f, "WT");
      if (!(*weight > 0)) c.fail(f, "WT", fmt::format("expected a weight > 0, got {}", *weight));
      comps = c.components(f + 1, "C");
      f += 2;
      continue;
    }
    if (!weight) c.fail(f, "WT1", "expected a weight (a real such as 1.0) before the grids");
    const Index g = grids.grid(c, f, "G");
    if (g == ref) c.fail(f, "G", "the reference grid cannot be one of its own independent grids");
    for (int k : comps) entries.push_back({g, k, *weight});
    ++f;
  }
  if (entries.empty()) c.fail(5, "WT1", "expected independent grids (WT1 C1 G1,1 ...)");

  // Rotational components are weighted w Lc², Lc the independent grids' root-mean-square
  // distance from their weighted centroid, so a rotation and a translation weigh alike.
  Vector3 centroid = Vector3::Zero();
  double total = 0.0;
  std::set<Index> nodes;
  for (const Entry& e : entries) {
    nodes.insert(e.node);
    if (e.component >= 3) continue;
    centroid += e.weight * grids.position(e.node);
    total += e.weight;
  }
  if (total == 0.0) {
    for (Index n : nodes) centroid += grids.position(n);
    total = static_cast<double>(nodes.size());
  }
  centroid /= total;
  double mean_square = 0.0, size = 0.0;
  for (Index n : nodes) {
    mean_square += (grids.position(n) - centroid).squaredNorm() / static_cast<double>(nodes.size());
    size = std::max(size, grids.position(n).norm());
  }
  const double lc =
      std::sqrt(mean_square) > 1e-12 * std::max(size, 1.0) ? std::sqrt(mean_square) : 1.0;

  // Each component's value under a rigid motion (u, θ) of the reference grid: n·u + (r × n)·θ
  // for a translation, n·θ for a rotation (r from the reference grid to the grid). The
  // reference grid moves as the rigid motion that fits them best, weighted: x = A⁺ Sᵀ W values.
  const auto m = static_cast<Index>(entries.size());
  Matrix s(m, 6);
  Vector w(m);
  const Vector3 origin = grids.position(ref);
  for (Index i = 0; i < m; ++i) {
    const Entry& e = entries[static_cast<std::size_t>(i)];
    const Vector3 n = grids.direction(e.node, e.component);
    if (e.component < 3) {
      s.row(i) << n.transpose(), (grids.position(e.node) - origin).cross(n).transpose();
      w[i] = e.weight;
    } else {
      s.row(i) << 0.0, 0.0, 0.0, n.transpose();
      w[i] = e.weight * lc * lc;
    }
  }
  const Eigen::Matrix<double, 6, 6> a = s.transpose() * w.asDiagonal() * s;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(a);
  const double largest = eig.eigenvalues().maxCoeff();
  Eigen::Matrix<double, 6, 6> pseudo_inverse = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> undetermined = Eigen::Matrix<double, 6, 1>::Zero();
  for (int k = 0; k < 6; ++k) {
    const auto v = eig.eigenvectors().col(k);
    if (eig.eigenvalues()[k] > 1e-10 * largest)
      pseudo_inverse += v * v.transpose() / eig.eigenvalues()[k];
    else
      undetermined += v.cwiseAbs2();
  }
  const Matrix fit = pseudo_inverse * s.transpose() * w.asDiagonal();  // 6 x m

  // The reference grid's REFC components as model DOFs: a whole triplet is its three model
  // DOFs in any displacement system; a lone component must run along a model axis.
  std::vector<std::pair<int, int>> dependent;  // the model DOF, and its REFC digit's index
  for (int k : refc) {
    const int first = k / 3 * 3;
    const bool triplet =
        std::count_if(refc.begin(), refc.end(), [&](int j) { return j / 3 == k / 3; }) == 3;
    if (triplet) {
      dependent.emplace_back(k, k);
      continue;
    }
    const Vector3 n = grids.direction(ref, k);
    int along = -1;
    for (int j = 0; j < 3; ++j)
      if (std::abs(n[j]) >= 1 - 1e-12) along = j;
    if (along < 0)
      c.fail(4, "REFC",
             fmt::format("component {} of the reference grid runs skew to the basic axes (its "
                         "CD): give the whole triplet, or a CD along the basic axes",
                         k + 1));
    dependent.emplace_back(first + along, k);
  }
  std::vector<LinearConstraint> out;
  for (const auto& [j, digit] : dependent) {
    if (undetermined[j] > 1e-8)
      c.fail(4, "REFC",
             fmt::format("the independent grids' components cannot fix the reference grid's "
                         "component {} (collinear grids leave the rotation about their line "
                         "free): add components or grids, or leave it out of REFC",
                         digit + 1));
    std::map<Index, double> row;
    for (Index i = 0; i < m; ++i) {
      const Entry& e = entries[static_cast<std::size_t>(i)];
      add_component(row, e.node, e.component, grids.direction(e.node, e.component), fit(j, i));
    }
    double scale = 0.0;
    for (const auto& [dof, v] : row) scale = std::max(scale, std::abs(v));
    LinearConstraint l{constraint_name(c), global_dof(ref, static_cast<Dof>(j)), {}};
    for (const auto& [dof, v] : row)
      if (std::abs(v) > 1e-14 * scale) l.terms.emplace_back(dof, v);
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace rubdyn::bulk
