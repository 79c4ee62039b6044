#include "rubdyn/analysis/unbalance_response.hpp"

#include <fmt/format.h>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {
namespace {

constexpr Complex kI{0.0, 1.0};

ComplexSparseMatrix to_complex(const SparseMatrix& m) {
  ComplexSparseMatrix c = m.cast<Complex>();
  c.makeCompressed();
  return c;
}

// One independent DOF block, with its matrices as complex ones (so that the sum below keeps one
// sparsity pattern at every speed and the LU's symbolic analysis is done once).
struct Block {
  std::vector<Index> dofs;
  ComplexSparseMatrix mass, stiffness, damping, gyroscopic;
  bool speed_tables = false;  // a support's coefficients follow the speed here
};

ComplexSparseMatrix dynamic_stiffness(const ComplexSparseMatrix& k, const ComplexSparseMatrix& m,
                                      const ComplexSparseMatrix& c, const ComplexSparseMatrix& g,
                                      double frequency, double spin) {
  // Eigen's sparse sum keeps the union of the patterns even where values cancel or a factor is
  // zero, so the pattern does not depend on ω or Ω.
  ComplexSparseMatrix a = k + Complex(-frequency * frequency, 0.0) * m +
                          Complex(0.0, frequency) * c + Complex(0.0, frequency * spin) * g;
  a.makeCompressed();
  return a;
}

// What a harmonic solve needs besides the system: at excitation frequency ω, the spin speed and
// the force (the unbalance's grows as ω² and spins at ω; a fixed-direction force does neither).
struct HarmonicLoad {
  ComplexVector pattern;                // which DOFs are loaded, and how
  std::function<double(double)> spin;   // Ω at ω
  std::function<double(double)> scale;  // F = scale(ω) · pattern
  const char* what;                     // names the analysis in errors
};

// (K − ω² M + iω (C + Ω G)) Q = F at each ω, by sparse complex LU on the DOF blocks that carry a
// force (the others stay at rest); ω = 0 (or a zero force) gives Q = 0 only when scale(0) = 0.
std::vector<ComplexVector> solve_harmonic(const LinearRotorSystem& system,
                                          const HarmonicLoad& given,
                                          const std::vector<double>& frequencies) {
  const Index n = system.size();
  // A force on a rigid link's dependent DOF acts through the link: Pᵀ F.
  HarmonicLoad load = given;
  if (system.constraint_map.size() > 0)
    load.pattern = system.constraint_map.transpose().cast<Complex>() * given.pattern;
  std::vector<std::vector<Index>> block_dofs = system.blocks;
  if (block_dofs.empty()) {  // a system built by hand: one block of everything
    block_dofs.emplace_back(static_cast<std::size_t>(n));
    for (Index i = 0; i < n; ++i) block_dofs.back()[static_cast<std::size_t>(i)] = i;
  }
  std::vector<Block> blocks;
  for (const auto& dofs : block_dofs) {
    bool loaded = false;
    for (Index d : dofs) loaded = loaded || load.pattern[d] != Complex(0.0);
    if (!loaded) continue;
    blocks.push_back({dofs, to_complex(extract_block(system.mass, dofs)),
                      to_complex(extract_block(system.stiffness, dofs)),
                      to_complex(extract_block(system.damping, dofs)),
                      to_complex(extract_block(system.gyroscopic, dofs))});
    for (const auto& support : system.speed_dependent_supports)
      for (Index d : support.dofs)
        blocks.back().speed_tables =
            blocks.back().speed_tables || std::find(dofs.begin(), dofs.end(), d) != dofs.end();
  }
  std::vector<ComplexVector> out(frequencies.size(), ComplexVector::Zero(n));
  for (const Block& b : blocks) {
    Eigen::SparseLU<ComplexSparseMatrix, Eigen::COLAMDOrdering<int>> lu;
    bool analysed = false;
    const auto m = static_cast<Index>(b.dofs.size());
    for (std::size_t k = 0; k < frequencies.size(); ++k) {
      const double w = frequencies[k];
      const double scale = load.scale(w);
      if (scale == 0.0) continue;  // no force: the rotor is at rest
      const double spin = load.spin(w);
      // Speed tables: K and C at this spin speed; their pattern may change with it.
      const ComplexSparseMatrix a =
          b.speed_tables ? dynamic_stiffness(
                               to_complex(extract_block(system.stiffness_at(spin), b.dofs)), b.mass,
                               to_complex(extract_block(system.damping_at(spin), b.dofs)),
                               b.gyroscopic, w, spin)
                         : dynamic_stiffness(b.stiffness, b.mass, b.damping, b.gyroscopic, w, spin);
      if (!analysed || b.speed_tables) {
        lu.analyzePattern(a);
        analysed = true;
      }
      for (Index j = 0; j < a.nonZeros(); ++j)
        if (!std::isfinite(a.valuePtr()[j].real()) || !std::isfinite(a.valuePtr()[j].imag()))
          throw ModelError(fmt::format(
              "{}: the dynamic stiffness at {:.6g} rad/s holds non-finite numbers (inf or NaN): "
              "the frequency or an input is too large for double precision",
              load.what, w));
      lu.factorize(a);
      if (lu.info() != Eigen::Success)
        throw SolverError(fmt::format(
            "{}: the dynamic stiffness K - w^2 M + iw(C + W G) is singular at {:.6g} rad/s "
            "({:.6g} rpm), an undamped resonance; add damping or avoid that frequency",
            load.what, w, rad_s_to_rpm(w)));
      ComplexVector f(m);
      for (Index i = 0; i < m; ++i)
        f[i] = scale * load.pattern[b.dofs[static_cast<std::size_t>(i)]];
      const ComplexVector q = lu.solve(f);
      if (!q.allFinite())
        throw SolverError(fmt::format(
            "{}: the solve at {:.6g} rad/s gave non-finite amplitudes (undamped resonance); add "
            "damping or avoid that frequency",
            load.what, w));
      for (Index i = 0; i < m; ++i) out[k][b.dofs[static_cast<std::size_t>(i)]] = q[i];
    }
  }
  for (ComplexVector& q : out) q = system.expand(q);
  return out;
}

// The speed ratio of an unbalance's spool; an unbalance on a node that does not turn is an error.
double unbalance_speed_ratio(const LinearRotorSystem& system, const Unbalance& u) {
  if (u.node < 0 || u.node >= system.size() / kDofsPerNode)
    throw ModelError(fmt::format("unbalance at node position {}: the model has {} nodes", u.node,
                                 system.size() / kDofsPerNode));
  const double r = system.speed_ratio(u.node);
  if (r == 0.0)
    throw ModelError(fmt::format(
        "unbalance at node position {}: the node is on no spool (it does not turn)", u.node));
  return r;
}

double wrap_degrees(double deg) {
  // Into (−180, 180].
  double w = std::remainder(deg, 360.0);
  if (w <= -180.0) w += 360.0;
  return w;
}

}  // namespace

