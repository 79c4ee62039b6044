#include "rubdyn/analysis/campbell.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

// Extra candidate modes solved at each speed, so that a branch that drops below a neighbour in
// frequency order is still found (one crossing pair at the top of the list).
constexpr Index kTrackingMargin = 2;
// Critical speeds are solved to this relative precision in speed (1e-9 of 3000 rpm is 3 µrpm).
constexpr double kCriticalSpeedTolerance = 1e-9;
// A step whose branch continues with a MAC below this did not follow one mode (a jump to an
// unrelated mode, such as a spurious mode of a massless DOF): a crossing there is not a critical
// speed of the branch, and is not reported.
constexpr double kCriticalMinimumMac = 0.1;

// The elastic modes that can be trusted: rigid-body modes have no frequency to track or to cross
// an excitation, and spurious ones (nearly massless DOFs) would be jumped to and give false
// critical speeds.
void drop_rigid_body(ModalResult& r) {
  std::erase_if(r.modes, [](const Mode& m) { return m.rigid_body || m.spurious; });
}

// Greedy assignment by descending MAC: each branch takes the best unclaimed candidate.
std::vector<std::pair<Index, double>> match(const std::vector<Mode>& previous,
                                            const std::vector<Mode>& candidates) {
  struct Pair {
    double mac;
    Index branch, candidate;
  };
  std::vector<Pair> pairs;
  for (std::size_t b = 0; b < previous.size(); ++b)
    for (std::size_t c = 0; c < candidates.size(); ++c)
      pairs.push_back({modal_assurance(previous[b].shape, candidates[c].shape),
                       static_cast<Index>(b), static_cast<Index>(c)});
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.mac > b.mac; });
  std::vector<std::pair<Index, double>> assigned(previous.size(), {-1, 0.0});
  std::vector<bool> taken(candidates.size(), false);
  for (const Pair& p : pairs) {
    if (assigned[p.branch].first >= 0 || taken[p.candidate]) continue;
    assigned[p.branch] = {p.candidate, p.mac};
    taken[p.candidate] = true;
  }
  return assigned;
}

Mode without_shape(Mode m) {
  m.shape.resize(0);
  return m;
}

// The mode at speed Ω continuing `from`: Newton on that eigenpair, or, if that fails, the
// candidate of a full solve that best matches its shape.
Mode follow(const ModalSolver& solver, double speed, Index count, const Mode& from) {
  if (auto m = solver.follow(from, speed)) return std::move(*m);
  ModalResult r = solver.solve(speed, count);
  drop_rigid_body(r);
  Index best = 0;
  double best_mac = -1;
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const double mac = modal_assurance(from.shape, r.modes[i].shape);
    if (mac > best_mac) {
      best_mac = mac;
      best = static_cast<Index>(i);
    }
  }
  return std::move(r.modes[static_cast<std::size_t>(best)]);
}

// Illinois (modified regula falsi) on h(Ω) = ωd(Ω) − sΩ, bracketed by [a, b]; s is the
// excitation line's slope n |r|.
CriticalSpeed refine(const ModalSolver& solver, Index count, const Mode& start, double slope,
                     double a, double ha, double b, double hb) {
  CriticalSpeed c;
  c.refined = true;
  int side = 0;
  double s = a;
  Mode at = start;
  for (int it = 0; it < 40; ++it) {
    s = (a * hb - b * ha) / (hb - ha);
    at = follow(solver, s, count, at);
    const double hs = at.damped_frequency - slope * s;
    if (std::abs(hs) <= kCriticalSpeedTolerance * std::max(1.0, slope * s) ||
        std::abs(b - a) <= kCriticalSpeedTolerance * std::max(1.0, std::abs(s)))
      break;
    if ((hs > 0) == (ha > 0)) {
      a = s;
      ha = hs;
      if (side == -1) hb /= 2;
      side = -1;
    } else {
      b = s;
      hb = hs;
      if (side == 1) ha /= 2;
      side = 1;
    }
  }
  c.speed = s;
  c.damping_ratio = at.damping_ratio;
  c.whirl = at.whirl;  // the mode at the crossing, not the branch's majority
  c.kind = at.kind;
  return c;
}

// One line per harmonic and distinct speed ratio: spools turning alike excite alike, and the
// first of them names the line. A spool as fast the other way excites the same frequencies but
// the other whirl, so it keeps a line (on the same place) whose crossings are its own.
std::vector<ExcitationLine> excitation_lines(const std::vector<Spool>& spools,
                                             const std::vector<double>& harmonics) {
  std::vector<ExcitationLine> lines;
  for (double n : harmonics)
    for (std::size_t s = 0; s < spools.size(); ++s) {
      const double slope = n * std::abs(spools[s].speed_ratio);
      const bool seen = std::any_of(lines.begin(), lines.end(), [&](const ExcitationLine& l) {
        return l.harmonic * spools[static_cast<std::size_t>(l.spool)].speed_ratio ==
               n * spools[s].speed_ratio;
      });
      if (!seen) lines.push_back({n, static_cast<int>(s), slope});
    }
  return lines;
}

// The whirl as seen from a spool: a counter-rotating spool's forward is the reference's backward.
Whirl relative_whirl(Whirl whirl, double speed_ratio) {
  if (speed_ratio > 0) return whirl;
  return whirl == Whirl::Forward    ? Whirl::Backward
         : whirl == Whirl::Backward ? Whirl::Forward
                                    : whirl;
}

}  // namespace

