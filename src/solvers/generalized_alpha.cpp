#include "rubdyn/solvers/generalized_alpha.hpp"

#include <fmt/format.h>
#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "rubdyn/core/error.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {

// The accelerations at the start (and after breakpoints) are M⁻¹ (f − C v − K q) over the DOFs
// with mass; M restricted to them must be regular.
constexpr const char* kSingularMass =
    "the mass matrix is singular over the DOFs that have mass (a mass matrix that couples them "
    "without being positive definite)";

// The speed correction of a solve (Impl::solve) is summed until its last term is this small
// against the solution, in at most kSeriesMaxTerms terms each at most kSeriesMaxContraction of
// the one before; past kSeriesTermsBeforeRefresh terms the next step factorises afresh. Three
// terms reach rounding while the speed has moved by about 1e-5 of M/(βh²) against G/(βh).
// The sparse path's low-rank update keeps J⁻¹ E_P (n × p), p solves at each factorisation of
// the linear part: up to this many DOFs P (a bladed disk in a casing ring of 64 nodes has 198).
constexpr Index kSparseLowRankMost = 256;
// Up to this many DOFs P an update takes P whole; beyond, only the part its tangent touches.
constexpr Index kLowRankWhole = 24;

constexpr double kSeriesTolerance = 1e-15, kSeriesMaxContraction = 0.05;
constexpr int kSeriesMaxTerms = 8, kSeriesTermsBeforeRefresh = 3;

namespace {

// An Eigen expression is reduced in place: no temporary vector (a malloc per Newton iteration).
template <class Expression>
double max_abs(const Eigen::MatrixBase<Expression>& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

// Every entry finite, in one pass: a sum is NaN or ±∞ as soon as one entry is (allFinite() makes
// two passes, a step's third largest cost on small models).
template <class Expression>
bool all_finite(const Eigen::MatrixBase<Expression>& v) {
  return std::isfinite(v.sum());
}

}  // namespace

// A step with a coupled state has converged when its values moved by less than this (relative)
// in the last iteration, besides the residual.
constexpr double kCoupledStateTolerance = 1e-6;

TimeScheme TimeScheme::newmark_average_acceleration() { return {"newmark", 0.0, 0.0, 0.25, 0.5}; }

TimeScheme TimeScheme::hht(double alpha) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0))
    throw InputError({}, "", fmt::format("HHT-alpha needs -1/3 <= alpha <= 0, got {}", alpha));
  return {"hht", 0.0, -alpha, 0.25 * (1 - alpha) * (1 - alpha), 0.5 - alpha};
}

TimeScheme TimeScheme::generalized_alpha(double rho) {
  if (!(rho >= 0.0 && rho <= 1.0))
    throw InputError({}, "", fmt::format("generalized-alpha needs 0 <= rho_inf <= 1, got {}", rho));
  const double am = (2 * rho - 1) / (rho + 1), af = rho / (rho + 1);
  return {"generalized-alpha", am, af, 0.25 * (1 - am + af) * (1 - am + af), 0.5 - am + af};
}

