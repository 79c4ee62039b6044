#include "rubdyn/study/stability_map.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "rubdyn/core/error.hpp"
#include "rubdyn/study/case_runner.hpp"
#include "rubdyn/study/run.hpp"

namespace rubdyn {
namespace {

// The steady rub of `study` and its stability: from `guess` if given, else by continuation in
// the unbalance, else from the study's own transient once it has settled.
StabilityPoint solve(const Study& study, const Vector* guess) {
  StabilityPoint p;
  const double t_end = study.transient.duration;
  p.speed = study.speed.speed(0);
  if (study.free_spin) {
    p.message = "the speed is free: a steady rub needs a constant, prescribed speed";
    return p;
  }
  // The steady rub is solved in the reference spool's frame: its loads must turn with it.
  const RotorModel& model = *study.model;
  const auto ratio_of = [&](Index node) {
    const int spool = model.node_spools().at(static_cast<std::size_t>(node));
    return spool == kNoSpool ? 0.0 : model.spools()[static_cast<std::size_t>(spool)].speed_ratio;
  };
  for (const Unbalance& u : study.loads.unbalances)
    if (ratio_of(u.node) != 1.0) {
      p.message = fmt::format(
          "the unbalance at node {} turns at {:g} times the reference speed: the steady rub is "
          "solved in the reference spool's frame, with its loads on spools at speed ratio 1",
          model.nodes()[static_cast<std::size_t>(u.node)].id, ratio_of(u.node));
      return p;
    }
  for (const InteractionSpec& e : study.interactions)
    if (const double r = ratio_of(model.node_index(e.node)); r != 1.0) {
      p.message = fmt::format(
          "interaction \"{}\" at node {} turns at {:g} times the reference speed: the steady rub "
          "is solved in the reference spool's frame, with its loads on spools at speed ratio 1",
          e.name, e.node, r);
      return p;
    }
  if (!study.held_spools.empty()) {
    p.message =
        "a spool is held at a speed of its own: the steady rub is solved with every spool at its "
        "speed ratio of the reference";
    return p;
  }
  if (study.speed.speed(t_end) != p.speed || study.speed.acceleration(0) != 0) {
    p.message = "the speed is not constant: a steady rub needs a constant speed";
    return p;
  }
  const StudySystem built = build(study);
  std::string why;
  auto attempt = [&](const Vector* g) {
    try {
      p.result = rub_stability(*built.linear, study.loads, built.interactions, p.speed, g);
      p.solved = true;
    } catch (const ModelError& e) {  // no steady rub from here
      why = e.what();
    } catch (const SolverError& e) {  // the eigenvalue solve failed
      why = e.what();
    }
    return p.solved;
  };
  if (guess != nullptr && attempt(guess)) return p;
  if (attempt(nullptr)) return p;
  TransientResult t;
  try {
    t = run(built, study.transient);
  } catch (const std::exception& e) {
    p.message = why + fmt::format("; its transient failed ({})", e.what());
    return p;
  }
  if (t.status == TransientResult::Status::Completed) {
    const Vector settled = to_rotor_frame(t.final_state.q, study.speed.angle(t.final_state.time));
    if (attempt(&settled)) return p;
  } else {
    why += fmt::format("; its transient did not complete ({})", t.message);
  }
  p.message = why;
  return p;
}

double midpoint(double a, double b) { return a > 0 && b > 0 ? std::sqrt(a * b) : 0.5 * (a + b); }

}  // namespace

StabilityMap stability_map(const SweepDefinition& sweep, const CaseStudy& study_of,
                           const std::function<void(std::size_t, std::size_t)>& progress,
                           int threads) {
  check_cases(sweep);
  if (sweep.design == SweepDefinition::Design::MonteCarlo)
    throw InputError({sweep.path, 0, 0}, "",
                     "a stability map needs a grid or zipped values, not Monte Carlo draws");
  // Zipped values of several parameters would make every case a curve of its own.
  if (sweep.design == SweepDefinition::Design::Zip && sweep.parameters.size() > 1)
    throw InputError(sweep.parameters[1].where, "",
                     "a stability map of several parameters needs combine = \"grid\": the first "
                     "parameter is the axis, the others pick the curves");
  const std::vector<Study> studies = case_studies(sweep, study_of);  // all checked first
  StabilityMap map;
  if (!studies.empty()) map.units = studies.front().model->units();
  std::map<std::vector<double>, std::size_t> curve_of;
  for (std::size_t c = 0; c < sweep.cases.size(); ++c) {
    StabilityPoint p;
    p.case_id = c;
    p.values = sweep.cases[c];
    map.points.push_back(p);
    const std::vector<double> rest(p.values.begin() + 1, p.values.end());
    auto [it, added] = curve_of.emplace(rest, map.curves.size());
    if (added) {
      map.curves.emplace_back();
      map.curves.back().values = rest;
    }
    map.curves[it->second].points.push_back(c);
  }
  // Curves are independent (each continues from its own points), so they run on threads; the
  // map is the same for any thread count.
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto point_done = [&] {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(progress_mutex);
    progress(++done, map.points.size());
  };
  run_cases(map.curves.size(), threads, [&](std::size_t k, const std::function<bool()>&) {
    StabilityCurve& curve = map.curves[k];
    std::sort(curve.points.begin(), curve.points.end(), [&](std::size_t a, std::size_t b) {
      return map.points[a].values.front() < map.points[b].values.front();
    });
    std::optional<Vector> last;
    std::optional<std::size_t> previous;  // the last solved point
    for (std::size_t index : curve.points) {
      StabilityPoint& p = map.points[index];
      const StabilityPoint s = solve(studies[index], last ? &*last : nullptr);
      p.solved = s.solved;
      p.message = s.message;
      p.speed = s.speed;
      p.result = s.result;
      point_done();
      if (!p.solved) continue;
      last = p.result.steady;
      if (!curve.onset && !curve.unstable_from_start) {
        if (!previous && index == curve.points.front() && !p.result.stable())
          curve.unstable_from_start = true;
        if (previous && map.points[*previous].result.stable() && !p.result.stable()) {
          // Bisection between the stable and the unstable grid point, continued from the stable.
          double lo = map.points[*previous].values.front(), hi = p.values.front();
          curve.bracket_low = lo;
          curve.bracket_high = hi;
          Vector from = map.points[*previous].result.steady;
          for (int i = 0; i < 12; ++i) {
            std::vector<double> row = p.values;
            row.front() = midpoint(lo, hi);
            const StabilityPoint m = solve(study_of(row), &from);
            if (!m.solved) {
              curve.note =
                  fmt::format("bisection stopped after {} of 12 halvings: no steady rub at {} ({})",
                              i, row.front(), m.message);
              break;
            }
            if (m.result.stable()) {
              lo = row.front();
              from = m.result.steady;
            } else {
              hi = row.front();
            }
          }
          curve.onset = midpoint(lo, hi);
          curve.refined_low = lo;
          curve.refined_high = hi;
        }
      }
      previous = index;
    }
    return true;
  });
  return map;
}

}  // namespace rubdyn
