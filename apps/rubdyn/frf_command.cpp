#include "frf_command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "io/detail/atomic_file.hpp"
#include "io/detail/gnuplot.hpp"
#include "model_input.hpp"
#include "node_arguments.hpp"
#include "output_folder.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/frequency_response_output.hpp"
#include "rubdyn/study/analyses.hpp"
#include "speed_list.hpp"

namespace rubdyn::cli {
namespace fs = std::filesystem;
namespace {

struct ForceInput {
  int node_id = 0;
  std::string dof;         // its name, read once the model is
  double amplitude = 1.0;  // force or moment unit
  double phase_deg = 0;
};

ForceInput parse_force(const std::string& text) {
  const std::string what = fmt::format("--force '{}'", text);
  const std::vector<std::string> parts = split_fields(text);
  if (parts.size() < 2 || parts.size() > 4)
    throw std::invalid_argument(fmt::format(
        "{}: expected NODE,DOF[,AMPLITUDE[,PHASE_DEG]] (e.g. 3,uy or 3,uy,100,0)", what));
  ForceInput f;
  f.node_id = parse_node_id(parts[0], what);
  f.dof = parts[1];
  if (parts.size() > 2) f.amplitude = parse_number_list(parts[2]).at(0);
  if (parts.size() > 3) f.phase_deg = parse_number_list(parts[3]).at(0);
  if (!(f.amplitude > 0))
    throw std::invalid_argument(
        fmt::format("{}: the amplitude must be > 0 (turn the phase by 180 deg instead)", what));
  return f;
}

}  // namespace

int run_frf(const FrfArgs& args) {
  const Screen screen(args.screen.quiet);
  // Everything that does not need the model is checked before it is read.
  const std::vector<double> frequencies =
      list_in_rad_s(args.hz, "--hz", 2 * std::numbers::pi, args.rad_s);
  if (args.spin_rpm && args.spin_rad_s)
    throw std::invalid_argument("give --spin-rpm or --spin-rad-s, not both");
  const double spin = args.spin_rpm ? rpm_to_rad_s(*args.spin_rpm) : args.spin_rad_s.value_or(0.0);
  if (!(spin >= 0) || !std::isfinite(spin))
    throw std::invalid_argument("the spin speed must be a finite number >= 0");
  if (args.forces.empty())
    throw std::invalid_argument("give at least one --force NODE,DOF[,AMPLITUDE[,PHASE_DEG]]");
  std::vector<ForceInput> inputs;
  for (const std::string& f : args.forces) inputs.push_back(parse_force(f));

  const RotorModel model = read_command_model(args.model, args.units).model;
  std::vector<HarmonicForce> forces;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const ForceInput& in = inputs[i];
    const Index node =
        node_position(model, in.node_id, fmt::format("--force '{}'", args.forces[i]));
    const Index dof =
        global_dof(node, model_dof(model, in.dof, fmt::format("--force '{}'", args.forces[i])));
    if (model.is_fixed(dof))
      fmt::print(stderr, "warning: --force '{}': node {} {} is fixed: the force does nothing\n",
                 args.forces[i], in.node_id, in.dof);
    forces.push_back({dof, std::polar(in.amplitude, in.phase_deg * std::numbers::pi / 180.0)});
  }
  std::vector<Index> responses;
  const auto add_response = [&](Index dof) {
    if (std::find(responses.begin(), responses.end(), dof) == responses.end())
      responses.push_back(dof);
  };
  for (const std::string& r : args.responses) {
    const std::string what = fmt::format("--response '{}'", r);
    const std::vector<std::string> parts = split_fields(r);
    if (parts.size() != 2)
      throw std::invalid_argument(fmt::format("{}: expected NODE,DOF (e.g. 3,uy)", what));
    add_response(global_dof(node_position(model, parse_node_id(parts[0], what), what),
                            model_dof(model, parts[1], what)));
  }
  if (responses.empty())
    for (const HarmonicForce& f : forces) add_response(f.dof);

  const FrequencyResponse response = frequency_response(model, spin, forces, frequencies);
  const FrequencyResponseReport report{&model, &response, responses,
                                       args.hz.empty() ? SpeedUnit::RadS : SpeedUnit::Rpm};

  const UnitNames u = unit_names(model.units());
  screen.print(
      "Frequency response of \"{}\" spinning at {:.6g} rpm: {} frequencies from {:.6g} to {:.6g} "
      "Hz\n",
      model.name(), rad_s_to_rpm(spin), frequencies.size(), rad_s_to_hz(frequencies.front()),
      rad_s_to_hz(frequencies.back()));
  for (const ForceInput& in : inputs) {
    const bool moment =
        static_cast<int>(model_dof(model, in.dof, "--force")) >= static_cast<int>(Dof::Rx);
    screen.print("  force at node {} {}: {:g} {} at {:g} deg\n", in.node_id, in.dof, in.amplitude,
                 moment ? u.moment : u.force, in.phase_deg);
  }
  screen.print("{:>6} {:>4} {:>16} {:>14} {:>12}\n", "node", "dof", "peak amplitude", "at (Hz)",
               "phase (deg)");
  for (Index d : responses) {
    std::size_t peak = 0;
    for (std::size_t k = 0; k < frequencies.size(); ++k)
      if (std::abs(response.amplitudes[k][d]) > std::abs(response.amplitudes[peak][d])) peak = k;
    const Complex q = response.amplitudes[peak][d];
    screen.print("{:>6} {:>4} {:>12.5e} {:<3} {:>14.4f} {:>12.2f}\n",
                 model.nodes()[static_cast<std::size_t>(d / kDofsPerNode)].id,
                 model.rotor_frame().dof_name(static_cast<Dof>(d % kDofsPerNode)), std::abs(q),
                 response_unit(model, d), rad_s_to_hz(frequencies[peak]),
                 std::arg(q) * 180.0 / std::numbers::pi);
  }

  const fs::path dir = args.output.empty()
                           ? fs::path(fmt::format("{}-frf", fs::path(args.model).stem().string()))
                           : fs::path(args.output);
  const OutputFolder folder = claim_output_folder(dir);
  write_file_atomically(dir / "frf.csv", frequency_response_csv(report));
  remove_pictures(dir / "frf");
  if (!args.screen.no_pictures)
    plot_frequency_response(
        report,
        fmt::format("Frequency response of {} at {:.6g} rpm", model.name(), rad_s_to_rpm(spin)),
        dir / "frf");
  screen.print("wrote {}/frf.csv{}\n", dir.string(),
               args.screen.no_pictures ? "" : ", frf.png, frf.svg");
  return 0;
}

}  // namespace rubdyn::cli