// Matrices of the system in dense form for small models (faster per step) or sparse for large
// ones, with the iteration matrix J = c_M M + c_C C(t) + c_K K(t) − c_C ∂g/∂q̇ − c_K ∂g/∂q and
// its factorisation, reused while its coefficients are unchanged and g has no tangent.
//
// A nonlinear tangent on few DOFs P (a contact on one node touches 6 of them): J = J_lin +
// E_P T E_Pᵀ, so the factorisation of the linear part (A = J_lin⁻¹, dense: its inverse) and
// A_{:,P} are kept while the coefficients stay, and each Newton iteration only factorises the
// p×p matrix S = I + T A_PP (Woodbury): J⁻¹ r = A r − A_P S⁻¹ T (A r)_P. A rubbing step then
// costs a solve and O(n p + p³) (dense O(n²)), not a factorisation of J.
class GeneralizedAlphaIntegrator::Impl {
 public:
  Impl(const SecondOrderSystem& s, const StepControl& control)
      : sys(s), n(s.size()), dense(n <= control.dense_limit) {
    if (dense) {
      m = Matrix(s.mass());
      c0 = Matrix(s.damping());
      c1 = Matrix(s.varying_damping());
      k0 = Matrix(s.stiffness());
      k1 = Matrix(s.varying_stiffness());
    } else {
      // One fixed sparsity pattern: the union of all matrices and of the nonlinear tangents.
      std::vector<Eigen::Triplet<double>> t;
      for (const SparseMatrix* a :
           {&s.mass(), &s.damping(), &s.varying_damping(), &s.stiffness(), &s.varying_stiffness()})
        for (Index c = 0; c < a->outerSize(); ++c)
          for (SparseMatrix::InnerIterator it(*a, c); it; ++it)
            t.emplace_back(it.row(), it.col(), 0.0);
      for (auto [i, j] : s.nonlinear_pattern()) t.emplace_back(i, j, 0.0);
      for (Index i = 0; i < n; ++i) t.emplace_back(i, i, 0.0);
      pattern = SparseMatrix(n, n);
      pattern.setFromTriplets(t.begin(), t.end());
      pattern.makeCompressed();
    }
    local_of.assign(static_cast<std::size_t>(n), -1);
    for (auto [i, j] : s.nonlinear_pattern())
      for (Index d : {i, j})
        if (local_of[static_cast<std::size_t>(d)] < 0) {
          local_of[static_cast<std::size_t>(d)] = static_cast<Index>(low_rank_dofs.size());
          low_rank_dofs.push_back(d);
        }
    // Worth it while p stays well below n (dense: otherwise the full inverse is as cheap) or,
    // sparse, while p is moderate: each factorisation of the linear part costs p more solves for
    // J⁻¹ E_P. An update uses only the DOFs of P its tangent touches, which must stay few.
    const auto p = static_cast<Index>(low_rank_dofs.size());
    low_rank = control.low_rank_updates && p > 0 && (dense ? 3 * p <= n : p <= kSparseLowRankMost);
    touched_of.assign(static_cast<std::size_t>(p), -1);
    // M is factorised once for the accelerations at the start and after breakpoints, over the
    // DOFs that have mass: a massless DOF (a shaft of density 0) is held by stiffness alone, its
    // row is K q = f, and its acceleration is left at 0 (no M multiplies it; the scheme's own
    // update gives it one from the next steps).
    const Vector diagonal = s.mass().diagonal();
    for (Index i = 0; i < n; ++i)
      if (diagonal[i] != 0.0 || s.mass().col(i).norm() != 0.0) massive.push_back(i);
    // Scaled to a unit diagonal (Jacobi), so that regularity is judged the same whether a DOF
    // weighs a tonne or a microgram (a nearly massless shaft).
    mass_scale.resize(static_cast<Index>(massive.size()));
    for (std::size_t i = 0; i < massive.size(); ++i) {
      const double mii = std::abs(diagonal[massive[i]]);
      mass_scale[static_cast<Index>(i)] = mii > 0 ? 1.0 / std::sqrt(mii) : 1.0;
    }
    const SparseMatrix massive_mass =
        mass_scale.asDiagonal() * extract_block(s.mass(), massive) * mass_scale.asDiagonal();
    if (dense) {
      mass_lu.compute(Matrix(massive_mass));
      if (!(mass_lu.rcond() > 1e-14)) throw ModelError(kSingularMass);
    } else {
      mass_slu.compute(massive_mass);
      if (mass_slu.info() != Eigen::Success) throw ModelError(kSingularMass);
    }
  }

  void mass_times(const Vector& x, Vector& out) const {
    if (dense)
      out.noalias() = m * x;
    else
      out = sys.mass() * x;
  }

  /// out = C(t) v + K(t) q with the scales c, k (no allocation on the dense path).
  void internal(double c, double k, const Vector& q, const Vector& v, Vector& out) const {
    if (dense) {
      if (!(c == combined_c && k == combined_k)) {
        c_total = c0 + c * c1;
        k_total = k0 + k * k1;
        combined_c = c;
        combined_k = k;
      }
      out.noalias() = c_total * v;
      out.noalias() += k_total * q;
      return;
    }
    out = sys.damping() * v + sys.stiffness() * q;
    if (c != 0) out += c * (sys.varying_damping() * v);
    if (k != 0) out += k * (sys.varying_stiffness() * q);
  }
  Vector internal(double c, double k, const Vector& q, const Vector& v) const {
    Vector out(q.size());
    internal(c, k, q, v, out);
    return out;
  }

  Vector solve_mass(const Vector& rhs) const {
    // M a = r as (D M D)(D⁻¹ a) = D r over the DOFs with mass.
    Vector part(static_cast<Index>(massive.size()));
    for (std::size_t i = 0; i < massive.size(); ++i)
      part[static_cast<Index>(i)] = mass_scale[static_cast<Index>(i)] * rhs[massive[i]];
    const Vector solved = dense ? Vector(mass_lu.solve(part)) : Vector(mass_slu.solve(part));
    Vector out = Vector::Zero(rhs.size());
    for (std::size_t i = 0; i < massive.size(); ++i)
      out[massive[i]] = mass_scale[static_cast<Index>(i)] * solved[static_cast<Index>(i)];
    return out;
  }

