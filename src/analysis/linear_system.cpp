#include "rubdyn/analysis/linear_system.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <cmath>

#include "rubdyn/core/error.hpp"
#include "rubdyn/model/assembly.hpp"
#include "rubdyn/solvers/dof_partition.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {
namespace {

// Above this many DOFs in a block, undamped modes come from Spectra instead of a dense solve.
constexpr Index kDenseUndampedLimit = 600;
// Modal damping forms a dense block C; beyond this it would not fit a sparse workflow.
constexpr Index kModalDampingLimit = 3000;

UndampedModes undamped_block(const SparseMatrix& m, const SparseMatrix& k, Index count) {
  if (m.rows() <= kDenseUndampedLimit) return solve_undamped_dense(Matrix(m), Matrix(k));
  return solve_undamped_sparse(m, k, std::min(count, m.rows() - 1));
}

double first_bending_frequency(const SparseMatrix& mass, const SparseMatrix& stiffness,
                               const std::vector<std::vector<Index>>& blocks) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& dofs : blocks) {
    const SparseMatrix m = extract_block(mass, dofs);
    const SparseMatrix k = extract_block(stiffness, dofs);
    const UndampedModes modes = undamped_block(m, k, 12);
    for (Index j = 0; j < modes.omega_squared.size(); ++j) {
      const double w = std::sqrt(std::max(0.0, modes.omega_squared[j]));
      if (is_rigid_body(k, modes.shapes.col(j).cast<Complex>(), dofs)) continue;
      ComplexVector full = ComplexVector::Zero(mass.rows());
      for (std::size_t i = 0; i < dofs.size(); ++i) full[dofs[i]] = modes.shapes(i, j);
      if (motion_shares(mass, full).lateral > 0.5) {
        best = std::min(best, w);
        break;
      }
    }
  }
  if (!std::isfinite(best))
    throw ModelError(
        "structural damping (the model's, or a shaft's own loss factor) needs a reference "
        "frequency: the model has no elastic bending mode; give [damping] model = "
        "\"structural\" with reference_frequency_hz (g = 0 leaves only the shafts' own)");
  return best;
}

SparseMatrix modal_damping(const SparseMatrix& mass, const SparseMatrix& stiffness,
                           const std::vector<std::vector<Index>>& blocks, double zeta) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (const auto& dofs : blocks) {
    const auto n = static_cast<Index>(dofs.size());
    if (n > kModalDampingLimit)
      throw ModelError(fmt::format(
          "modal damping needs all modes of a {}-DOF block (limit {}); use structural or Rayleigh "
          "damping for a model this size",
          n, kModalDampingLimit));
    const Matrix m(extract_block(mass, dofs));
    const SparseMatrix k = extract_block(stiffness, dofs);
    const UndampedModes modes = solve_undamped_dense(m, Matrix(k));
    Vector weights(n);
    for (Index j = 0; j < n; ++j) {
      const double w = std::sqrt(std::max(0.0, modes.omega_squared[j]));
      const bool rigid = is_rigid_body(k, modes.shapes.col(j).cast<Complex>(), dofs);
      weights[j] = rigid ? 0.0 : 2.0 * zeta * w;  // rigid-body modes stay undamped
    }
    const Matrix mphi = m * modes.shapes;
    const Matrix c = mphi * weights.asDiagonal() * mphi.transpose();
    const double drop = 1e-14 * c.cwiseAbs().maxCoeff();
    for (Index i = 0; i < n; ++i)
      for (Index j = 0; j < n; ++j)
        if (std::abs(c(i, j)) > drop) triplets.emplace_back(dofs[i], dofs[j], c(i, j));
  }
  SparseMatrix out(mass.rows(), mass.rows());
  out.setFromTriplets(triplets.begin(), triplets.end());
  return out;
}

}  // namespace

MotionShares motion_shares(const SparseMatrix& mass, const ComplexVector& shape) {
  const Vector md = mass.diagonal();
  MotionShares s;
  for (Index i = 0; i < shape.size(); ++i) {
    const double e = std::norm(shape[i]) * std::abs(md[i]);
    const auto dof = static_cast<Dof>(i % kDofsPerNode);
    if (dof == Dof::Uz)
      s.axial += e;
    else if (dof == Dof::Rz)
      s.torsional += e;
    else
      s.lateral += e;
  }
  const double total = s.lateral + s.axial + s.torsional;
  if (total > 0) {
    s.lateral /= total;
    s.axial /= total;
    s.torsional /= total;
  }
  return s;
}

SpoolShare dominant_spool(const LinearRotorSystem& system, const ComplexVector& shape) {
  if (system.spools.empty()) return {};
  const Vector md = system.mass.diagonal();
  // The last slot gathers the nodes of no spool.
  std::vector<double> energy(system.spools.size() + 1, 0.0);
  for (Index i = 0; i < shape.size(); ++i) {
    const int spool = system.node_spools.at(static_cast<std::size_t>(i / kDofsPerNode));
    const std::size_t slot =
        spool == kNoSpool ? system.spools.size() : static_cast<std::size_t>(spool);
    energy[slot] += std::norm(shape[i]) * std::abs(md[i]);
  }
  double total = 0.0;
  for (double e : energy) total += e;
  const auto most =
      static_cast<std::size_t>(std::max_element(energy.begin(), energy.end()) - energy.begin());
  SpoolShare out;
  out.spool = most == system.spools.size() ? kNoSpool : static_cast<int>(most);
  out.share = total > 0 ? energy[most] / total : 0.0;
  return out;
}

