#include "io/detail/nastran_constraints.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <cmath>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace rubdyn::bulk {
namespace {

using Vector3 = Eigen::Vector3d;

// The equation's terms of a component's value: component c (0-5) of `node` along its direction.
void add_component(std::map<Index, double>& equation, Index node, int c, const Vector3& n,
                   double factor) {
  for (int k = 0; k < 3; ++k) {
    if (n[k] == 0.0) continue;
    const Index dof = global_dof(node, static_cast<Dof>(c / 3 * 3 + k));
    equation[dof] += factor * n[k];
  }
}

}  // namespace

std::optional<std::vector<LinearConstraint>> solve_triplet(
    const std::vector<TripletEquation>& equations, const std::array<bool, 3>& free,
    const std::string& name) {
  const auto m = static_cast<Index>(equations.size());
  if (m == 0 || m > 3) return std::nullopt;
  // The rows, each scaled to unit length for the choice of columns.
  Matrix rows(m, 3);
  for (Index i = 0; i < m; ++i) {
    const Vector3& l = equations[static_cast<std::size_t>(i)].left;
    const Vector3 unit = l.norm() > 0 ? Vector3(l.normalized()) : l;
    rows.row(i) = unit.transpose();
  }
  std::vector<int> best;
  double best_det = 0;
  for (int mask = 0; mask < 8; ++mask) {
    std::vector<int> cols;
    for (int k = 0; k < 3; ++k)
      if ((mask & (1 << k)) && free[static_cast<std::size_t>(k)]) cols.push_back(k);
    if (static_cast<Index>(cols.size()) != m || std::popcount(static_cast<unsigned>(mask)) != m)
      continue;
    Matrix a(m, m);
    for (Index i = 0; i < m; ++i)
      for (Index j = 0; j < m; ++j) a(i, j) = rows(i, cols[static_cast<std::size_t>(j)]);
    const double det = std::abs(a.determinant());
    if (det > best_det) {
      best_det = det;
      best = cols;
    }
  }
  if (!(best_det > 1e-9)) return std::nullopt;
  Matrix a(m, m);
  for (Index i = 0; i < m; ++i)
    for (Index j = 0; j < m; ++j)
      a(i, j) = equations[static_cast<std::size_t>(i)].left[best[static_cast<std::size_t>(j)]];
  const Matrix inverse = a.inverse();
  const TripletEquation& any = equations.front();
  const auto dof = [&](int k) { return global_dof(any.node, static_cast<Dof>(any.first + k)); };
  // u_D = A⁻¹ (rhs − L_F u_F), F the free DOFs left (a fixed one is 0).
  std::vector<LinearConstraint> out;
  for (Index j = 0; j < m; ++j) {
    std::map<Index, double> row;
    for (Index i = 0; i < m; ++i) {
      const TripletEquation& e = equations[static_cast<std::size_t>(i)];
      const double w = inverse(j, i);
      for (const auto& [d, v] : e.rhs) row[d] += w * v;
      for (int k = 0; k < 3; ++k)
        if (free[static_cast<std::size_t>(k)] &&
            std::find(best.begin(), best.end(), k) == best.end())
          row[dof(k)] -= w * e.left[k];
    }
    double scale = 0.0;
    for (const auto& [d, v] : row) scale = std::max(scale, std::abs(v));
    LinearConstraint c{name, dof(best[static_cast<std::size_t>(j)]), {}};
    for (const auto& [d, v] : row)
      if (std::abs(v) > 1e-14 * scale) c.terms.emplace_back(d, v);
    out.push_back(std::move(c));
  }
  return out;
}

