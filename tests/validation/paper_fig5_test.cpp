// Paper claim, Fig. 5 (open clearance, constant speed, blade loss at t = 0): "The orbits are
// minimum at 2000 RPM, increase at 4000 RPM then decrease up to 8000 RPM" — the first critical
// (3013 rpm for our stand-in rotor) is near 4000 and none is near 8000. Checked on the committed
// studies examples/blade_out/constant_*rpm.toml (2 % structural damping assumed: the paper gives
// none) by the largest radial tip displacement over the last 0.1 s of the 0.5 s runs, and on the
// steady synchronous orbit of the frequency-domain response, which has no start transient.
// Measured: transient 0.43 / 1.40 / 0.91 / 0.88 in, steady 0.350 / 1.024 / 0.591 / 0.513 in.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "rubdyn/analysis/transient_analysis.hpp"
#include "rubdyn/analysis/unbalance_response.hpp"
#include "rubdyn/io/study_reader.hpp"

namespace rubdyn {
namespace {

struct Orbits {
  double late_transient = 0, steady = 0;
};

Orbits orbits_at(int rpm) {
  const Study study =
      read_study_file(fmt::format("{}/blade_out/constant_{}rpm.toml", RUBDYN_EXAMPLES_DIR, rpm));
  const LinearRotorSystem linear = build_linear_system(*study.model);
  const RotorTransientSystem system(linear, study.speed, study.loads, study.interactions);
  const TransientResult r = run_transient(*study.model, system, study.transient);
  EXPECT_EQ(r.status, TransientResult::Status::Completed);
  Orbits o;
  const Matrix& d = r.probe_displacement[0];  // the disk, node 1
  for (std::size_t k = 0; k < r.time.size(); ++k)
    if (r.time[k] >= 0.4)
      o.late_transient = std::max(
          o.late_transient, std::hypot(d(static_cast<Index>(k), 0), d(static_cast<Index>(k), 1)));
  const Index disk = study.transient.probe_nodes.front();
  const ComplexVector q =
      unbalance_response(linear, study.loads.unbalances, {study.speed.speed(0.0)}).amplitudes[0];
  o.steady = node_orbit(q, disk, 0.0).major_semi_axis;
  return o;
}

TEST(PaperFig5, OrbitSmallestAt2000LargestAt4000ThenDecreasingTo8000) {
  const Orbits a2 = orbits_at(2000), a4 = orbits_at(4000), a6 = orbits_at(6000),
               a8 = orbits_at(8000);
  for (const auto& [name, get] : {std::pair{"late transient", &Orbits::late_transient},
                                  std::pair{"steady", &Orbits::steady}}) {
    SCOPED_TRACE(name);
    EXPECT_LT(a2.*get, a8.*get);  // minimum at 2000
    EXPECT_GT(a4.*get, a6.*get);  // largest at 4000 …
    EXPECT_GT(a6.*get, a8.*get);  // … then decreasing up to 8000
  }
}

}  // namespace
}  // namespace rubdyn
