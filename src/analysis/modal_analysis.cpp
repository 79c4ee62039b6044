#include "rubdyn/analysis/modal_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"
#include "rubdyn/solvers/quadratic_eigen.hpp"

namespace rubdyn {
namespace {

// Eigenvalues with |Im λ| below this share of |λ| are real (overdamped or rigid-body).
constexpr double kRealTolerance = 1e-12;
// Two eigenvalues this close (relative) form a repeated pair whose whirl is undetermined.
constexpr double kRepeatedTolerance = 1e-7;
// |ζ| below this is numerical zero: undamped models show |Re λ| ≈ 1e-10…1e-8 |λ| from round-off
// when stiff clamps put ω_max² near 1e13, so a mode counts as unstable only above it.
constexpr double kNeutralDamping = 1e-7;
// Blocks up to this many DOFs fall back to the dense solve when Arnoldi does not converge
// (the dense solve of a 2000-DOF block takes about 2 min and 0.5 GB: beyond it, the error stands).
constexpr Index kDenseFallbackLimit = 2000;
// Residuals above this mark a mode as numerically unreliable.
constexpr double kSpuriousResidual = 1e-6;
// A residual this large a share of the mode's own terms, entry by entry, means the eigenpair does
// not satisfy its equation at all: the modes of nearly massless DOFs come out at 0.6 … 1, genuine
// ones at 1e-12 … 2e-4 (the reference rotor's first 20, the highest least accurate).
constexpr double kMeaninglessResidual = 1e-2;

struct WhirlReading {
  Whirl whirl = Whirl::None;
  double ratio = 0;
  Index node = -1;
};

// Orbit direction at the node of largest lateral translation: for x = Re(X e^{iωt}),
// y = Re(Y e^{iωt}), the mean of x ẏ − y ẋ is ω Im(X Ȳ), so the sign of Im(X Ȳ) tells forward
// (counter-clockwise, +z spin) from backward.
WhirlReading read_whirl(const ComplexVector& shape) {
  const Index nodes = shape.size() / kDofsPerNode;
  WhirlReading best;
  double best_amplitude = 0;
  for (Index n = 0; n < nodes; ++n) {
    Complex x = shape[global_dof(n, Dof::Ux)];
    Complex y = shape[global_dof(n, Dof::Uy)];
    double amplitude = std::norm(x) + std::norm(y);
    if (amplitude <= best_amplitude) continue;
    best_amplitude = amplitude;
    best.node = n;
    best.ratio = 2.0 * std::imag(x * std::conj(y)) / amplitude;
  }
  if (best.node < 0) return best;
  if (best.ratio > 1e-3)
    best.whirl = Whirl::Forward;
  else if (best.ratio < -1e-3)
    best.whirl = Whirl::Backward;
  else
    best.whirl = Whirl::Planar;
  return best;
}

ModeKind classify_kind(const MotionShares& s) {
  if (s.lateral >= 0.9) return ModeKind::Lateral;
  if (s.axial >= 0.9) return ModeKind::Axial;
  if (s.torsional >= 0.9) return ModeKind::Torsional;
  return ModeKind::Coupled;
}

struct Residuals {
  double of_matrices = 0;  ///< ‖R‖ / ((|λ|²‖M‖ + |λ|‖D‖ + ‖K‖) ‖q‖)
  double of_terms = 0;     ///< ‖R‖ / ‖|λ|²|M||q| + |λ||D||q| + |K||q|‖ (componentwise)
};

// The residual R = (λ²M + λD + K) q against two scales. Against the matrices' norms it is the
// backward error. Against the terms themselves, entry by entry (|M| |q|: the magnitudes that
// each row's round-off is made of), it also catches a mode that lives on DOFs with next to no
// mass (a light or massless shaft's nodes): there the matrices' norms, set by the heavy DOFs,
// make the first measure call it exact while its eigenvalue is meaningless (1e7 Hz, ζ = ±0.5 in
// an undamped model). A stiff clamp's rows cancel large terms in a genuine mode, which this
// scale allows for.
Residuals relative_residuals(const SparseMatrix& m, const SparseMatrix& d, const SparseMatrix& k,
                             Complex lambda, const ComplexVector& q) {
  // Real matrices on the real and imaginary parts: no complex copies of the matrices.
  const Vector qr = q.real(), qi = q.imag();
  auto apply = [&](const SparseMatrix& a) {
    ComplexVector out(q.size());
    out.real() = a * qr;
    out.imag() = a * qi;
    return out;
  };
  const double r = ((lambda * lambda) * apply(m) + lambda * apply(d) + apply(k)).norm();
  const double matrices =
      (std::norm(lambda) * m.norm() + std::abs(lambda) * d.norm() + k.norm()) * q.norm();
  const Vector magnitude = q.cwiseAbs();
  const double terms = (std::norm(lambda) * (m.cwiseAbs() * magnitude) +
                        std::abs(lambda) * (d.cwiseAbs() * magnitude) + k.cwiseAbs() * magnitude)
                           .norm();
  return {matrices > 0 ? r / matrices : 0.0, terms > 0 ? r / terms : 0.0};
}

// The sparse solve asks Arnoldi for 2·count + 2 eigenvalues of the 2n-dimensional state space,
// with a Krylov space of about twice that (solvers/quadratic_eigen_sparse.cpp): when that space
// is most of the state space, the dense solve costs no more and finds every mode.
bool arnoldi_pays(Index block_dofs, Index count) {
  const Index eigenvalues = (2 * count + 2 + 3) / 4 * 4;
  return std::max<Index>(2 * eigenvalues, eigenvalues + 20) < 2 * block_dofs;
}

// Rigid-body motions a block can have beyond the modes asked for: the 6 of a free body (the
// lateral block's 4, the axial and torsional blocks' 1 each).
constexpr Index kMaxRigidBodyModes = 6;

void scale_largest_to_one(ComplexVector& v) {
  Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  if (std::abs(v[imax]) > 0) v /= v[imax];
}

}  // namespace

std::string_view to_string(Whirl whirl) {
  switch (whirl) {
    case Whirl::Forward:
      return "forward";
    case Whirl::Backward:
      return "backward";
    case Whirl::Planar:
      return "planar";
    case Whirl::Undetermined:
      return "undetermined";
    case Whirl::None:
      return "none";
  }
  return "?";
}

std::string_view to_string(ModeKind kind) {
  switch (kind) {
    case ModeKind::Lateral:
      return "lateral";
    case ModeKind::Axial:
      return "axial";
    case ModeKind::Torsional:
      return "torsional";
    case ModeKind::Coupled:
      return "coupled";
  }
  return "?";
}

double modal_assurance(const ComplexVector& a, const ComplexVector& b) {
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0 ? std::norm(a.dot(b)) / den : 0.0;
}

ModalSolver::ModalSolver(LinearRotorSystem system, ModalOptions options)
    : system_(std::move(system)), options_(options), cache_count_(options.count + 8) {
  for (const auto& dofs : system_.blocks) {
    Block b;
    b.dofs = dofs;
    b.mass = extract_block(system_.mass, dofs);
    b.stiffness = extract_block(system_.stiffness, dofs);
    b.damping = extract_block(system_.damping, dofs);
    b.gyroscopic = extract_block(system_.gyroscopic, dofs);
    for (const auto& support : system_.speed_dependent_supports)
      for (Index d : support.dofs)
        b.speed_tables = b.speed_tables || std::binary_search(dofs.begin(), dofs.end(), d);
    b.speed_dependent = b.gyroscopic.nonZeros() > 0 || b.speed_tables;
    const auto n = static_cast<Index>(dofs.size());
    // A dense damping matrix (modal damping: C = M Φ diag(2ζω) Φᵀ M couples every DOF) takes
    // away what Arnoldi gains from sparsity, and its modes came out to only ~1e-6: dense too.
    const bool dense_damping = 4 * b.damping.nonZeros() > n * n;
    b.dense = options_.method == ModalOptions::Method::Dense ||
              (options_.method == ModalOptions::Method::Automatic &&
               (n <= options_.dense_limit || dense_damping));
    if (!b.dense && 2 * n < 4) b.dense = true;  // Arnoldi needs room for the Krylov space
    if (!b.speed_dependent) b.cached = solve_block(b, 0.0, cache_count_);
    blocks_.push_back(std::move(b));  // dofs stay ascending: follow() searches them
  }
}

Mode ModalSolver::describe(const Block& block, const SparseMatrix& damping,
                           const SparseMatrix& stiffness, Complex lambda,
                           const ComplexVector& q) const {
  const double mag = std::abs(lambda);
  const bool real = std::abs(lambda.imag()) <= kRealTolerance * std::max(mag, 1e-300);
  Mode m;
  m.eigenvalue = real ? Complex(lambda.real(), 0.0) : lambda;
  m.natural_frequency = mag;
  m.damped_frequency = real ? 0.0 : lambda.imag();
  m.damping_ratio = mag > 0 ? -lambda.real() / mag : 0.0;
  m.log_decrement = real ? std::numeric_limits<double>::infinity()
                         : -2.0 * std::numbers::pi * lambda.real() / lambda.imag();
  m.rigid_body = is_rigid_body(stiffness, q, block.dofs);
  if (m.rigid_body) {
    // A rigid-body motion comes out as a pair ±ε (real or complex) of round-off: it has no
    // damping ratio or decrement to speak of, and reporting ζ = ±1 would mislead.
    m.damping_ratio = 0;
    m.log_decrement = std::numeric_limits<double>::infinity();
  }
  m.overdamped = real && !m.rigid_body;
  const Residuals r = relative_residuals(block.mass, damping, stiffness, lambda, q);
  m.residual = r.of_matrices;
  // A rigid-body shape's terms are all round-off: only the first measure applies to it.
  m.spurious =
      r.of_matrices > kSpuriousResidual || (!m.rigid_body && r.of_terms > kMeaninglessResidual);
  // A rigid-body motion is neutral: its ±ε roots say nothing about stability; a spurious mode's
  // eigenvalue is not to be trusted either way.
  // Growth must also exceed what the residual leaves uncertain in λ (the highest modes of a
  // stiff or light model are the least accurate).
  m.stable = m.rigid_body || m.spurious ||
             lambda.real() <= std::max(kNeutralDamping, 10 * r.of_terms) * mag;
  m.shape = ComplexVector::Zero(system_.size());
  for (std::size_t i = 0; i < block.dofs.size(); ++i)
    m.shape[block.dofs[i]] = q[static_cast<Index>(i)];
  if (real) m.shape = m.shape.real().cast<Complex>().eval();
  m.shape = system_.expand(m.shape);  // a rigid link's dependent DOFs follow their node
  scale_largest_to_one(m.shape);
  m.shares = motion_shares(system_.mass, m.shape);
  m.spool = dominant_spool(system_, m.shape);
  m.kind = classify_kind(m.shares);
  if (!real && m.shares.lateral > 0.5) {
    const WhirlReading w = read_whirl(m.shape);
    m.whirl = w.whirl;
    m.whirl_ratio = w.ratio;
    m.whirl_node = w.node;
  }
  return m;
}

SparseMatrix ModalSolver::damping_at(const Block& block, double speed) const {
  if (!block.speed_dependent) return block.damping;
  const SparseMatrix c =
      block.speed_tables ? extract_block(system_.damping_at(speed), block.dofs) : block.damping;
  return SparseMatrix(c + speed * block.gyroscopic);
}

SparseMatrix ModalSolver::stiffness_at(const Block& block, double speed) const {
  return block.speed_tables ? extract_block(system_.stiffness_at(speed), block.dofs)
                            : block.stiffness;
}

std::vector<Mode> ModalSolver::solve_block(const Block& block, double speed, Index count) const {
  const SparseMatrix d = damping_at(block, speed), k = stiffness_at(block, speed);
  const auto n = static_cast<Index>(block.dofs.size());
  const auto dense_solve = [&] {
    return solve_quadratic_eigen_dense(Matrix(block.mass), Matrix(d), Matrix(k));
  };
  // Rigid-body modes are reported but not counted: room for them as well.
  const Index asked = count + kMaxRigidBodyModes;
  QuadraticEigenResult eig;
  if (block.dense || !arnoldi_pays(n, asked)) {
    eig = dense_solve();
  } else {
    SparseEigenOptions so;
    so.count = 2 * asked + 2;  // conjugates count twice; +2 keeps a pair cut at the edge
    try {
      eig = solve_quadratic_eigen_sparse(block.mass, d, k, so);
    } catch (const SolverError&) {
      // The shift-invert LU fails when the shift is an eigenvalue, and Arnoldi may not converge
      // in its restarts: the dense solve has neither weakness, so a block small enough for it is
      // solved that way instead of failing (unless Sparse was asked for).
      if (n > kDenseFallbackLimit || options_.method == ModalOptions::Method::Sparse) throw;
      eig = dense_solve();
    }
  }
  // Keep one eigenvalue per conjugate pair, lowest |λ| first, and describe only the `count`
  // that are reported. An undamped rigid-body motion is a double root at 0 that round-off splits
  // into a conjugate pair (kept once) or a real pair ±ε: its negative twin is dropped too, so
  // that each rigid-body motion is one mode whichever solver ran. (A damped one, roots 0 and
  // −α under Rayleigh αM, keeps both: −α is no twin of ε.)
  const auto is_real = [](Complex lambda) {
    return std::abs(lambda.imag()) <= kRealTolerance * std::max(std::abs(lambda), 1e-300);
  };
  std::vector<Index> rigid_real;  // real roots with a rigid-body shape
  for (Index j = 0; j < eig.values.size(); ++j)
    if (is_real(eig.values[j]) && is_rigid_body(k, eig.vectors.col(j), block.dofs))
      rigid_real.push_back(j);
  const auto negative_twin = [&](Index j) {
    const double x = eig.values[j].real();
    if (!(x < 0)) return false;
    for (Index k : rigid_real) {
      const double y = eig.values[k].real();
      if (y > 0 && std::abs(x + y) <= 0.5 * std::abs(x)) return true;
    }
    return false;
  };
  std::vector<Index> order;
  for (Index j = 0; j < eig.values.size(); ++j) {
    const Complex lambda = eig.values[j];
    const bool real = is_real(lambda);
    if (real && std::find(rigid_real.begin(), rigid_real.end(), j) != rigid_real.end() &&
        negative_twin(j))
      continue;
    if (real || lambda.imag() > 0) order.push_back(j);
  }
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return std::abs(eig.values[a]) < std::abs(eig.values[b]); });
  std::vector<Mode> modes;
  Index elastic = 0;
  for (Index j : order) {
    if (elastic == count) break;
    modes.push_back(describe(block, d, k, eig.values[j], eig.vectors.col(j)));
    elastic += !modes.back().rigid_body;
  }
  return modes;
}

