#include "stability_command.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <filesystem>
#include <thread>

#include "output_folder.hpp"
#include "rubdyn/io/stability_output.hpp"
#include "rubdyn/io/sweep_studies.hpp"
#include "rubdyn/io/sweep_table.hpp"

namespace rubdyn::cli {

int run_stability(const StabilityArgs& args) {
  const Screen screen(args.screen.quiet);
  namespace fs = std::filesystem;
  const SweepDefinition sweep = read_sweep_file(args.sweep);
  const fs::path dir = args.output.empty()
                           ? fs::path(fs::path(args.sweep).stem().string() + "-stability")
                           : fs::path(args.output);
  // A bad or busy output folder fails now, not after the work.
  const OutputFolder folder = claim_output_folder(dir);
  screen.print("stability map \"{}\": {} points along {}\n", sweep.title, sweep.cases.size(),
               sweep.parameters.front().path);
  const CaseStudy study_of = file_case_study(sweep, read_sweep_inputs(sweep));
  const int threads = args.jobs > 0
                          ? args.jobs
                          : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const StabilityMap map = stability_map(
      sweep, study_of,
      [&](std::size_t done, std::size_t total) {
        if ((done == total || done % std::max<std::size_t>(1, total / 10) == 0))
          screen.print("  {}/{} points\n", done, total);
      },
      threads);
  write_stability_outputs(sweep, map, dir.string(), !args.screen.no_pictures);

  int failed = 0;
  for (const StabilityPoint& p : map.points) failed += p.solved ? 0 : 1;
  for (const StabilityCurve& c : map.curves) {
    std::string label;
    for (std::size_t j = 0; j < c.values.size(); ++j)
      label += fmt::format("{}{} = {}", j ? ", " : "", sweep.parameters[j + 1].path,
                           table_number(c.values[j]));
    if (label.empty()) label = "onset";
    if (c.onset)
      screen.print("{}: unstable from {} = {:.4g} (between grid points {} and {})\n", label,
                   sweep.parameters.front().path, *c.onset, table_number(c.bracket_low),
                   table_number(c.bracket_high));
    else
      screen.print(
          "{}: {}\n", label,
          c.unstable_from_start ? "unstable from the first point" : "stable over the range");
  }
  if (failed > 0)  // exit code 3: said even with -q
    screen.problem("{} point(s) without a steady rub: see stability.csv\n", failed);
  screen.print("wrote {}/ (stability.csv, onset.csv, {}summary.json)\n", dir.string(),
               args.screen.no_pictures ? "" : "growth_rate.png, ");
  return failed > 0 ? 3 : 0;
}

}  // namespace rubdyn::cli