bool is_rigid_body(const SparseMatrix& stiffness, const ComplexVector& shape,
                   const std::vector<Index>& dofs) {
  const Vector qr = shape.real(), qi = shape.imag();  // real products: no complex copy of K
  const double strain = std::abs(qr.dot(stiffness * qr) + qi.dot(stiffness * qi));
  // A DOF that no stiffness reaches (a lone disk's rz) is weighted by the median stiffness of
  // its kind (translations, rotations), so that a motion along it still counts in the bound.
  Vector weights = stiffness.diagonal().cwiseAbs();
  const auto is_rotation = [&](Index i) {
    const Index dof = dofs.empty() ? i : dofs[static_cast<std::size_t>(i)];
    return dof % kDofsPerNode >= 3;
  };
  for (const bool rotation : {false, true}) {
    std::vector<double> values;
    for (Index i = 0; i < weights.size(); ++i)
      if (is_rotation(i) == rotation && weights[i] > 0) values.push_back(weights[i]);
    if (values.empty()) continue;
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    for (Index i = 0; i < weights.size(); ++i)
      if (is_rotation(i) == rotation && weights[i] == 0) weights[i] = *middle;
  }
  return strain <= 1e-12 * weights.dot(shape.cwiseAbs2());
}

// The undamped reference modes (for ω_ref and modal damping) come from the symmetric part of K:
// cross-coupled supports (kxy ≠ kyx) are non-conservative and have no undamped modes of their own,
// and the symmetric solvers read one triangle only.
SparseMatrix symmetric_part(const SparseMatrix& k) {
  SparseMatrix s = 0.5 * (k + SparseMatrix(k.transpose()));
  s.makeCompressed();
  return s;
}

double LinearRotorSystem::speed_ratio(Index node) const {
  if (node_spools.empty()) return 1.0;
  const int spool = node_spools.at(static_cast<std::size_t>(node));
  return spool == kNoSpool ? 0.0 : spools.at(static_cast<std::size_t>(spool)).speed_ratio;
}

Vector LinearRotorSystem::to_independent(const Vector& load) const {
  if (constraint_map.size() == 0) return load;
  return constraint_map.transpose() * load;
}

Vector LinearRotorSystem::expand(const Vector& q) const {
  if (constraint_map.size() == 0) return q;
  return constraint_map * q;
}

ComplexVector LinearRotorSystem::expand(const ComplexVector& q) const {
  if (constraint_map.size() == 0) return q;
  return constraint_map.cast<Complex>() * q;
}

