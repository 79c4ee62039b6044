// Sweeps of a study held in Python: the cases (grid, zipped lists, Monte Carlo draws, as a sweep
// file makes them), run on threads by the library's sweep runner, and the records as the command
// line's tables (results.csv, results.h5, summary.json).
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>
#include <map>

#include "background.hpp"
#include "bindings.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/io/sweep_output.hpp"
#include "rubdyn/study/sweep.hpp"
#include "rubdyn/study/sweep_design.hpp"

namespace rubdyn::python {
namespace fs = std::filesystem;
namespace {

struct SweepRun {
  SweepDefinition sweep;
  UnitSystem units = UnitSystem::SI;
  std::map<std::size_t, SweepRecord> records;
  double wall_time = 0;
  bool interrupted = false;

  SweepOutputContext context() const { return {&sweep, "", units, wall_time}; }
};

SweepDefinition::Design design_named(const std::string& name) {
  if (name == "grid") return SweepDefinition::Design::Grid;
  if (name == "zip") return SweepDefinition::Design::Zip;
  if (name == "monte_carlo") return SweepDefinition::Design::MonteCarlo;
  throw InputError({"<Python>", 0, 0}, "design",
                   fmt::format("expected \"grid\", \"zip\" or \"monte_carlo\", got \"{}\"", name));
}

py::list record_dicts(const SweepRun& run) {
  py::list out;
  for (const auto& [id, r] : run.records) {
    py::dict d;
    d["case"] = id;
    for (std::size_t p = 0; p < run.sweep.parameters.size(); ++p)
      d[py::str(run.sweep.parameters[p].path)] = r.values[p];
    d["status"] = r.status;
    for (std::size_t k = 0; k < kMetricColumns.size(); ++k)
      d[py::str(std::string(kMetricColumns[k].name))] = r.metrics[k];
    d["message"] = r.message;
    out.append(d);
  }
  return out;
}

SweepRun run_study_sweep(const Study& base, const std::vector<std::string>& paths,
                         const CaseTable& cases, const std::string& design, int threads,
                         const py::object& progress) {
  if (threads < 1) throw InputError({"<Python>", 0, 0}, "threads", "expected at least 1");
  SweepRun out;
  out.units = base.model ? base.model->units() : UnitSystem::SI;
  out.sweep.title = base.title.empty() ? "sweep" : base.title;
  out.sweep.design = design_named(design);
  for (const std::string& p : paths) out.sweep.parameters.push_back({p, {}, {}, {}});
  out.sweep.cases = cases;
  check_cases(out.sweep);
  // run_sweep makes (and checks) every case's study before any runs: a bad value raises then.
  const CaseStudy study_of = vary_study(base, paths);

  std::atomic<bool> cancel{false};
  std::atomic<std::size_t> done{0};
  SweepControl control;
  control.threads = threads;
  control.stop = [&] { return cancel.load(std::memory_order_relaxed); };
  control.recorded = [&](const SweepRecord&) { done.fetch_add(1); };
  std::vector<SweepRecord> records;
  const auto start = std::chrono::steady_clock::now();
  const std::function<bool()> poll = [&]() -> bool {
    if (progress.is_none()) return true;
    const py::object go = progress(done.load(), cases.size());
    return go.is_none() || py::bool_(go);  // falsy stops, as Python reads a condition
  };
  BackgroundOutcome outcome =
      run_in_background([&] { records = run_sweep(out.sweep, study_of, control); }, cancel, poll);
  out.wall_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (SweepRecord& r : records) out.records.emplace(r.id, std::move(r));
  out.interrupted = cancel.load();
  if (outcome.error) {
    if (outcome.interrupted) {
      py::object error =
          py::module_::import("rubdyn._rubdyn")
              .attr("Interrupted")(fmt::format("sweep interrupted after {} of {} cases",
                                               out.records.size(), cases.size()));
      error.attr("result") = py::cast(std::move(out));
      PyErr_SetObject(error.get_type().ptr(), error.ptr());
      throw py::error_already_set();
    }
    throw std::move(*outcome.error);
  }
  return out;
}

Distribution distribution_of(const std::tuple<std::string, double, double>& d) {
  const auto& [kind, a, b] = d;
  Distribution out;
  out.a = a;
  out.b = b;
  if (kind == "uniform") {
    out.kind = Distribution::Kind::Uniform;
  } else if (kind == "normal") {
    out.kind = Distribution::Kind::Normal;
  } else if (kind == "lognormal") {
    out.kind = Distribution::Kind::LogNormal;
  } else {
    throw InputError({"<Python>", 0, 0}, "distribution",
                     fmt::format("expected uniform, normal or lognormal, got \"{}\"", kind));
  }
  return out;
}

}  // namespace

void bind_sweep(py::module_& m) {
  py::class_<SweepRun>(m, "SweepResult", R"(The records of a sweep, one per case run: parameter
values, status, the run's metrics (kMetricColumns: max_radial_displacement, …) and message.)")
      .def_property_readonly("parameters",
                             [](const SweepRun& r) { return parameter_paths(r.sweep); })
      .def_property_readonly("cases", [](const SweepRun& r) { return r.sweep.cases; })
      .def_property_readonly("records", &record_dicts, "One dict per recorded case, in case order.")
      .def_property_readonly("interrupted", [](const SweepRun& r) { return r.interrupted; })
      .def_property_readonly("wall_time", [](const SweepRun& r) { return r.wall_time; })
      .def_property_readonly(
          "summary",
          [](const SweepRun& r) {
            return py::module_::import("json").attr("loads")(
                sweep_summary(r.context(), r.records).dump());
          },
          "summary.json of the command line, as a dict.")
      .def(
          "to_csv",
          [](const SweepRun& r, const std::string& dir) {
            fs::create_directories(dir);
            write_cases_csv(dir, r.context());
            write_results_csv(dir, r.context(), r.records);
          },
          py::arg("dir"), "cases.csv and results.csv of the command line, into `dir`.")
      .def(
          "to_hdf5",
          [](const SweepRun& r, const std::string& dir) {
            fs::create_directories(dir);
            if (!write_results_h5(dir, r.context(), r.records))
              throw ModelError("rubdyn was built without HDF5 (RUBDYN_WITH_HDF5=OFF)");
          },
          py::arg("dir"), "results.h5 of the command line, into `dir`.")
      .def("__len__", [](const SweepRun& r) { return r.records.size(); });

  m.def("sweep", &run_study_sweep, py::arg("study"), py::arg("paths"), py::arg("cases"),
        py::arg("design"), py::arg("threads"), py::arg("progress") = py::none());
  m.def("grid_cases", &grid_cases, py::arg("lists"));
  m.def("zip_cases", &zip_cases, py::arg("lists"));
  m.def("spaced_values", &spaced_values, py::arg("start"), py::arg("stop"), py::arg("count"),
        py::arg("log"));
  m.def(
      "monte_carlo_cases",
      [](const std::vector<std::tuple<std::string, double, double>>& distributions, int samples,
         std::uint64_t seed) {
        std::vector<Distribution> d;
        for (const auto& x : distributions) d.push_back(distribution_of(x));
        return monte_carlo_cases(d, samples, seed);
      },
      py::arg("distributions"), py::arg("samples"), py::arg("seed"));
  py::list metrics;
  for (const MetricColumn& c : kMetricColumns) metrics.append(std::string(c.name));
  m.attr("METRICS") = metrics;
}

}  // namespace rubdyn::python