  struct Key {
    double cm, cc, ck, c, k;
    bool operator==(const Key&) const = default;
  };

  /// Makes J solvable, reusing the last factorisation while it stays exact or, when only the
  /// scales (c, k) moved, correcting for them in `solve`. `reuse` false factorises afresh.
  /// Returns false if J is singular. `tangent` and `stats` must outlive the solves that follow.
  bool factorize(const Key& key, const NonlinearTangent& tangent, IntegrationStats& stats,
                 bool reuse = true) {
    pending = {key, &tangent, &stats};
    const bool has_tangent = !tangent.d_q.empty() || !tangent.d_qdot.empty();
    // Same scheme coefficients (step size): the scales alone moved, by D = ΔcC C₁ + ΔkK K₁.
    const bool drift_ok = reuse && factored && !refresh && key.cm == last_key.cm &&
                          key.cc == last_key.cc && key.ck == last_key.ck;
    if (low_rank) {
      if (!(factored && !last_had_tangent && (key == last_key || drift_ok))) {
        if (!factorize_full(key, NonlinearTangent{}, stats)) return false;
        if (dense) {
          inverse_columns = inverse(Eigen::all, low_rank_dofs);
        } else {
          Matrix unit = Matrix::Zero(n, static_cast<Index>(low_rank_dofs.size()));
          for (std::size_t c = 0; c < low_rank_dofs.size(); ++c)
            unit(low_rank_dofs[c], static_cast<Index>(c)) = 1.0;
          inverse_columns = slu.solve(unit);  // J⁻¹ E_P
        }
        inverse_block = inverse_columns(low_rank_dofs, Eigen::all);
      }
      set_drift(key);
      update_active = has_tangent && update_low_rank(key, tangent);
      if (update_active || !has_tangent) {
        if (update_active) ++stats.low_rank_updates;
        return true;
      }
      // The p×p matrix is singular or the tangent left P: factorise J as a whole.
    } else if (factored && !has_tangent && !last_had_tangent && (key == last_key || drift_ok)) {
      set_drift(key);
      return true;
    }
    return factorize_full(key, tangent, stats);
  }

  /// J − (the factorised matrix) = drift_c C₁ + drift_k K₁ for the scales of `key`.
  void set_drift(const Key& key) {
    drift_c = key.cc * (key.c - last_key.c);
    drift_k = key.ck * (key.k - last_key.k);
  }