std::vector<Index> LinearRotorSystem::eliminated_dofs() const {
  std::vector<Index> out = fixed_dofs;
  out.insert(out.end(), dependent_dofs.begin(), dependent_dofs.end());
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

SparseMatrix lalanne_ferraris_spin_acceleration(const SparseMatrix& gyroscopic) {
  // G = A − Aᵀ with A = ∫ ρI N_rxᵀ N_ry dz (rx read from the y–z plane's DOFs, ry from the
  // x–z plane's): A is G's block of y–z rows and x–z columns.
  const auto in_yz = [](Index i) {
    const auto d = static_cast<Dof>(i % kDofsPerNode);
    return d == Dof::Uy || d == Dof::Rx;
  };
  const auto in_xz = [](Index i) {
    const auto d = static_cast<Dof>(i % kDofsPerNode);
    return d == Dof::Ux || d == Dof::Ry;
  };
  SparseMatrix a = gyroscopic;
  a.prune([&](Index row, Index col, double) { return in_yz(row) && in_xz(col); });
  return a;
}

LinearRotorSystem build_linear_system(const RotorModel& model, LinearSystemOptions options) {
  AssembledMatrices a = assemble(model);
  if (options.spin_acceleration == SpinAccelerationForm::LalanneFerraris)
    a.spin_acceleration = lalanne_ferraris_spin_acceleration(a.gyroscopic);
  LinearRotorSystem sys;
  sys.mass = std::move(a.mass);
  sys.stiffness = std::move(a.stiffness);
  sys.gyroscopic = std::move(a.gyroscopic);
  sys.spools = model.spools();
  sys.node_spools = model.node_spools();
  sys.spin_acceleration = std::move(a.spin_acceleration);
  // A fixed DOF is eliminated exactly: with its rows and columns zero it couples to nothing, and
  // leaving it out of every block keeps every analysis from solving for it.
  // A rigid link's dependent DOFs likewise, once every matrix A is Pᵀ A P.
  sys.fixed_dofs = model.fixed_dofs();
  sys.constraint_map = model.constraint_map();
  sys.dependent_dofs = model.dependent_dofs();
  const std::vector<Index> eliminated = sys.eliminated_dofs();
  for (SparseMatrix* m : {&sys.mass, &sys.stiffness, &sys.gyroscopic, &sys.spin_acceleration,
                          &a.damping, &a.structural_stiffness, &a.loss_factor_stiffness}) {
    if (sys.constraint_map.size() > 0) {
      *m = SparseMatrix(sys.constraint_map.transpose()) * (*m) * sys.constraint_map;
      m->prune(0.0);
    }
    clear_dofs(*m, eliminated);
  }
  // Speed tables: their changes from rest, per table speed, as the matrices above are made.
  SparseMatrix speed_pattern(sys.size(), sys.size());  // where they reach: for the blocks
  for (const auto& element : model.elements()) {
    const auto* support = dynamic_cast<const SpringDamper*>(element.get());
    if (support == nullptr || !support->speed_dependent()) continue;
    LinearRotorSystem::SpeedDependentSupport s;
    s.name = std::string(support->name());
    s.table = support->speed_table();
    SparseMatrix reach(sys.size(), sys.size());
    for (double speed : s.table.speeds)
      for (const bool stiff : {true, false}) {
        const Matrix local = stiff ? Matrix(support->stiffness_at(speed) - support->stiffness())
                                   : Matrix(support->damping_at(speed) - support->damping());
        SparseMatrix m = assemble_element_matrix(sys.size(), *support, local);
        if (sys.constraint_map.size() > 0)
          m = SparseMatrix(sys.constraint_map.transpose()) * m * sys.constraint_map;
        clear_dofs(m, eliminated);
        m.prune(0.0);
        reach += m.cwiseAbs();
        (stiff ? s.stiffness : s.damping).push_back(std::move(m));
      }
    for (Index c = 0; c < reach.outerSize(); ++c)
      if (reach.col(c).nonZeros() > 0) s.dofs.push_back(c);
    speed_pattern += reach;
    sys.speed_dependent_supports.push_back(std::move(s));
  }
  const std::vector<std::vector<Index>> blocks = without_dofs(
      coupled_blocks(sys.size(), {&sys.mass, &sys.stiffness, &a.damping, &sys.gyroscopic,
                                  &sys.spin_acceleration, &speed_pattern}),
      eliminated);

  // One reference frequency for the model's structural damping and the elements' own loss
  // factors: the one [damping] gives, else the first elastic bending mode's.
  const auto* structural = std::get_if<StructuralDamping>(&model.damping());
  const bool loss_factors = a.loss_factor_stiffness.nonZeros() > 0;
  if (structural != nullptr || loss_factors)
    sys.damping_reference_frequency =
        structural != nullptr && structural->reference_frequency
            ? *structural->reference_frequency
            : first_bending_frequency(sys.mass, symmetric_part(sys.stiffness), blocks);
  SparseMatrix model_damping(sys.size(), sys.size());
  if (loss_factors) model_damping = a.loss_factor_stiffness / *sys.damping_reference_frequency;
  std::visit(
      [&](const auto& d) {
        using T = std::decay_t<decltype(d)>;
        if constexpr (std::is_same_v<T, StructuralDamping>) {
          model_damping += (d.g / *sys.damping_reference_frequency) * a.structural_stiffness;
        } else if constexpr (std::is_same_v<T, ModalDamping>) {
          model_damping += modal_damping(sys.mass, symmetric_part(sys.stiffness), blocks, d.zeta);
        } else if constexpr (std::is_same_v<T, RayleighDamping>) {
          model_damping += d.alpha * sys.mass + d.beta * sys.stiffness;
        }
      },
      model.damping());
  sys.damping = a.damping + model_damping;
  sys.damping.makeCompressed();
  clear_dofs(sys.damping, eliminated);  // Rayleigh's β K and α M are clear already
  sys.blocks = without_dofs(
      coupled_blocks(sys.size(), {&sys.mass, &sys.stiffness, &sys.damping, &sys.gyroscopic,
                                  &sys.spin_acceleration, &speed_pattern}),
      eliminated);
  return sys;
}

namespace {

// Σ over the speed-dependent supports of their change at Ω: ΔK (stiffness) or ΔC.
SparseMatrix speed_change(const LinearRotorSystem& sys, double speed, bool stiffness) {
  SparseMatrix out(sys.size(), sys.size());
  for (const auto& s : sys.speed_dependent_supports) {
    const auto [i, w] = s.table.bracket(speed);
    const std::vector<SparseMatrix>& m = stiffness ? s.stiffness : s.damping;
    out += (1 - w) * m[i];
    if (w != 0) out += w * m[i + 1];
  }
  return out;
}

}  // namespace

SparseMatrix LinearRotorSystem::stiffness_at(double speed) const {
  if (speed_dependent_supports.empty()) return stiffness;
  return stiffness + speed_change(*this, speed, true);
}

SparseMatrix LinearRotorSystem::damping_at(double speed) const {
  if (speed_dependent_supports.empty()) return damping;
  return damping + speed_change(*this, speed, false);
}

}  // namespace rubdyn