ComplexVector unbalance_force_amplitude(Index size, const std::vector<Unbalance>& unbalances,
                                        double speed) {
  ComplexVector f = ComplexVector::Zero(size);
  for (const Unbalance& u : unbalances) {
    if (u.node < 0 || global_dof(u.node, Dof::Rz) >= size)
      throw ModelError(fmt::format("unbalance at node position {}: the model has {} nodes", u.node,
                                   size / kDofsPerNode));
    // docs/theory.md §2.9 with Ω̇ = 0, ψ = Ωt: f_x = U Ω² cos θ, f_y = U Ω² sin θ, θ = Ωt + φ.
    // cos θ = Re(e^{iφ} e^{iΩt}) and sin θ = Re(−i e^{iφ} e^{iΩt}).
    const Complex e = u.amount * speed * speed * std::polar(1.0, u.phase);
    f[global_dof(u.node, Dof::Ux)] += e;
    f[global_dof(u.node, Dof::Uy)] += -kI * e;
  }
  return f;
}

ComplexSparseMatrix synchronous_dynamic_stiffness(const LinearRotorSystem& system, double speed) {
  return dynamic_stiffness(to_complex(system.stiffness_at(speed)), to_complex(system.mass),
                           to_complex(system.damping_at(speed)), to_complex(system.gyroscopic),
                           speed, speed);
}

UnbalanceResponse unbalance_response(const LinearRotorSystem& system,
                                     const std::vector<Unbalance>& unbalances,
                                     const std::vector<double>& speeds) {
  for (double s : speeds)
    if (!(s >= 0.0) || !std::isfinite(s))
      throw ModelError(fmt::format("unbalance response: speed {} rad/s is not >= 0", s));
  // The unbalances turn with their spool, at ω = r Ω: one response is one excitation frequency,
  // so they must share one spool speed (theory.md §2.12).
  const double ratio = unbalances.empty() ? 1.0 : unbalance_speed_ratio(system, unbalances.front());
  for (const Unbalance& u : unbalances)
    if (const double r = unbalance_speed_ratio(system, u); r != ratio)
      throw ModelError(fmt::format(
          "unbalance response: the unbalances at node positions {} and {} turn at {} and {} times "
          "the reference speed, two excitation frequencies: solve each spool's unbalances on "
          "their own (the responses add)",
          unbalances.front().node, u.node, ratio, r));
  if (ratio < 0)
    throw ModelError(fmt::format(
        "unbalance response: the unbalance at node position {} is on a counter-rotating spool "
        "(speed ratio {}); the frequency-domain response takes spools turning with the "
        "reference: run a transient for it, or make its spool the reference",
        unbalances.front().node, ratio));
  // The force pattern (which DOFs are loaded) is the same at every speed Ω > 0; the force grows
  // as ω² and the reference spool spins at ω / r.
  HarmonicLoad load{unbalance_force_amplitude(system.size(), unbalances, 1.0),
                    [ratio](double w) { return w / ratio; }, [](double w) { return w * w; },
                    "unbalance response"};
  UnbalanceResponse out;
  out.speeds = speeds;
  out.speed_ratio = ratio;
  std::vector<double> frequencies;
  for (double s : speeds) frequencies.push_back(ratio * s);
  out.amplitudes = solve_harmonic(system, load, frequencies);
  return out;
}