  /// T = −c_K ∂g/∂q − c_C ∂g/∂q̇ on the DOFs of P it touches (Q: a contact on a casing ring
  /// touches a few of the ring's many DOFs) and the LU of S = I + T A_QQ; false if S is
  /// singular, an entry lies outside P, or Q is too large a share of J for the update to pay.
  bool update_low_rank(const Key& key, const NonlinearTangent& tangent) {
    const Index p = static_cast<Index>(low_rank_dofs.size());
    // A small P (a contact on one node) is taken whole, without finding what the tangent
    // touches: its rows and columns that it does not touch are zero in T.
    if (p <= kLowRankWhole) return update_whole(key, tangent);
    touched.clear();
    for (const auto* entries : {&tangent.d_q, &tangent.d_qdot})
      for (const auto& e : *entries)
        for (Index d : {e.row(), e.col()}) {
          const Index i = local_of[static_cast<std::size_t>(d)];
          if (i < 0) {
            clear_touched();
            return false;
          }
          if (touched_of[static_cast<std::size_t>(i)] < 0) {
            touched_of[static_cast<std::size_t>(i)] = static_cast<Index>(touched.size());
            touched.push_back(i);
          }
        }
    const auto q = static_cast<Index>(touched.size());
    // All of P (a contact on one node): A_PP and A_{:,P} as kept, in P's order.
    all_touched = q == p;
    if (all_touched)
      for (Index i = 0; i < p; ++i) touched_of[static_cast<std::size_t>(i)] = i;
    if (!all_touched && 3 * q > n) {
      clear_touched();
      return false;
    }
    update.setZero(q, q);
    for (const auto* entries : {&tangent.d_q, &tangent.d_qdot}) {
      const double scale = entries == &tangent.d_q ? key.ck : key.cc;
      for (const auto& e : *entries)
        update(touched_of[static_cast<std::size_t>(local_of[static_cast<std::size_t>(e.row())])],
               touched_of[static_cast<std::size_t>(local_of[static_cast<std::size_t>(e.col())])]) -=
            scale * e.value();
    }
    if (all_touched) {
      small_lu.compute(Matrix::Identity(p, p) + update * inverse_block);
    } else {
      touched_dofs.resize(static_cast<std::size_t>(q));
      for (Index k = 0; k < q; ++k)
        touched_dofs[static_cast<std::size_t>(k)] =
            low_rank_dofs[static_cast<std::size_t>(touched[static_cast<std::size_t>(k)])];
      touched_columns = inverse_columns(Eigen::all, touched);
      small_lu.compute(Matrix::Identity(q, q) + update * inverse_block(touched, touched));
    }
    clear_touched();
    // A pivot test, not rcond(): the estimate's extra solves cost more than this p×p LU itself.
    const auto pivots = small_lu.matrixLU().diagonal().cwiseAbs();
    return pivots.minCoeff() > 1e-14 * pivots.maxCoeff();
  }
  // T on all of P and the LU of S = I + T A_PP.
  bool update_whole(const Key& key, const NonlinearTangent& tangent) {
    const Index p = static_cast<Index>(low_rank_dofs.size());
    all_touched = true;
    update.setZero(p, p);
    auto add = [&](const std::vector<Eigen::Triplet<double>>& entries, double scale) {
      for (const auto& e : entries) {
        const Index i = local_of[static_cast<std::size_t>(e.row())];
        const Index j = local_of[static_cast<std::size_t>(e.col())];
        if (i < 0 || j < 0) return false;
        update(i, j) -= scale * e.value();
      }
      return true;
    };
    if (!add(tangent.d_q, key.ck) || !add(tangent.d_qdot, key.cc)) return false;
    small_lu.compute(Matrix::Identity(p, p) + update * inverse_block);
    const auto pivots = small_lu.matrixLU().diagonal().cwiseAbs();
    return pivots.minCoeff() > 1e-14 * pivots.maxCoeff();
  }
  void clear_touched() {
    if (all_touched)
      std::fill(touched_of.begin(), touched_of.end(), -1);
    else
      for (Index i : touched) touched_of[static_cast<std::size_t>(i)] = -1;
  }

  bool factorize_full(const Key& key, const NonlinearTangent& tangent, IntegrationStats& stats) {
    const bool has_tangent = !tangent.d_q.empty() || !tangent.d_qdot.empty();
    ++stats.factorizations;
    update_active = false;
    refresh = false;
    drift_c = drift_k = 0;
    inverse_times_c1_ready = false;
    if (dense) {
      Matrix j = key.cm * m + key.cc * c0 + key.ck * k0;
      if (key.c != 0) j += (key.cc * key.c) * c1;
      if (key.k != 0) j += (key.ck * key.k) * k1;
      for (const auto& e : tangent.d_q) j(e.row(), e.col()) -= key.ck * e.value();
      for (const auto& e : tangent.d_qdot) j(e.row(), e.col()) -= key.cc * e.value();
      lu.compute(j);
      if (!(lu.rcond() > 1e-14)) return false;
      // Small dense systems: one matrix-vector product per solve beats two triangular solves
      // (J is dominated by M/(βh²) and well conditioned; rcond was checked above).
      inverse = lu.inverse();
    } else {
      SparseMatrix j = pattern;
      j += key.cm * sys.mass() + key.cc * sys.damping() + key.ck * sys.stiffness();
      if (key.c != 0) j += (key.cc * key.c) * sys.varying_damping();
      if (key.k != 0) j += (key.ck * key.k) * sys.varying_stiffness();
      for (const auto& e : tangent.d_q) j.coeffRef(e.row(), e.col()) -= key.ck * e.value();
      for (const auto& e : tangent.d_qdot) j.coeffRef(e.row(), e.col()) -= key.cc * e.value();
      if (!analyzed) {
        slu.analyzePattern(j);
        analyzed = true;
      }
      slu.factorize(j);
      if (slu.info() != Eigen::Success) return false;
    }
    factored = true;
    last_key = key;
    last_had_tangent = has_tangent;
    return true;
  }

