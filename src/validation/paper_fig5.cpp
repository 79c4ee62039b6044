#include "rubdyn/validation/paper_fig5.hpp"

#include <fmt/format.h>

#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/validation/study_runs.hpp"

namespace rubdyn::validation {

Fig5Measurement measure_fig5(const ValidationInputs& inputs) {
  Fig5Measurement m;
  for (std::size_t i = 0; i < 4; ++i) {
    const std::string stem = fmt::format("constant_{}rpm", 2000 * (i + 1));
    const Study study = read_example_study(inputs, "blade_out/" + stem + ".toml");
    const TransientResult r = simulate(study);
    Fig5Orbits& o = m.at[i];
    o.status = r.status;
    o.late_transient = peak_radius(r, 0.4);  // the disk, node 1
    const Index disk = study.transient.probe_nodes.front();
    const ComplexVector q =
        unbalance_response(*build(study).linear, study.loads.unbalances, {study.speed.speed(0.0)})
            .amplitudes[0];
    o.steady = node_orbit(q, disk, 0.0).major_semi_axis;
    for (std::string& p : run_pictures(inputs, study, r, stem)) m.pictures.push_back(std::move(p));
  }
  return m;
}

std::vector<ClaimResult> fig5_claims(const Fig5Measurement& m) {
  const auto& [a2, a4, a6, a8] = m.at;
  bool passed = true;
  for (const Fig5Orbits& o : m.at)
    passed = passed && o.status == TransientResult::Status::Completed;
  for (double Fig5Orbits::*get : {&Fig5Orbits::late_transient, &Fig5Orbits::steady})
    passed = passed && a2.*get < a8.*get && a4.*get > a6.*get && a6.*get > a8.*get;
  std::vector<ClaimNumber> numbers;
  for (std::size_t i = 0; i < 4; ++i) {
    numbers.push_back({fmt::format("late transient orbit, {} rpm", 2000 * (i + 1)),
                       m.at[i].late_transient, "in"});
    numbers.push_back({fmt::format("steady orbit, {} rpm", 2000 * (i + 1)), m.at[i].steady, "in"});
  }
  return {ClaimResult{
      .id = "fig5-orbit-vs-speed",
      .figure = "5",
      .claim = "The orbits are minimum at 2000 RPM, increase at 4000 RPM then decrease up to 8000 "
               "RPM.",
      .measure = "Largest radial displacement of the disk over the last 0.1 s of each 0.5 s run, "
                 "and the steady synchronous orbit (major semi-axis of the unbalance response): "
                 "2000 below 8000, 4000 above 6000, 6000 above 8000, for both.",
      .numbers = numbers,
      .ours = fmt::format("{:.2f} / {:.2f} / {:.2f} / {:.2f} in (steady {:.3f} / {:.3f} / {:.3f} "
                          "/ {:.3f} in)",
                          a2.late_transient, a4.late_transient, a6.late_transient,
                          a8.late_transient, a2.steady, a4.steady, a6.steady, a8.steady),
      .reference = "smallest at 2000, largest at 4000, decreasing to 8000 rpm (first critical "
                   "near 4000; ours 3013 rpm)",
      .status = status_of(passed),
      .passed = passed,
      .note = "2 % structural damping assumed (the paper gives none).",
      .pictures = m.pictures}};
}

}  // namespace rubdyn::validation