TripletEquation multipoint_constraint(const Card& c, const ConstraintGrids& grids) {
  std::map<Index, double> equation;
  int first_component = 0;
  Index first_node = 0;
  bool first = true;
  // G C A triplets: fields 2-4 and 5-7 of the first line, and of each continuation (whose
  // field 1, NASTRAN's field 2, is blank).
  for (std::size_t line = 0; 8 * line + 2 <= c.size(); ++line) {
    if (line > 0 && !c.blank(8 * line + 1))
      c.fail(8 * line + 1, "blank", "expected a blank field before a continuation's G C A");
    if (!c.blank(8 * line + 8))
      c.fail(8 * line + 8, "blank", "expected a blank last field (a line holds two G C A)");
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
      if (first) {
        first_component = comps[0];
        first_node = g;
      }
      const double a = c.real(f + 2, first ? "A1" : "A");
      add_component(equation, g, comps[0], grids.direction(g, comps[0]), a);
      first = false;
    }
  }
  if (first) c.fail(2, "G1", "expected at least one term (G1 C1 A1)");
  // The first term's triplet is the equation's left side (with any other term on it).
  TripletEquation out;
  out.node = first_node;
  out.first = first_component / 3 * 3;
  double scale = 0.0;
  for (const auto& [dof, a] : equation) {
    scale = std::max(scale, std::abs(a));
    const Index k = dof - global_dof(out.node, static_cast<Dof>(out.first));
    if (dof / kDofsPerNode == out.node && k >= 0 && k < 3)
      out.left[k] += a;
    else
      out.rhs[dof] -= a;
  }
  if (!(out.left.norm() > 1e-12 * scale))
    c.fail(4, "A1",
           "the dependent component's coefficient is zero (or its terms cancel): the equation "
           "cannot be solved for it");
  return out;
}