  /// out = J⁻¹ rhs for the J of the last `factorize`. Returns false if J is singular.
  ///
  /// While the speed changes, J = B + D with B factorised at an earlier speed and
  /// D = drift_c C₁ + drift_k K₁ small against B (which M/(βh²) dominates): then
  /// J⁻¹ = Σ (−B⁻¹D)ᵏ B⁻¹, summed to rounding, costs a few products where a new factorisation
  /// of a spin-down's every step cost n³. A series that needs many terms asks for a new
  /// factorisation at the next step; one that converges slowly is replaced by it now.
  bool solve(const Vector& rhs, Vector& out) {
    solve_factorised(rhs, out);
    if (drift_c == 0 && drift_k == 0) return true;
    // Dense, only Ω moved (a prescribed spin-down: Ω̇ constant) and no contact update: B⁻¹G is
    // formed once per factorisation, and a term costs one product instead of two.
    const bool premultiplied = dense && !update_active && drift_k == 0;
    if (premultiplied && !inverse_times_c1_ready) {
      inverse_times_c1.noalias() = inverse * c1;
      inverse_times_c1_ready = true;
    }
    neumann_term = out;
    double previous = max_abs(neumann_term);
    for (int terms = 1;; ++terms) {
      if (premultiplied) {
        neumann_product.noalias() = inverse_times_c1 * neumann_term;
        neumann_term = -drift_c * neumann_product;
        out += neumann_term;
      } else {
        if (dense) {
          neumann_product.noalias() = drift_c * (c1 * neumann_term);
          if (drift_k != 0) neumann_product.noalias() += drift_k * (k1 * neumann_term);
        } else {
          neumann_product = drift_c * (sys.varying_damping() * neumann_term);
          if (drift_k != 0) neumann_product += drift_k * (sys.varying_stiffness() * neumann_term);
        }
        solve_factorised(neumann_product, neumann_term);
        out -= neumann_term;
        neumann_term = -neumann_term;
      }
      const double size = max_abs(neumann_term);
      if (size <= kSeriesTolerance * max_abs(out)) {
        if (terms > kSeriesTermsBeforeRefresh) refresh = true;
        return true;
      }
      if (size > kSeriesMaxContraction * previous || terms == kSeriesMaxTerms) break;
      previous = size;
    }
    if (!factorize(pending.key, *pending.tangent, *pending.stats, false)) return false;
    solve_factorised(rhs, out);
    return true;
  }

  /// out = B⁻¹ rhs for the factorised matrix B (with the low-rank update, if active).
  void solve_factorised(const Vector& rhs, Vector& out) {
    if (dense)
      out.noalias() = inverse * rhs;
    else
      out = slu.solve(rhs);
    if (!update_active) return;
    // Gathered first: a product of a picked view allocates.
    picked = all_touched ? out(low_rank_dofs) : out(touched_dofs);
    gathered.noalias() = update * picked;
    correction = small_lu.solve(gathered);
    out.noalias() -= (all_touched ? inverse_columns : touched_columns) * correction;
  }

  const SecondOrderSystem& sys;
  Index n;
  bool dense;
  Matrix m, c0, c1, k0, k1, inverse;
  // C₀ + c C₁ and K₀ + k K₁ for the last scales (c, k): one product each per residual. Mutable:
  // a cache of the matrices above, private to this integrator.
  mutable Matrix c_total, k_total;
  mutable double combined_c = std::numeric_limits<double>::quiet_NaN(), combined_k = 0;
  SparseMatrix pattern;
  Eigen::PartialPivLU<Matrix> lu, mass_lu;
  std::vector<Index> massive;  // the DOFs with mass, over which mass_lu / mass_slu factorise M
  Vector mass_scale;           // 1/√M_ii of each of them
  // Low-rank path: P, the position of each DOF in P (−1 outside), A_{:,P}, A_PP,
  // T and the LU of S; update_active while the last factorisation is A plus the update.
  std::vector<Index> low_rank_dofs, local_of;
  bool low_rank = false, update_active = false;
  Matrix inverse_columns, inverse_block, update;
  // The part Q of P the last update touched: positions in P, each one's position in Q (−1
  // outside, kept so between updates), its DOFs, A_{:,Q}; all_touched: Q is P, in P's order.
  std::vector<Index> touched, touched_of, touched_dofs;
  Matrix touched_columns;
  bool all_touched = true;
  Eigen::PartialPivLU<Matrix> small_lu;
  Vector picked, gathered, correction;
  Eigen::SparseLU<SparseMatrix> slu, mass_slu;
  bool analyzed = false, factored = false, last_had_tangent = false;
  Key last_key{};
  // The speed correction of `solve`: J − B = drift_c C₁ + drift_k K₁; refresh asks for a new
  // factorisation at the next `factorize`; `pending` is what the last one was asked for.
  double drift_c = 0, drift_k = 0;
  bool refresh = false;
  Matrix inverse_times_c1;  // B⁻¹ C₁ (dense), formed at the first series after a factorisation
  bool inverse_times_c1_ready = false;
  Vector neumann_term, neumann_product;
  struct Request {
    Key key{};
    const NonlinearTangent* tangent = nullptr;
    IntegrationStats* stats = nullptr;
  } pending;
};