CampbellResult campbell_diagram(const ModalSolver& solver, const CampbellOptions& options) {
  if (options.speeds.empty()) throw InputError({}, "speeds", "a Campbell diagram needs speeds");
  if (!std::is_sorted(options.speeds.begin(), options.speeds.end()))
    throw InputError({}, "speeds", "speeds must be ascending");
  CampbellResult result;
  result.speeds = options.speeds;
  result.harmonics = options.harmonics;
  result.spools = solver.system().spools;
  if (result.spools.empty()) result.spools.push_back({"rotor", 1.0, {}});
  result.lines = excitation_lines(result.spools, options.harmonics);
  // Candidates beyond the branches leave room for a crossing pair at the top of the list.
  Index candidates = options.modes + kTrackingMargin;

  std::vector<Mode> previous;  // each branch's mode (with shape) at the previous speed
  for (std::size_t k = 0; k < options.speeds.size(); ++k) {
    const double speed = options.speeds[k];
    ModalResult r = solver.solve(speed, candidates);
    drop_rigid_body(r);
    if (k == 0) {
      // The first `modes`, and the partner of the last one if it is half of a repeated pair
      // (an isotropic rotor at rest): which half the solver lists first is round-off, so a cut
      // there would track either whirl by chance.
      std::size_t keep = std::min(r.modes.size(), static_cast<std::size_t>(options.modes));
      while (keep > 0 && keep < r.modes.size() &&
             std::abs(r.modes[keep].natural_frequency - r.modes[keep - 1].natural_frequency) <=
                 1e-6 * r.modes[keep - 1].natural_frequency)
        ++keep;
      r.modes.resize(keep);
      candidates = static_cast<Index>(keep) + kTrackingMargin;
      for (std::size_t i = 0; i < r.modes.size(); ++i) {
        CampbellBranch b;
        b.id = static_cast<Index>(i);
        b.points.push_back(without_shape(r.modes[i]));
        b.tracking_mac.push_back(1.0);
        previous.push_back(r.modes[i]);
        result.branches.push_back(std::move(b));
      }
      continue;
    }
    if (r.modes.size() < previous.size())
      throw SolverError(fmt::format(
          "Campbell tracking lost modes at {:.6g} rad/s: {} solved for {} branches; ask for fewer "
          "modes",
          speed, r.modes.size(), previous.size()));
    const auto assigned = match(previous, r.modes);
    for (std::size_t b = 0; b < assigned.size(); ++b) {
      CampbellBranch& branch = result.branches[b];
      const Mode& now = r.modes[static_cast<std::size_t>(assigned[b].first)];
      const Mode& before = branch.points.back();
      // From a repeated pair (an isotropic rotor at rest) any combination is a valid shape, so a
      // low MAC there says nothing about the tracking; it is not counted.
      if (before.whirl != Whirl::Undetermined)
        result.min_tracking_mac = std::min(result.min_tracking_mac, assigned[b].second);
      const bool tracked =
          before.whirl == Whirl::Undetermined || assigned[b].second >= kCriticalMinimumMac;
      if (!tracked) ++result.untracked_steps;
      for (const ExcitationLine& line : result.lines) {
        if (before.damped_frequency <= 0 || now.damped_frequency <= 0 || !tracked) continue;
        const double n = line.slope;
        const double s0 = options.speeds[k - 1];
        const double h0 = before.damped_frequency - n * s0;
        const double h1 = now.damped_frequency - n * speed;
        // Half-open intervals (h0 ≠ 0, h1 may be 0) count each crossing once.
        const bool crossed = h0 != 0 && (h1 == 0 || (h0 > 0) != (h1 > 0));
        if (!crossed) continue;
        CriticalSpeed c;
        if (options.refine_critical_speeds && h1 != 0) {
          c = refine(solver, candidates, previous[b], n, s0, h0, speed, h1);
        } else {
          c.speed = s0 + (speed - s0) * h0 / (h0 - h1);
          c.damping_ratio = now.damping_ratio;
          c.whirl = now.whirl;
          c.kind = now.kind;
        }
        c.harmonic = line.harmonic;
        c.spool = line.spool;
        c.branch = branch.id;
        result.critical_speeds.push_back(c);
      }
      previous[b] = now;
      branch.points.push_back(without_shape(now));
      branch.tracking_mac.push_back(assigned[b].second);
    }
  }
  for (CampbellBranch& b : result.branches) {
    std::map<Whirl, int> votes;
    for (const Mode& m : b.points)
      if (m.whirl == Whirl::Forward || m.whirl == Whirl::Backward || m.whirl == Whirl::Planar)
        ++votes[m.whirl];
    b.whirl = b.points.front().whirl == Whirl::None ? Whirl::None : Whirl::Undetermined;
    int most = 0;
    for (const auto& [w, n] : votes)
      if (n > most) {
        most = n;
        b.whirl = w;
      }
    b.kind = b.points.back().kind;
  }
  for (CriticalSpeed& c : result.critical_speeds) {  // fall back on the branch where undecided
    if (c.whirl != Whirl::Forward && c.whirl != Whirl::Backward)
      c.whirl = result.branches[static_cast<std::size_t>(c.branch)].whirl;
    c.spool_whirl =
        relative_whirl(c.whirl, result.spools[static_cast<std::size_t>(c.spool)].speed_ratio);
  }
  std::sort(result.critical_speeds.begin(), result.critical_speeds.end(),
            [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.speed < b.speed; });
  return result;
}

}  // namespace rubdyn
