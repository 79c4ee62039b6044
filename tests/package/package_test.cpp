// A program that uses rubdyn as an installed package (find_package(rubdyn 0.2 CONFIG), linking
// rubdyn::rubdyn and rubdyn::io), as a user's project would. It checks that what the package
// gives is the library itself, not a stale or partial copy:
//   1. the reference rotor built in code (the numbers of examples/reference_rotor/rotor.toml)
//      has the same first forward and backward critical speeds as that file read through
//      rubdyn::io, and both match the documented values (about 3013 and 2874 rpm);
//   2. the first 0.1 s of the README's blade-out (examples/blade_out/spin_down_6000rpm.toml), as
//      a Study built in code and as the file read and cut to 0.1 s, run through rubdyn::run,
//      give the same peak displacement.
// Usage: package_test EXAMPLES_DIR. Prints the numbers; exit status 1 on any mismatch.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/analysis/transient_metrics.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/io/model_reader.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"
#include "rubdyn/version.hpp"

static_assert(RUBDYN_VERSION_MAJOR == 0 && RUBDYN_VERSION >= 200, "find_package asked for 0.2");

namespace {

using namespace rubdyn;

int failures = 0;

// Prints one comparison and counts it as failed if |a − b| > tolerance.
void expect_near(const char* what, double a, double b, double tolerance, const char* unit) {
  const bool ok = std::abs(a - b) <= tolerance;
  std::printf("%-58s %.9g vs %.9g %s (difference %.3g, tolerance %.3g) %s\n", what, a, b, unit,
              std::abs(a - b), tolerance, ok ? "ok" : "MISMATCH");
  if (!ok) ++failures;
}

// examples/reference_rotor/rotor.toml in code, in the order the reader builds it (nodes as
// listed, then the shaft elements, the disk, the clamp), so that both models assemble the same
// matrices in the same order.
RotorModel reference_rotor() {
  const double youngs = 30.0e6, poisson = 0.3;  // lbf/in²
  const Material steel{"steel", youngs, youngs / (2.0 * (1.0 + poisson)), 0.283 / kGcInPerS2};
  const ShaftSection tube{6.0, 5.0};  // in
  const double kappa = cowper_shear_coefficient(tube, steel.poisson_ratio());
  std::vector<Node> nodes;
  for (int id = 1; id <= 6; ++id) nodes.push_back({id, 8.0 * (6 - id)});  // z = 40 … 0 in
  std::vector<std::shared_ptr<const Element>> elements;
  // [[shaft]] nodes = [6, 5, 4, 3, 2, 1]: node id k is at position k − 1; each element runs
  // from its lower-z node to its higher-z one.
  for (Index a = 5; a >= 1; --a)
    elements.push_back(std::make_shared<TimoshenkoShaft>(a, a - 1, 8.0, tube, steel, kappa));
  elements.push_back(std::make_shared<RigidDisk>(0, DiskProperties{0.4, 16.0, 8.0}));
  SupportCoefficients clamp;
  for (int d = 0; d < 6; ++d) clamp.stiffness(d, d) = d < 3 ? 1.0e10 : 1.0e12;
  elements.push_back(std::make_shared<SpringDamper>(5, clamp));
  return RotorModel("reference rotor (in code)", UnitSystem::InLbfS, std::move(nodes),
                    std::move(elements), NoDamping{});
}

struct Criticals {
  double forward_rpm = NAN, backward_rpm = NAN;
};

// The first 1×/rev forward and backward critical speeds over 0–6000 rpm.
Criticals first_criticals(const RotorModel& model) {
  CampbellOptions options;
  for (int k = 0; k <= 60; ++k) options.speeds.push_back(rpm_to_rad_s(100.0 * k));
  options.modes = 4;
  const CampbellResult r = campbell_diagram(ModalSolver(build_linear_system(model), {}), options);
  Criticals c;
  for (const CriticalSpeed& s : r.critical_speeds) {
    if (s.harmonic != 1.0 || s.kind != ModeKind::Lateral) continue;
    if (s.whirl == Whirl::Forward && std::isnan(c.forward_rpm))
      c.forward_rpm = rad_s_to_rpm(s.speed);
    if (s.whirl == Whirl::Backward && std::isnan(c.backward_rpm))
      c.backward_rpm = rad_s_to_rpm(s.speed);
  }
  return c;
}

// The first 0.1 s of examples/blade_out/spin_down_6000rpm.toml, built in code.
Study blade_out_in_code() {
  Study study;
  study.title = "reference rotor: blade loss at 6000 rpm (in code)";
  const auto model = std::make_shared<const RotorModel>(reference_rotor());
  study.model = model;
  study.damping = StructuralDamping{0.02, std::nullopt};
  study.speed = SpeedProfile::spin_down(rpm_to_rad_s(6000.0), 0.0, 1.0);
  study.loads.unbalances.push_back({model->node_index(1), 0.2, 0.0, 0.0});  // lbf·s², at ψ = 0
  TransientSettings& t = study.transient;
  t.duration = 0.1;  // s: the file runs 1 s
  t.control.time_step = 2.0e-5;
  t.scheme = TimeScheme::newmark_average_acceleration();
  t.probe_nodes = {model->node_index(1), model->node_index(3)};
  t.record_every = 5;
  t.displacement_limit = 50.0;
  return study;
}

TransientMetrics run_and_measure(const Study& study) {
  const TransientResult r = run(study);
  if (r.status != TransientResult::Status::Completed) {
    std::printf("%s: %s: %s\n", study.title.c_str(), std::string(to_string(r.status)).c_str(),
                r.message.c_str());
    ++failures;
  }
  return transient_metrics(*study.model, r);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s EXAMPLES_DIR\n", argv[0]);
    return 2;
  }
  const std::string examples = argv[1];
  std::printf("rubdyn %s\n", std::string(version()).c_str());
  try {
    // 1. Critical speeds. The model in code and the file's model are the same numbers put
    // together in the same order: they agree to round-off (1e-9 relative allows for it). The
    // documented values are rounded to whole rpm; 1 rpm allows that rounding, and a change of
    // the model shows (0.1 % on E moves the criticals by about 1.5 rpm).
    const Criticals code = first_criticals(reference_rotor());
    const Criticals file =
        first_criticals(read_model_file(examples + "/reference_rotor/rotor.toml"));
    expect_near("first forward critical: in code vs rotor.toml", code.forward_rpm, file.forward_rpm,
                1e-9 * file.forward_rpm, "rpm");
    expect_near("first backward critical: in code vs rotor.toml", code.backward_rpm,
                file.backward_rpm, 1e-9 * file.backward_rpm, "rpm");
    expect_near("first forward critical vs the documented 3013 rpm", code.forward_rpm, 3013.0, 1.0,
                "rpm");
    expect_near("first backward critical vs the documented 2874 rpm", code.backward_rpm, 2874.0,
                1.0, "rpm");

    // 2. Blade-out, first 0.1 s. The same study, so the same steps in the same order: the peaks
    // agree to round-off (1e-12 relative).
    Study from_file = read_study_file(examples + "/blade_out/spin_down_6000rpm.toml");
    from_file.transient.duration = 0.1;
    const TransientMetrics a = run_and_measure(blade_out_in_code());
    const TransientMetrics b = run_and_measure(from_file);
    expect_near("blade-out 0.1 s: peak radial displacement, code vs toml",
                a.max_radial_displacement, b.max_radial_displacement,
                1e-12 * b.max_radial_displacement, "in");
    expect_near("blade-out 0.1 s: time of the peak, code vs toml", a.time_of_max_radial,
                b.time_of_max_radial, 1e-12, "s");
    expect_near("blade-out 0.1 s: node of the peak, code vs toml", a.max_radial_node,
                b.max_radial_node, 0.0, "");
    expect_near("blade-out 0.1 s: steps, code vs toml", static_cast<double>(a.steps),
                static_cast<double>(b.steps), 0.0, "");
  } catch (const std::exception& e) {
    std::printf("error: %s\n", e.what());
    return 1;
  }
  std::printf("%s\n", failures == 0 ? "package test passed" : "package test FAILED");
  return failures == 0 ? 0 : 1;
}