GeneralizedAlphaIntegrator::GeneralizedAlphaIntegrator(const SecondOrderSystem& system,
                                                       TimeScheme scheme, StepControl control)
    : system_(system),
      scheme_(std::move(scheme)),
      control_(control),
      impl_(std::make_unique<Impl>(system, control)) {
  if (!(control_.time_step > 0)) throw InputError({}, "", "the time step must be > 0");
}

GeneralizedAlphaIntegrator::~GeneralizedAlphaIntegrator() = default;

IntegratorState GeneralizedAlphaIntegrator::initial_state(double t0, Vector q0, Vector v0) const {
  if (q0.size() != system_.size() || v0.size() != system_.size())
    throw ModelError(fmt::format("initial state: expected q0 and v0 of {} entries, got {} and {}",
                                 system_.size(), q0.size(), v0.size()));
  IntegratorState s;
  s.time = t0;
  Vector f(system_.size()), g = Vector::Zero(system_.size());
  system_.add_nonlinear_force(t0, q0, v0, g, nullptr);
  if (CoupledState* coupled = system_.coupled_state())
    coupled->settle(t0, q0, v0, Vector::Zero(system_.size()), g);
  system_.external_force(t0, f);
  f += g;
  f -= impl_->internal(system_.damping_scale(t0), system_.stiffness_scale(t0), q0, v0);
  s.a = impl_->solve_mass(f);
  s.q = std::move(q0);
  s.v = std::move(v0);
  return s;
}