FrequencyResponse frequency_response(const LinearRotorSystem& system, double spin_speed,
                                     const std::vector<HarmonicForce>& forces,
                                     const std::vector<double>& frequencies) {
  if (!(spin_speed >= 0.0) || !std::isfinite(spin_speed))
    throw ModelError(
        fmt::format("frequency response: spin speed {} rad/s is not >= 0", spin_speed));
  for (double w : frequencies)
    if (!(w >= 0.0) || !std::isfinite(w))
      throw ModelError(fmt::format("frequency response: frequency {} rad/s is not >= 0", w));
  if (forces.empty()) throw ModelError("frequency response: give at least one force");
  ComplexVector pattern = ComplexVector::Zero(system.size());
  for (const HarmonicForce& f : forces) {
    if (f.dof < 0 || f.dof >= system.size())
      throw ModelError(fmt::format("frequency response: DOF {} is not in the model ({} DOFs)",
                                   f.dof, system.size()));
    if (!std::isfinite(f.amplitude.real()) || !std::isfinite(f.amplitude.imag()))
      throw ModelError("frequency response: a force amplitude is not finite");
    pattern[f.dof] += f.amplitude;
  }
  HarmonicLoad load{pattern, [spin_speed](double) { return spin_speed; },
                    [](double) { return 1.0; }, "frequency response"};
  FrequencyResponse out;
  out.spin_speed = spin_speed;
  out.frequencies = frequencies;
  out.amplitudes = solve_harmonic(system, load, frequencies);
  return out;
}

double phase_lag_deg(Complex amplitude, double reference_angle, Dof dof) {
  if (dof != Dof::Ux && dof != Dof::Uy)
    throw ModelError("phase_lag_deg: the direction must be ux or uy");
  if (amplitude == Complex(0.0)) return 0.0;
  // The reference's projection on the direction as a complex amplitude: e^{iφ} on x
  // (cos(Ωt + φ)) and −i e^{iφ} on y (sin(Ωt + φ)).
  const Complex ref = std::polar(1.0, reference_angle) * (dof == Dof::Ux ? Complex(1.0) : -kI);
  // lag = arg(ref) − arg(amplitude) = arg(ref · conj(amplitude)).
  const double lag = std::arg(ref * std::conj(amplitude)) * 180.0 / std::numbers::pi;
  return wrap_degrees(lag);
}

NodeOrbit node_orbit(const ComplexVector& q, Index node, double reference_angle) {
  if (node < 0 || global_dof(node, Dof::Uy) >= q.size())
    throw ModelError(fmt::format("node position {} is outside the response", node));
  NodeOrbit o;
  o.x = q[global_dof(node, Dof::Ux)];
  o.y = q[global_dof(node, Dof::Uy)];
  o.amplitude_x = std::abs(o.x);
  o.amplitude_y = std::abs(o.y);
  o.phase_lag_x_deg = phase_lag_deg(o.x, reference_angle, Dof::Ux);
  o.phase_lag_y_deg = phase_lag_deg(o.y, reference_angle, Dof::Uy);
  // Circular decomposition. With e = e^{iΩt}, x = (X e + X̄ ē)/2 and y = (Y e + Ȳ ē)/2, so the
  // orbit as a complex number z = x + iy is
  //     z(t) = (X + iY)/2 · e^{iΩt} + conj((X − iY)/2) · e^{−iΩt} = F e^{iΩt} + B̄ e^{−iΩt}:
  // a circle of radius |F| turning with the spin (counter-clockwise, forward, theory.md §1) plus
  // one of radius |B| turning against it (backward). Check: x = cos Ωt, y = sin Ωt (forward) has
  // X = 1, Y = −i, so F = 1 and B = 0. (Written with the opposite labels, F = (X − iY)/2, the
  // forward part would belong to the e^{−iΩt} convention q = Re(Q e^{−iΩt}); rubdyn uses e^{+iΩt}.)
  // |z| runs between ||F| − |B|| (when the two phasors oppose) and |F| + |B| (when they align):
  // those are the minor and major semi-axes of the ellipse.
  o.forward = 0.5 * (o.x + kI * o.y);
  o.backward = 0.5 * (o.x - kI * o.y);
  const double f = std::abs(o.forward), b = std::abs(o.backward);
  o.major_semi_axis = f + b;
  o.minor_semi_axis = std::abs(f - b);
  o.whirl_ratio = f + b > 0 ? (f - b) / (f + b) : 0.0;
  return o;
}

ResponsePeak peak_response(const UnbalanceResponse& response, Index node) {
  if (response.speeds.empty()) throw ModelError("peak_response: no speeds");
  ResponsePeak peak;
  for (std::size_t k = 0; k < response.speeds.size(); ++k) {
    const double a = node_orbit(response.amplitudes[k], node, 0.0).major_semi_axis;
    if (k == 0 || a > peak.major_semi_axis) peak = {k, response.speeds[k], a};
  }
  return peak;
}

}  // namespace rubdyn