std::optional<Mode> ModalSolver::follow(const Mode& guess, double speed) const {
  // The block that carries the mode: the one holding its largest entry.
  Index peak = 0;
  guess.shape.cwiseAbs().maxCoeff(&peak);
  for (const Block& b : blocks_) {
    if (!std::binary_search(b.dofs.begin(), b.dofs.end(), peak)) continue;
    ComplexVector q0(static_cast<Index>(b.dofs.size()));
    for (std::size_t i = 0; i < b.dofs.size(); ++i)
      q0[static_cast<Index>(i)] = guess.shape[b.dofs[i]];
    const SparseMatrix d = damping_at(b, speed), k = stiffness_at(b, speed);
    const auto pair = refine_quadratic_eigenpair(b.mass, d, k, guess.eigenvalue, q0);
    if (!pair) return std::nullopt;
    Mode m = describe(b, d, k, pair->value, pair->vector);
    // Converging to another mode would silently switch branches: demand the same shape.
    if (modal_assurance(m.shape, guess.shape) < 0.8) return std::nullopt;
    return m;
  }
  return std::nullopt;
}

ModalResult ModalSolver::solve(double speed, Index count) const {
  // One mode beyond `count` is kept until the repeated-eigenvalue check below, so that the
  // partner of a pair at the cut is seen.
  const Index wanted = count + 1;
  ModalResult result;
  result.speed = speed;
  for (const Spool& spool : system_.spools) result.spool_names.push_back(spool.name);
  for (const Block& b : blocks_) {
    if (!b.speed_dependent && wanted <= cache_count_) {
      // The cached modes up to the `wanted`-th elastic one (rigid-body modes are not counted).
      Index elastic = 0;
      for (const Mode& m : b.cached) {
        if (elastic == wanted) break;
        result.modes.push_back(m);
        elastic += !m.rigid_body;
      }
    } else {
      std::vector<Mode> modes = solve_block(b, speed, wanted);
      std::move(modes.begin(), modes.end(), std::back_inserter(result.modes));
    }
  }
  std::sort(result.modes.begin(), result.modes.end(),
            [](const Mode& a, const Mode& b) { return a.natural_frequency < b.natural_frequency; });
  // Keeps every rigid-body mode and the first `n` elastic ones.
  const auto keep_elastic = [&result](Index n) {
    std::vector<Mode> kept;
    Index elastic = 0;
    for (Mode& m : result.modes) {
      if (!m.rigid_body && elastic == n) continue;
      elastic += !m.rigid_body;
      kept.push_back(std::move(m));
    }
    result.modes = std::move(kept);
  };
  keep_elastic(wanted);
  // A repeated eigenvalue (an isotropic rotor at rest) has no definite whirl.
  for (std::size_t i = 0; i < result.modes.size(); ++i) {
    Mode& m = result.modes[i];
    if (m.whirl == Whirl::None) continue;
    for (std::size_t j = 0; j < result.modes.size(); ++j) {
      if (i != j && std::abs(result.modes[j].eigenvalue - m.eigenvalue) <=
                        kRepeatedTolerance * m.natural_frequency) {
        m.whirl = Whirl::Undetermined;
        break;
      }
    }
  }
  keep_elastic(count);
  return result;
}

}  // namespace rubdyn