IntegrationReport GeneralizedAlphaIntegrator::integrate(
    IntegratorState& state, double t_end,
    const std::function<bool(const IntegratorState&)>& observer) {
  if (state.q.size() != system_.size() || state.v.size() != system_.size() ||
      state.a.size() != system_.size())
    throw ModelError(fmt::format("integrate: the state has {}, {} and {} entries; the system {}",
                                 state.q.size(), state.v.size(), state.a.size(), system_.size()));
  IntegrationReport report;
  IntegrationStats& stats = report.stats;
  Impl& im = *impl_;
  const double am = scheme_.alpha_m, af = scheme_.alpha_f, beta = scheme_.beta,
               gamma = scheme_.gamma;
  const Index n = system_.size();
  CoupledState* const coupled = system_.coupled_state();
  // A coupled state makes every step iterate: the scales and forces follow it.
  const bool nonlinear = system_.nonlinear() || coupled != nullptr;
  // A linear system under Newmark (α_m = α_f = 0) is stepped for a₁ directly; its residual has
  // no α-terms, so M a₀ and h₀ are then neither read nor kept up to date.
  const bool acceleration_form = !nonlinear && am == 0 && af == 0;

  std::vector<double> breaks = system_.breakpoints();
  std::sort(breaks.begin(), breaks.end());

  // Quantities carried from step to step: M a₀ and h₀ = C v₀ + K q₀ − f₀ − g₀ (the α-terms).
  Vector f(n), g(n), ma0, h0;
  auto restart = [&](IntegratorState& s) {
    g.setZero();
    system_.add_nonlinear_force(s.time, s.q, s.v, g, nullptr);
    if (coupled) coupled->settle(s.time, s.q, s.v, s.a, g);
    f.setZero();
    system_.external_force(s.time, f);
    h0 = im.internal(system_.damping_scale(s.time), system_.stiffness_scale(s.time), s.q, s.v) - f -
         g;
    s.a = im.solve_mass(-h0);
    ma0 = -h0;
  };
  restart(state);

  double h = std::min(control_.time_step, control_.max_step);
  double peak = max_abs(state.q);
  NonlinearTangent tangent;
  CouplingBorder border;
  Vector q1(n), v1(n), a1(n), r(n), internal(n), ma1(n), dq(n), border_column(n), border_solved(n);
  Matrix border_z;
  int halvings = 0, error_rejections = 0;
  std::string recoverable;  // why the force could not be evaluated at a trial state

  while (state.time < t_end * (1 - 1e-14)) {
    const double t0 = state.time;
    // Land on breakpoints and on t_end exactly.
    // (Binary searches: a load sampled at every step has as many breakpoints as steps.)
    double target = t_end;
    bool at_break = false;
    const auto next = std::upper_bound(breaks.begin(), breaks.end(), t0 * (1 + 1e-14) + 1e-300);
    if (next != breaks.end() && *next < target) {
      target = *next;
      at_break = true;
    }
    // A breakpoint on t_end itself (a spin-down ending with the run) still needs left limits.
    if (!at_break) {
      const double tol = 1e-12 * std::max(1.0, std::abs(target));
      const auto near = std::lower_bound(breaks.begin(), breaks.end(), target - tol);
      at_break = near != breaks.end() && *near <= target + tol;
    }
    double step = std::min(h, target - t0);
    const bool lands = step >= target - t0 - 1e-12 * std::max(1.0, std::abs(target));
    if (lands) step = target - t0;
    const double t1 = lands ? target : t0 + step;

    // A step that ends on a breakpoint takes the left limits there (the forcing before the jump;
    // the new values enter through the restart after it). The loads and profiles are right-sided,
    // so they are read a hair before t₁.
    const double te = lands && at_break ? t1 - 1e-12 * std::max(1.0, std::abs(t1)) : t1;
    if (coupled) coupled->predict(t0, t1);
    double cs = system_.damping_scale(te), ks = system_.stiffness_scale(te);
    // The iteration matrix keeps the scales of the step's start: a coupled state moves them by
    // a little within the step, and Newton converges on the residual, which has them exact.
    const double jacobian_c = cs, jacobian_k = ks;
    f.setZero();
    system_.external_force(te, f);
    const double cm = (1 - am) / (beta * step * step), cc = (1 - af) * gamma / (beta * step),
                 ck = 1 - af;
    bool converged = false;
    recoverable.clear();
    if (acceleration_form) {
      // (M + γh C + βh² K) a₁ = f₁ − C ṽ − K q̃ with Newmark's predictors q̃, ṽ: βh² J a₁, so
      // βh² a₁ = J⁻¹ r. Three products a step (C ṽ, K q̃, J⁻¹ r); Newmark needs no M a₁.
      q1 = state.q + step * state.v + ((0.5 - beta) * step * step) * state.a;
      v1 = state.v + ((1 - gamma) * step) * state.a;
      im.internal(cs, ks, q1, v1, internal);
      r = f - internal;
      if (im.factorize({cm, cc, ck, jacobian_c, jacobian_k}, tangent, stats) && im.solve(r, dq)) {
        ++stats.newton_iterations;
        q1 += dq;
        v1 += (gamma / (beta * step)) * dq;
        a1 = (1.0 / (beta * step * step)) * dq;
        converged = all_finite(q1);
      }
    } else {
      // Predictor: constant acceleration; Newton's iterations below correct it.
      q1 = state.q + step * state.v + (0.5 * step * step) * state.a;
      v1 = state.v + step * state.a;
      a1 = state.a;
    }
    for (int it = 0; !acceleration_form && it <= control_.max_newton_iterations; ++it) {
      g.setZero();
      tangent.clear();
      double coupled_change = 0;
      if (nonlinear) {
        try {
          system_.add_nonlinear_force(te, q1, v1, g, &tangent);
        } catch (const RecoverableError& e) {  // a shorter step may avoid it
          recoverable = e.what();
          break;
        }
      }
      if (coupled) {
        border.clear();
        coupled_change = coupled->update(t0, t1, q1, v1, a1, g, &tangent, &border);
        cs = system_.damping_scale(te);
        ks = system_.stiffness_scale(te);
        f.setZero();
        system_.external_force(te, f);
      }
      im.internal(cs, ks, q1, v1, internal);
      internal -= f;
      internal -= g;
      if (it == 0)
        ma1 = ma0;  // the predictor keeps a₁ = a₀
      else
        im.mass_times(a1, ma1);
      r = (1 - am) * ma1 + am * ma0 + (1 - af) * internal + af * h0;
      if (!all_finite(r)) break;
      if (it > 0) {
        // A nonlinear step has converged when the residual is small against the forces in play.
        const double scale =
            std::max({max_abs(f), max_abs(g), max_abs(ma1), max_abs(internal + f + g), 1e-300});
        // The residual has the coupled state's latest values; only the forces g lag one
        // iteration behind them, by a change that must have become small.
        if (max_abs(r) <= control_.newton_tolerance * scale &&
            coupled_change <= kCoupledStateTolerance) {
          converged = true;
          break;
        }
      }
      if (it == control_.max_newton_iterations) break;
      if (!im.factorize({cm, cc, ck, jacobian_c, jacobian_k}, tangent, stats)) break;
      if (!im.solve(r, dq)) break;
      if (border.count > 0) {
        // (J + U Cᵀ)⁻¹ r = x − Z (I + CᵀZ)⁻¹ Cᵀx, x = J⁻¹ r, Z = J⁻¹ U, U = (1 − α_f) [s_k].
        const auto k = static_cast<Index>(border.count);
        const auto dot = [&](const CouplingBorder::Term& t, const auto& x) {
          double sum = 0;
          for (const auto& [i, c] : t.c_q) sum += c * x[i];
          for (const auto& [i, c] : t.c_v) sum += gamma / (beta * step) * c * x[i];
          for (const auto& [i, c] : t.c_a) sum += c / (beta * step * step) * x[i];
          return sum;
        };
        border_z.resize(n, k);
        bool solved = true;
        for (Index c = 0; c < k && solved; ++c) {
          border_column = ck * border.terms[static_cast<std::size_t>(c)].s;
          solved = im.solve(border_column, border_solved);
          border_z.col(c) = border_solved;
        }
        if (!solved) break;
        Matrix capacitance = Matrix::Identity(k, k);
        Vector projected(k);
        for (Index row = 0; row < k; ++row) {
          const CouplingBorder::Term& t = border.terms[static_cast<std::size_t>(row)];
          for (Index c = 0; c < k; ++c) capacitance(row, c) += dot(t, border_z.col(c));
          projected[row] = dot(t, dq);
        }
        const Eigen::PartialPivLU<Matrix> small(capacitance);
        if (std::abs(small.determinant()) > 1e-12) dq -= border_z * small.solve(projected);
      }
      dq = -dq;
      ++stats.newton_iterations;
      q1 += dq;
      v1 += (gamma / (beta * step)) * dq;
      a1 += (1.0 / (beta * step * step)) * dq;
      if (!all_finite(q1)) break;
      if (!nonlinear) {
        // A linear residual is zeroed by one exact Newton step. The α-terms of the next step
        // follow from r = 0 with one product: (1−α_f) h₁ = −[(1−α_m) M a₁ + α_m M a₀ + α_f h₀].
        im.mass_times(a1, ma1);
        internal = -((1 - am) * ma1 + am * ma0 + af * h0) / (1 - af);
        converged = true;
        break;
      }
    }

    bool accept = converged;
    std::string why;
    if (!converged) why = recoverable.empty() ? "Newton iteration did not converge" : recoverable;
    if (accept && control_.adaptive) {
      // Local truncation error of the Newmark family (Zienkiewicz & Xie 1991).
      const double err = max_abs((step * step * std::abs(beta - 1.0 / 6.0)) * (a1 - state.a)) /
                         (control_.relative_tolerance * std::max(peak, max_abs(q1)) +
                          control_.absolute_tolerance + 1e-300);
      if (err > 1.0) {
        accept = false;
        why = "local error above tolerance";
      }
      const double factor = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -1.0 / 3.0), 0.3, 2.0);
      h = std::clamp(step * factor, control_.min_step, control_.max_step);
    }
    if (!accept) {
      ++stats.rejected_steps;
      if (converged && ++error_rejections > 60) {
        report.status = IntegrationReport::Status::Failed;
        report.message = fmt::format(
            "the local error stays above the tolerance at t = {:.9g} s with the step at {:.3g} s "
            "(min_step {:.3g} s)",
            t0, step, control_.min_step);
        return report;
      }
      if (!converged) {
        h = step * 0.5;
        if (++halvings > control_.max_step_halvings || h < control_.min_step) {
          report.status = IntegrationReport::Status::Failed;
          report.message =
              fmt::format("{} at t = {:.9g} s even with the step cut to {:.3g} s", why, t0, step);
          return report;
        }
      }
      continue;
    }
    halvings = 0;
    error_rejections = 0;
    // Accept: the converged residual gives the α-terms of the next step.
    // Swapped, not copied: the trial vectors are all overwritten before they are read again.
    state.time = t1;
    state.q.swap(q1);
    state.v.swap(v1);
    state.a.swap(a1);
    ma0.swap(ma1);
    h0.swap(internal);
    peak = std::max(peak, max_abs(state.q));
    ++stats.steps;
    if (coupled) coupled->accept(t1);
    if (!control_.adaptive) h = std::min(control_.time_step, control_.max_step);
    if (lands && target < t_end) restart(state);  // f or the coefficients jump here
    if (!observer(state)) {
      report.status = IntegrationReport::Status::Stopped;
      report.message = fmt::format("stopped at t = {:.9g} s", state.time);
      return report;
    }
  }
  return report;
}

}  // namespace rubdyn
