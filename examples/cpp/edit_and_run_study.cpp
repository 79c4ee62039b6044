//                       rubdyn example: edit_and_run_study
//
// Compile with: cmake --build build --target rubdyn_example_edit_and_run_study
//
// Sample runs:  build/examples/cpp/edit_and_run_study
//               build/examples/cpp/edit_and_run_study examples/blade_out/constant_4000rpm.toml
//               build/examples/cpp/edit_and_run_study examples/blade_out/constant_4000rpm.toml 0.5
//               build/examples/cpp/edit_and_run_study examples/paper/fig11_plowing_base.toml 3
//
// Description:  This example loads a study file (default: the README's blade-out,
//               examples/blade_out/spin_down_6000rpm.toml, a fan blade lost at 6000 rpm and a
//               spin-down through the first critical speed), changes one of its numbers in
//               code, the lost blade's unbalance, multiplied by a factor (second argument,
//               default 2), runs the original and the edited study through rubdyn::run and
//               prints their peak displacements.
//
//               A study file and a Study built or edited in code are the same thing: the reader
//               produces plain values (the model, the speed profile, the loads, the interaction
//               elements as parameters, the transient settings) that a program may change
//               before it runs them. The example also lists the study's interaction elements
//               and shows how to reach their parameters.
//
//               Without interaction elements the rotor's equations are linear, so the peak
//               displacement scales exactly with the unbalance: the program checks that (to
//               1e-9) and exits with status 1 if it does not hold. With a rub (the plowing
//               study of the paper's Fig. 11) it does not scale, and the program only prints.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <variant>

#include "rubdyn/analysis/transient_metrics.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/study_reader.hpp"
#include "rubdyn/study/run.hpp"

using namespace rubdyn;

namespace {

// Runs a study and prints its peak; returns the peak radial displacement (model length unit).
double run_and_report(const char* label, const Study& study) {
  // rubdyn::run builds the study's systems (the model with the study's damping, its linear
  // system, the interaction elements) and integrates them in time. A run that diverges does not
  // throw: its status and message say what happened.
  const TransientResult result = run(study);
  const TransientMetrics m = transient_metrics(*study.model, result);
  const UnitNames units = unit_names(study.model->units());
  std::printf(
      "%-9s unbalance U = %.6g: %s, peak radial displacement %.9g %s at node %d, "
      "t = %.4f s (%ld steps, %.2f s)\n",
      label, study.loads.unbalances.front().amount, std::string(to_string(result.status)).c_str(),
      m.max_radial_displacement, units.length.c_str(), m.max_radial_node, m.time_of_max_radial,
      m.steps, m.wall_time);
  if (result.status != TransientResult::Status::Completed)
    std::printf("          %s\n", result.message.c_str());
  return m.max_radial_displacement;
}

}  // namespace

int main(int argc, char* argv[]) {
  // 1. Parse the command line: the study file and the factor on its unbalance.
  const std::string path = argc > 1 ? argv[1] : "examples/blade_out/spin_down_6000rpm.toml";
  const double factor = argc > 2 ? std::atof(argv[2]) : 2.0;
  if (!(factor > 0)) {
    std::fprintf(stderr, "usage: %s [STUDY.toml] [FACTOR > 0]\n", argv[0]);
    return 2;
  }

  try {
    // 2. Read the study. Every problem in the file is an InputError naming file, line and key.
    const Study study = read_study_file(path);
    std::printf("%s: \"%s\", %.3g s\n", path.c_str(), study.title.c_str(),
                study.transient.duration);
    if (study.loads.unbalances.empty()) {
      std::printf("the study has no [[unbalance]] to change\n");
      return 2;
    }

    // 3. Its interaction elements are specifications: a name, the node id it acts on, and the
    //    parameters of one of the element types (a std::variant). std::get_if picks one type;
    //    changing a field here changes the element that run() will build.
    for (const InteractionSpec& spec : study.interactions) {
      std::printf("interaction \"%s\": %s at node %d", spec.name.c_str(),
                  std::string(interaction_type(spec.parameters)).c_str(), spec.node);
      if (const auto* blades = std::get_if<BladedDiskParameters>(&spec.parameters))
        std::printf(", %d blades, clearance %.4g, plowing %s", blades->blades,
                    blades->casing_radius - blades->tip_radius, blades->plowing ? "on" : "off");
      std::printf("\n");
    }

    // 4. Edit a copy. A Study is a plain value: copying it copies the loads and settings and
    //    shares the (immutable) model, so the original stays as it was read.
    Study edited = study;
    edited.title += " (edited)";
    edited.loads.unbalances.front().amount *= factor;  // the first [[unbalance]]: the lost blade

    // 5. Run both and compare.
    const double peak = run_and_report("original", study);
    const double edited_peak = run_and_report("edited", edited);
    const double ratio = edited_peak / peak;
    std::printf("peak ratio %.9f for an unbalance ratio %.9g\n", ratio, factor);

    // 6. With no interaction element, no other load and no given initial state, the rotor
    //    starts at rest and only this unbalance drives linear equations: the response, and so
    //    its peak, is proportional to the unbalance.
    const bool linear = study.interactions.empty() && study.loads.constant.empty() &&
                        study.loads.gravity.isZero() && study.loads.unbalances.size() == 1 &&
                        study.transient.initial != TransientSettings::Initial::Given;
    if (linear) {
      const bool ok = std::abs(ratio - factor) <= 1e-9 * factor;
      std::printf("linear rotor: the peak scales with the unbalance: %s\n",
                  ok ? "yes" : "NO (FAILED)");
      return ok ? 0 : 1;
    }
    std::printf("the study has interactions or other loads: the peak need not scale\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
