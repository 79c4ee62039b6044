// libFuzzer harness: the sweep reader (docs/input.md §4) on arbitrary bytes and, for sweeps of
// a few cases, every case's study: the fuzzed key paths and values applied to a fixed base
// study held in memory (no file is read).
#include "fuzz_input.hpp"
#include "rubdyn/io/sweep_reader.hpp"
#include "rubdyn/io/sweep_studies.hpp"

namespace {

// A disk on springs with a radial gap: a small study every sweep path can reach into.
constexpr std::string_view kBaseStudy = R"(title = "base"
[model]
name = "disk on springs"
[model.units]
system = "SI"
[[model.material]]
name = "steel"
E = 2.1e11
nu = 0.3
rho = 7800.0
[[model.node]]
id = 1
z = 0.0
[[model.node]]
id = 2
z = 0.5
[[model.shaft]]
nodes = [1, 2]
material = "steel"
outer_diameter = 0.05
[[model.disk]]
node = 2
mass = 10.0
polar_inertia = 0.1
diametral_inertia = 0.05
[[model.support]]
node = 1
kxx = 1e8
kyy = 1e8
kzz = 1e8
krx = 1e8
kry = 1e8
krz = 1e8
[model.damping]
model = "structural"
g = 0.02
[speed]
profile = "constant"
rpm = 3000
[[unbalance]]
node = 2
amount = 1e-3
[[interaction]]
type = "radial_gap"
name = "casing"
node = 2
clearance = 1e-3
stiffness = 1e7
[transient]
duration = 0.01
time_step = 1e-4
[output]
probes = [2]
)";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return rubdyn::fuzz::read_input(data, size, [](std::string_view text) {
    const rubdyn::SweepDefinition sweep = rubdyn::read_sweep_string(text, "fuzz-sweep.toml");
    if (sweep.cases.size() > 8) return;  // each case is a study: keep an input fast
    rubdyn::sweep_case_studies(sweep, {std::string(kBaseStudy), ""});
  });
}