Interpolation interpolation_constraints(const Card& c, const ConstraintGrids& grids) {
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
  std::optional<std::size_t> um;  // the field of UM
  for (std::size_t f = 5; f <= c.size();) {
    if (c.blank(f)) {
      ++f;
      continue;
    }
    const std::string t = c.text(f);
    if (t == "UM") {
      um = f;
      break;
    }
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
  // UM GM1 CM1 GM2 CM2 ... (blanks between pairs), up to ALPHA: the dependent components in
  // place of REFC's, each one of the RBE3's own and along a model DOF.
  std::vector<Index> dependent;
  if (um) {
    std::size_t f = *um + 1;
    for (; f <= c.size(); ++f) {
      if (c.blank(f)) continue;
      if (c.text(f) == "ALPHA") break;
      const Index g = grids.grid(c, f, "GM");
      for (int k : c.components(f + 1, "CM")) {
        const bool own =
            g == ref ? std::find(refc.begin(), refc.end(), k) != refc.end()
                     : std::any_of(entries.begin(), entries.end(),
                                   [&](const Entry& e) { return e.node == g && e.component == k; });
        if (!own)
          c.fail(f + 1, "CM",
                 fmt::format("component {} of this grid is not one of the RBE3's: a UM component "
                             "is one of REFGRID's REFC or of a grid Gi,j's Ci",
                             k + 1));
        const Vector3 n = grids.direction(g, k);
        Eigen::Index along = 0;
        if (n.cwiseAbs().maxCoeff(&along) < 1 - 1e-12)
          c.fail(f + 1, "CM",
                 fmt::format("component {} of this grid runs skew to the model's DOFs (its "
                             "displacement system): a UM component must be one of them",
                             k + 1));
        const Index dof = global_dof(g, static_cast<Dof>(k / 3 * 3 + static_cast<int>(along)));
        if (std::find(dependent.begin(), dependent.end(), dof) != dependent.end())
          c.fail(f + 1, "CM", fmt::format("component {} of this grid is given twice", k + 1));
        dependent.push_back(dof);
      }
      ++f;  // past CM
    }
    if (dependent.size() != refc.size())
      c.fail(*um, "UM",
             fmt::format("UM gives {} component(s) for the {} of REFC: as many as REFC's, which "
                         "they take the place of",
                         dependent.size(), refc.size()));
  }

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
  for (int k = 0; k < 6; ++k) {
    const auto v = eig.eigenvectors().col(k);
    if (eig.eigenvalues()[k] > 1e-10 * largest)
      pseudo_inverse += v * v.transpose() / eig.eigenvalues()[k];
  }
  const Matrix fit = pseudo_inverse * s.transpose() * w.asDiagonal();  // 6 x m

  // Each REFC component along its direction n (the reference grid's CD): n·u = n·x, its rows
  // of the fit. A component with a part in A's null space is not fixed by the independent grids.
  std::vector<TripletEquation> out;
  for (int k : refc) {
    const Vector3 n = grids.direction(ref, k);
    const int first = k / 3 * 3;
    double free_part = 0.0;
    for (int e = 0; e < 6; ++e) {
      const auto v = eig.eigenvectors().col(e);
      if (eig.eigenvalues()[e] > 1e-10 * largest) continue;
      free_part += std::pow(n.dot(v.segment<3>(first)), 2);
    }
    if (free_part > 1e-8)
      c.fail(4, "REFC",
             fmt::format("the independent grids' components cannot fix the reference grid's "
                         "component {} (collinear grids leave the rotation about their line "
                         "free): add components or grids, or leave it out of REFC",
                         k + 1));
    TripletEquation eq;
    eq.node = ref;
    eq.first = first;
    eq.left = n;
    for (Index i = 0; i < m; ++i) {
      const Entry& e = entries[static_cast<std::size_t>(i)];
      add_component(eq.rhs, e.node, e.component, grids.direction(e.node, e.component),
                    n.dot(fit.col(i).segment<3>(first)));
    }
    double scale = 0.0;
    for (const auto& [dof, v] : eq.rhs) scale = std::max(scale, std::abs(v));
    std::erase_if(eq.rhs, [&](const auto& t) { return std::abs(t.second) <= 1e-14 * scale; });
    out.push_back(std::move(eq));
  }
  return {std::move(out), std::move(dependent)};
}

std::optional<std::vector<LinearConstraint>> solve_for(
    const std::vector<TripletEquation>& equations, const std::vector<Index>& dependent,
    const std::string& name) {
  const auto m = static_cast<Index>(equations.size());
  if (m == 0 || static_cast<Index>(dependent.size()) != m) return std::nullopt;
  // Each equation as Σ e_j q_j = 0 over every DOF it names.
  std::vector<std::map<Index, double>> rows(equations.size());
  std::set<Index> others;
  for (std::size_t i = 0; i < equations.size(); ++i) {
    const TripletEquation& e = equations[i];
    for (int k = 0; k < 3; ++k)
      if (e.left[k] != 0.0) rows[i][global_dof(e.node, static_cast<Dof>(e.first + k))] += e.left[k];
    for (const auto& [dof, v] : e.rhs) rows[i][dof] -= v;
    for (const auto& [dof, v] : rows[i])
      if (std::find(dependent.begin(), dependent.end(), dof) == dependent.end()) others.insert(dof);
  }
  // E_D q_D = −E_R q_R, with E_D well conditioned.
  Matrix ed = Matrix::Zero(m, m), er = Matrix::Zero(m, static_cast<Index>(others.size()));
  const std::vector<Index> rest(others.begin(), others.end());
  for (Index i = 0; i < m; ++i)
    for (const auto& [dof, v] : rows[static_cast<std::size_t>(i)]) {
      const auto d = std::find(dependent.begin(), dependent.end(), dof);
      if (d != dependent.end())
        ed(i, d - dependent.begin()) = v;
      else
        er(i, std::lower_bound(rest.begin(), rest.end(), dof) - rest.begin()) = v;
    }
  // One decomposition: its singular values judge E_D's condition, and it solves.
  const Eigen::JacobiSVD<Matrix> svd(ed, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vector sigma = svd.singularValues();
  if (!(sigma[m - 1] > 1e-9 * sigma[0])) return std::nullopt;
  const Matrix solution = -svd.solve(er);  // q_D = S q_R
  std::vector<LinearConstraint> out;
  for (Index i = 0; i < m; ++i) {
    LinearConstraint l;
    l.name = name;
    l.dependent = dependent[static_cast<std::size_t>(i)];
    const double scale = rest.empty() ? 0.0 : solution.row(i).cwiseAbs().maxCoeff();
    for (std::size_t j = 0; j < rest.size(); ++j)
      if (std::abs(solution(i, static_cast<Index>(j))) > 1e-14 * scale)
        l.terms.emplace_back(rest[j], solution(i, static_cast<Index>(j)));
    out.push_back(std::move(l));
  }
  return out;
}

}  // namespace rubdyn::bulk
