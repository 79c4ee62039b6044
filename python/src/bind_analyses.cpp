// The linear analyses: modes, Campbell diagram, unbalance response and static deflection, each
// a result object holding its model (for node ids and units) with numpy views of its numbers and
// the command line's files (CSV/JSON) and pictures.
#include <fmt/format.h>
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <numbers>

#include "bindings.hpp"
#include "io/detail/atomic_file.hpp"
#include "rubdyn/analysis/support_loads.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/campbell_plot.hpp"
#include "rubdyn/io/frequency_response_output.hpp"
#include "rubdyn/io/modal_output.hpp"
#include "rubdyn/io/mode_shape_plot.hpp"
#include "rubdyn/io/section_forces_output.hpp"
#include "rubdyn/io/static_output.hpp"
#include "rubdyn/io/unbalance_output.hpp"
#include "rubdyn/study/analyses.hpp"

namespace rubdyn::python {
namespace fs = std::filesystem;
namespace {

struct ModesResult {
  std::shared_ptr<const RotorModel> model;
  ModalResult result;
};

struct CampbellRecord {
  std::shared_ptr<const RotorModel> model;
  CampbellResult result;
  std::vector<std::string> labels;
};

struct UnbalanceRecord {
  std::shared_ptr<const RotorModel> model;
  UnbalanceResponse response;
  std::vector<Index> probes;
  double reference_angle = 0;
  std::string reference_label;
};

struct FrequencyRecord {
  std::shared_ptr<const RotorModel> model;
  FrequencyResponse response;
};

struct StaticRecord {
  std::shared_ptr<const RotorModel> model;
  Vector q;
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< the load's (for the section forces)
};

// Section forces as numpy: per shaft element its number (from 1), the start and end node ids
// and z, and (elements, 2, 6) resultants at its start and end.
template <class Resultant>
py::dict section_forces_dict(const RotorModel& model,
                             const std::vector<ShaftSectionForces<Resultant>>& s) {
  std::vector<int> element, start, end;
  std::vector<double> z_start, z_end;
  using Scalar = typename Resultant::Scalar;
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values(
      static_cast<Index>(s.size()), 12);
  for (std::size_t i = 0; i < s.size(); ++i) {
    element.push_back(static_cast<int>(s[i].element) + 1);
    start.push_back(model.nodes()[static_cast<std::size_t>(s[i].start)].id);
    end.push_back(model.nodes()[static_cast<std::size_t>(s[i].end)].id);
    z_start.push_back(model.nodes()[static_cast<std::size_t>(s[i].start)].z);
    z_end.push_back(model.nodes()[static_cast<std::size_t>(s[i].end)].z);
    values.row(static_cast<Index>(i)) << s[i].at_start.transpose(), s[i].at_end.transpose();
  }
  py::dict d;
  d["element"] = element;
  d["start_node"] = start;
  d["end_node"] = end;
  d["z_start"] = to_numpy(z_start);
  d["z_end"] = to_numpy(z_end);
  py::array_t<Scalar> a({static_cast<py::ssize_t>(s.size()), py::ssize_t{2}, py::ssize_t{6}});
  std::copy(values.data(), values.data() + values.size(), a.mutable_data());
  d["resultants"] = a;
  return d;
}

ModalOptions::Method method_named(const std::string& name) {
  if (name == "auto") return ModalOptions::Method::Automatic;
  if (name == "dense") return ModalOptions::Method::Dense;
  if (name == "sparse") return ModalOptions::Method::Sparse;
  throw InputError({"<Python>", 0, 0}, "method",
                   fmt::format("expected \"auto\", \"dense\" or \"sparse\", got \"{}\"", name));
}

ModalOptions modal_options(Index count, const std::string& method) {
  if (count < 1) throw InputError({"<Python>", 0, 0}, "count", "expected at least 1 mode");
  ModalOptions o;
  o.count = count;
  o.method = method_named(method);
  return o;
}

std::vector<double> checked_speeds(const std::vector<double>& rad_s, const char* what) {
  if (rad_s.empty()) throw InputError({"<Python>", 0, 0}, what, "expected at least one speed");
  for (double s : rad_s)
    if (!(s >= 0) || !std::isfinite(s))
      throw InputError({"<Python>", 0, 0}, what,
                       fmt::format("speeds must be finite and >= 0, got {}", s));
  return rad_s;
}

// A DOF name as the model's rotor-frame DOF kind (core/rotor_frame.hpp): global names when the
// frame is aligned, primed ones (ux' … rz') when it is skew.
Dof dof_kind(const RotorModel& model, const std::string& name) {
  const RotorFrame& frame = model.rotor_frame();
  if (const auto d = frame.parse_dof(name)) return *d;
  throw InputError(
      {"<Python>", 0, 0}, "dof",
      fmt::format("'{}' is not a DOF of this model ({})", name,
                  frame.is_skew() ? "ux', uy', uz', rx', ry', rz': its rotor axis is skew"
                                  : "ux, uy, uz, rx, ry, rz"));
}

void write_text(const std::string& path, const std::string& text) {
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  write_file_atomically(p, text);
}

// One number of every mode, as a numpy array.
template <class Get>
py::array_t<double> mode_column(const ModesResult& r, Get get) {
  std::vector<double> out;
  for (const Mode& x : r.result.modes) out.push_back(get(x));
  return to_numpy(out);
}

// (speeds × branches) array of one number of each branch's modes.
template <class Get>
Matrix branch_table(const CampbellResult& r, Get get) {
  Matrix out(static_cast<Index>(r.speeds.size()), static_cast<Index>(r.branches.size()));
  for (std::size_t b = 0; b < r.branches.size(); ++b)
    for (std::size_t k = 0; k < r.speeds.size(); ++k)
      out(static_cast<Index>(k), static_cast<Index>(b)) = get(r.branches[b], k);
  return out;
}

py::array_t<double> rpm_of(const std::vector<double>& rad_s) {
  std::vector<double> rpm;
  for (double s : rad_s) rpm.push_back(rad_s_to_rpm(s));
  return to_numpy(rpm);
}

UnbalanceReport report_of(const UnbalanceRecord& r) {
  UnbalanceReport report;
  report.model = r.model.get();
  report.response = &r.response;
  report.probes = r.probes;
  report.reference_angle = r.reference_angle;
  report.reference_label = r.reference_label;
  return report;
}

Index probe_of(const UnbalanceRecord& r, int id) { return node_position(*r.model, id, "node"); }

void bind_mode(py::module_& m) {
  py::class_<Mode>(m, "Mode", "One mode (a complex-conjugate pair) at one speed.")
      .def_readonly("eigenvalue", &Mode::eigenvalue, "λ (1/s); q(t) = Re(shape e^{λt}).")
      .def_readonly("natural_frequency", &Mode::natural_frequency, "ωn = |λ| (rad/s).")
      .def_readonly("damped_frequency", &Mode::damped_frequency, "ωd = Im λ (rad/s).")
      .def_property_readonly("natural_frequency_hz",
                             [](const Mode& x) { return rad_s_to_hz(x.natural_frequency); })
      .def_property_readonly("damped_frequency_hz",
                             [](const Mode& x) { return rad_s_to_hz(x.damped_frequency); })
      .def_readonly("damping_ratio", &Mode::damping_ratio, "ζ = −Re λ / |λ|.")
      .def_readonly("log_decrement", &Mode::log_decrement, "δ = −2π Re λ / Im λ.")
      .def_property_readonly(
          "kind", [](const Mode& x) { return std::string(to_string(x.kind)); },
          "lateral, axial, torsional or coupled.")
      .def_property_readonly(
          "whirl", [](const Mode& x) { return std::string(to_string(x.whirl)); },
          "forward, backward, planar, undetermined or none.")
      .def_readonly("whirl_ratio", &Mode::whirl_ratio, "+1 circular forward … −1 backward.")
      .def_property_readonly(
          "spool", [](const Mode& x) { return x.spool.spool; },
          "Index of the spool (Model.spools) holding most of the mode's kinetic energy; -1: the "
          "nodes of no spool.")
      .def_property_readonly(
          "spool_share", [](const Mode& x) { return x.spool.share; }, "That spool's share, 0…1.")
      .def_readonly("rigid_body", &Mode::rigid_body)
      .def_readonly("overdamped", &Mode::overdamped)
      .def_readonly("stable", &Mode::stable)
      .def_readonly("spurious", &Mode::spurious, "Residual above 1e-6: numerically unreliable.")
      .def_readonly("residual", &Mode::residual)
      .def_property_readonly("flags", [](const Mode& x) { return mode_flags(x, ", "); })
      .def_readonly("shape", &Mode::shape,
                    "Complex DOF vector (node by node, ux uy uz rx ry rz of the rotor frame: "
                    "model.describe_dof names each), largest entry 1.")
      .def("__repr__", [](const Mode& x) {
        return fmt::format("<rubdyn.Mode {:.6g} Hz, ζ {:.4g}, {} {}>",
                           rad_s_to_hz(x.natural_frequency), x.damping_ratio, to_string(x.kind),
                           to_string(x.whirl));
      });
}

void bind_modes(py::module_& m) {
  py::class_<ModesResult>(m, "ModesResult", "The modes of a model at one speed.")
      .def_property_readonly("model", [](const ModesResult& r) { return mutable_handle(r.model); })
      .def_property_readonly("rad_s", [](const ModesResult& r) { return r.result.speed; })
      .def_property_readonly("rpm",
                             [](const ModesResult& r) { return rad_s_to_rpm(r.result.speed); })
      .def_property_readonly(
          "modes", [](const ModesResult& r) { return r.result.modes; },
          "The modes in ascending natural frequency.")
      .def_property_readonly(
          "spools",
          [](const ModesResult& r) {
            std::vector<std::string> names;
            for (const Mode& x : r.result.modes)
              names.push_back(spool_name(r.result.spool_names, x.spool.spool));
            return names;
          },
          "The name of the spool that dominates each mode (\"none\": the nodes of no spool).")
      .def_property_readonly(
          "natural_frequencies_hz",
          [](const ModesResult& r) {
            return mode_column(r, [](const Mode& x) { return rad_s_to_hz(x.natural_frequency); });
          })
      .def_property_readonly(
          "damped_frequencies_hz",
          [](const ModesResult& r) {
            return mode_column(r, [](const Mode& x) { return rad_s_to_hz(x.damped_frequency); });
          })
      .def_property_readonly("damping_ratios",
                             [](const ModesResult& r) {
                               return mode_column(r, [](const Mode& x) { return x.damping_ratio; });
                             })
      .def(
          "shape_at",
          [](const ModesResult& r, std::size_t mode, int node) {
            if (mode >= r.result.modes.size())
              throw py::index_error(fmt::format("mode {} of {}", mode, r.result.modes.size()));
            const Index p = node_position(*r.model, node, "node");
            return ComplexVector(
                global_dof_columns(
                    r.model->rotor_frame(),
                    r.result.modes[mode].shape.segment<6>(p * kDofsPerNode).transpose())
                    .transpose());
          },
          py::arg("mode"), py::arg("node"),
          "The 6 complex components (ux uy uz rx ry rz) of mode `mode` (0-based) at node id.")
      .def(
          "csv", [](const ModesResult& r) { return modes_csv(r.result); },
          "modes.csv of the command line, as text.")
      .def(
          "json", [](const ModesResult& r) { return modes_json(*r.model, r.result).dump(1); },
          "modes.json of the command line (with shapes), as text.")
      .def(
          "to_csv",
          [](const ModesResult& r, const std::string& path) {
            write_text(path, modes_csv(r.result));
          },
          py::arg("path"))
      .def(
          "save_picture",
          [](const ModesResult& r, const std::string& base, std::size_t count,
             const std::string& title) {
            py::gil_scoped_release release;
            plot_mode_shapes(*r.model, r.result,
                             title.empty()
                                 ? fmt::format("Mode shapes of {} at {:.6g} rpm", r.model->name(),
                                               rad_s_to_rpm(r.result.speed))
                                 : title,
                             base, count);
          },
          py::arg("base"), py::arg("count") = 8, py::arg("title") = "",
          "The command line's mode-shape picture (gnuplot): base.png and base.svg, the first "
          "`count` elastic modes.")
      .def("__len__", [](const ModesResult& r) { return r.result.modes.size(); });

  m.def(
      "modes",
      [](const std::shared_ptr<RotorModel>& model, double rad_s, Index count,
         const std::string& method) {
        checked_speeds({rad_s}, "speed");
        const ModalOptions options = modal_options(count, method);
        ModesResult out{model, {}};
        py::gil_scoped_release release;
        out.result = modes(*model, rad_s, options);
        return out;
      },
      py::arg("model"), py::arg("rad_s"), py::arg("count"), py::arg("method"));
}

void bind_campbell(py::module_& m) {
  py::class_<CriticalSpeed>(m, "CriticalSpeed", "Where a branch meets an n×/rev line.")
      .def_readonly("rad_s", &CriticalSpeed::speed)
      .def_property_readonly("rpm", [](const CriticalSpeed& c) { return rad_s_to_rpm(c.speed); })
      .def_readonly("harmonic", &CriticalSpeed::harmonic, "n of the n×/rev line.")
      .def_readonly("spool", &CriticalSpeed::spool,
                    "Index of the spool (Model.spools) whose n×/rev line this is.")
      .def_property_readonly(
          "spool_whirl",
          [](const CriticalSpeed& c) { return std::string(to_string(c.spool_whirl)); },
          "The whirl in that spool's own sense of rotation.")
      .def_readonly("branch", &CriticalSpeed::branch, "Branch index (0-based).")
      .def_property_readonly("whirl",
                             [](const CriticalSpeed& c) { return std::string(to_string(c.whirl)); })
      .def_property_readonly("kind",
                             [](const CriticalSpeed& c) { return std::string(to_string(c.kind)); })
      .def_readonly("damping_ratio", &CriticalSpeed::damping_ratio)
      .def_readonly("refined", &CriticalSpeed::refined, "Solved for (True) or interpolated.");

  py::class_<CampbellRecord>(m, "CampbellResult", R"(A Campbell diagram: tracked branches and
critical speeds. Arrays are (speeds, branches); frequencies in Hz, speeds in rpm and rad/s.)")
      .def_property_readonly("model",
                             [](const CampbellRecord& r) { return mutable_handle(r.model); })
      .def_property_readonly("rad_s",
                             [](const CampbellRecord& r) { return to_numpy(r.result.speeds); })
      .def_property_readonly("rpm", [](const CampbellRecord& r) { return rpm_of(r.result.speeds); })
      .def_property_readonly("harmonics",
                             [](const CampbellRecord& r) { return r.result.harmonics; })
      .def_property_readonly(
          "labels", [](const CampbellRecord& r) { return r.labels; },
          "Branch labels: 1F, 1B, T1 (torsional), A1 (axial), R1 (rigid) ...")
      .def_property_readonly("whirl",
                             [](const CampbellRecord& r) {
                               std::vector<std::string> w;
                               for (const auto& b : r.result.branches)
                                 w.emplace_back(to_string(b.whirl));
                               return w;
                             })
      .def_property_readonly("kinds",
                             [](const CampbellRecord& r) {
                               std::vector<std::string> k;
                               for (const auto& b : r.result.branches)
                                 k.emplace_back(to_string(b.kind));
                               return k;
                             })
      .def_property_readonly("damped_frequencies_hz",
                             [](const CampbellRecord& r) {
                               return branch_table(
                                   r.result, [](const CampbellBranch& b, std::size_t k) {
                                     return rad_s_to_hz(b.points[k].damped_frequency);
                                   });
                             })
      .def_property_readonly("natural_frequencies_hz",
                             [](const CampbellRecord& r) {
                               return branch_table(
                                   r.result, [](const CampbellBranch& b, std::size_t k) {
                                     return rad_s_to_hz(b.points[k].natural_frequency);
                                   });
                             })
      .def_property_readonly("damping_ratios",
                             [](const CampbellRecord& r) {
                               return branch_table(r.result,
                                                   [](const CampbellBranch& b, std::size_t k) {
                                                     return b.points[k].damping_ratio;
                                                   });
                             })
      .def_property_readonly(
          "tracking_mac",
          [](const CampbellRecord& r) {
            return branch_table(
                r.result, [](const CampbellBranch& b, std::size_t k) { return b.tracking_mac[k]; });
          })
      .def_property_readonly("min_tracking_mac",
                             [](const CampbellRecord& r) { return r.result.min_tracking_mac; })
      .def_property_readonly(
          "critical_speeds", [](const CampbellRecord& r) { return r.result.critical_speeds; },
          "CriticalSpeed records in ascending speed (label: labels[c.branch]).")
      .def("csv", [](const CampbellRecord& r) { return campbell_csv(r.result); })
      .def("critical_speeds_csv",
           [](const CampbellRecord& r) { return critical_speeds_csv(r.result); })
      .def("json",
           [](const CampbellRecord& r) { return campbell_json(*r.model, r.result).dump(1); })
      .def(
          "to_csv",
          [](const CampbellRecord& r, const std::string& dir) {
            fs::create_directories(dir);
            write_file_atomically(fs::path(dir) / "campbell.csv", campbell_csv(r.result));
            write_file_atomically(fs::path(dir) / "critical_speeds.csv",
                                  critical_speeds_csv(r.result));
          },
          py::arg("dir"), "campbell.csv and critical_speeds.csv of the command line, into `dir`.")
      .def(
          "save_picture",
          [](const CampbellRecord& r, const std::string& base, const std::string& title) {
            py::gil_scoped_release release;
            plot_campbell(
                r.result,
                title.empty() ? fmt::format("Campbell diagram: {}", r.model->name()) : title, base);
          },
          py::arg("base"), py::arg("title") = "",
          "The command line's picture (gnuplot): base.png and base.svg.");

  m.def(
      "campbell",
      [](const std::shared_ptr<RotorModel>& model, const std::vector<double>& rad_s,
         const std::vector<double>& harmonics, Index count, bool refine,
         const std::string& method) {
        CampbellOptions options;
        options.speeds = checked_speeds(rad_s, "rpm");
        for (std::size_t i = 1; i < options.speeds.size(); ++i)
          if (!(options.speeds[i] > options.speeds[i - 1]))
            throw InputError({"<Python>", 0, 0}, "rpm", "speeds must be strictly ascending");
        for (double n : harmonics)
          if (!(n > 0)) throw InputError({"<Python>", 0, 0}, "harmonics", "expected numbers > 0");
        options.harmonics = harmonics;
        options.modes = count;
        options.refine_critical_speeds = refine;
        const ModalOptions modal = modal_options(count, method);
        CampbellRecord out{model, {}, {}};
        {
          py::gil_scoped_release release;
          out.result = campbell(*model, options, modal);
        }
        out.labels = branch_labels(out.result);
        return out;
      },
      py::arg("model"), py::arg("rad_s"), py::arg("harmonics"), py::arg("count"), py::arg("refine"),
      py::arg("method"));
}

void bind_unbalance(py::module_& m) {
  py::class_<UnbalanceRecord>(m, "UnbalanceResult", R"(Steady synchronous unbalance response:
complex amplitudes per speed; phase lags (degrees) behind the reference unbalance.)")
      .def_property_readonly("model",
                             [](const UnbalanceRecord& r) { return mutable_handle(r.model); })
      .def_property_readonly("rad_s",
                             [](const UnbalanceRecord& r) { return to_numpy(r.response.speeds); })
      .def_property_readonly("rpm",
                             [](const UnbalanceRecord& r) { return rpm_of(r.response.speeds); })
      .def_property_readonly("probes",
                             [](const UnbalanceRecord& r) {
                               std::vector<int> ids;
                               for (Index p : r.probes) ids.push_back(node_id(*r.model, p));
                               return ids;
                             })
      .def_readonly("reference_label", &UnbalanceRecord::reference_label)
      .def_readonly("reference_angle", &UnbalanceRecord::reference_angle,
                    "φ_ref (rad): phase lags are read against ωt + φ_ref.")
      .def_property_readonly(
          "speed_ratio", [](const UnbalanceRecord& r) { return r.response.speed_ratio; },
          "r of the unbalances' spool: they excite ω = r Ω (Ω the reference spool's speed), and "
          "the amplitudes are those of e^{iωt}.")
      .def(
          "amplitude",
          [](const UnbalanceRecord& r, int node) {
            const Index p = probe_of(r, node);
            Eigen::MatrixXcd out(static_cast<Index>(r.response.speeds.size()), kDofsPerNode);
            for (std::size_t k = 0; k < r.response.speeds.size(); ++k)
              out.row(static_cast<Index>(k)) =
                  r.response.amplitudes[k].segment<6>(p * kDofsPerNode).transpose();
            return global_dof_columns(r.model->rotor_frame(), out);
          },
          py::arg("node"),
          "(speeds, 6) complex amplitudes at node id: q(t) = Re(Q e^{iωt}), ω = r Ω; length unit, "
          "rad.")
      .def(
          "orbit",
          [](const UnbalanceRecord& r, int node) {
            const Index p = probe_of(r, node);
            std::vector<double> ax, ay, lx, ly, major, minor, whirl;
            for (const ComplexVector& q : r.response.amplitudes) {
              const NodeOrbit o = node_orbit(q, p, r.reference_angle);
              ax.push_back(o.amplitude_x);
              ay.push_back(o.amplitude_y);
              lx.push_back(o.phase_lag_x_deg);
              ly.push_back(o.phase_lag_y_deg);
              major.push_back(o.major_semi_axis);
              minor.push_back(o.minor_semi_axis);
              whirl.push_back(o.whirl_ratio);
            }
            // The orbit is in the rotor's lateral plane: its axes named as the frame names them.
            const RotorFrame& axis = r.model->rotor_frame();
            const std::string gx = axis.axis_name(0), gy = axis.axis_name(1);
            py::dict d;
            d[py::str(fmt::format("amplitude_{}", gx))] = to_numpy(ax);
            d[py::str(fmt::format("amplitude_{}", gy))] = to_numpy(ay);
            d[py::str(fmt::format("phase_lag_{}_deg", gx))] = to_numpy(lx);
            d[py::str(fmt::format("phase_lag_{}_deg", gy))] = to_numpy(ly);
            d["major_semi_axis"] = to_numpy(major);
            d["minor_semi_axis"] = to_numpy(minor);
            d["whirl_ratio"] = to_numpy(whirl);
            return d;
          },
          py::arg("node"),
          "Per speed at node id: amplitudes (length unit) and phase lags (deg) on the rotor's two "
          "lateral axes, named globally (amplitude_x, amplitude_y for a rotor along z; "
          "amplitude_y, amplitude_z along x), orbit semi-axes, whirl ratio.")
      .def(
          "peak",
          [](const UnbalanceRecord& r, int node) {
            const ResponsePeak peak = peak_response(r.response, probe_of(r, node));
            return py::make_tuple(rad_s_to_rpm(peak.speed), peak.major_semi_axis);
          },
          py::arg("node"), "(rpm, major semi-axis) of the largest orbit at node id.")
      .def_property_readonly(
          "supports",
          [](const UnbalanceRecord& r) {
            std::vector<std::string> names;
            for (const SupportLoadPath& s : support_load_paths(*r.model)) names.push_back(s.name);
            return names;
          },
          "The supports' names, in model order.")
      .def(
          "support_load",
          [](const UnbalanceRecord& r, const std::string& name) {
            for (const SupportLoadPath& s : support_load_paths(*r.model)) {
              if (s.name != name) continue;
              Eigen::MatrixXcd out(static_cast<Index>(r.response.speeds.size()), kDofsPerNode);
              for (std::size_t k = 0; k < r.response.speeds.size(); ++k)
                out.row(static_cast<Index>(k)) =
                    support_load_amplitude(s, r.response.amplitudes[k], r.response.frequency(k))
                        .transpose();
              return global_dof_columns(r.model->rotor_frame(), out);
            }
            throw ModelError(fmt::format("the model has no support \"{}\"", name));
          },
          py::arg("name"),
          "(speeds, 6) complex load amplitudes the support transmits: fx fy fz (force unit), "
          "mx my mz (moment unit); f(t) = Re(F e^{iΩt}).")
      .def(
          "supports_csv",
          [](const UnbalanceRecord& r) { return unbalance_supports_csv(report_of(r)); },
          "unbalance_supports.csv of the command line, as text.")
      .def(
          "section_forces",
          [](const UnbalanceRecord& r) {
            const UnbalanceSectionForces all =
                unbalance_section_forces(report_of(r), build_linear_system(*r.model));
            py::list out;
            for (const HarmonicSectionForcesResult& speed : all.per_speed)
              out.append(section_forces_dict(*r.model, speed.elements));
            return out;
          },
          "Per speed, the section forces' complex amplitudes along the shafts, as "
          "StaticResult.section_forces gives them (modal damping's forces left out).")
      .def(
          "section_forces_csv",
          [](const UnbalanceRecord& r) {
            const UnbalanceReport report = report_of(r);
            return unbalance_section_forces_csv(
                report, unbalance_section_forces(report, build_linear_system(*r.model)));
          },
          "unbalance_section_forces.csv of the command line, as text.")
      .def("csv", [](const UnbalanceRecord& r) { return unbalance_csv(report_of(r)); })
      .def(
          "to_csv",
          [](const UnbalanceRecord& r, const std::string& path) {
            write_text(path, unbalance_csv(report_of(r)));
          },
          py::arg("path"), "unbalance.csv of the command line.")
      .def(
          "to_supports_csv",
          [](const UnbalanceRecord& r, const std::string& path) {
            write_text(path, unbalance_supports_csv(report_of(r)));
          },
          py::arg("path"), "unbalance_supports.csv of the command line.")
      .def(
          "save_pictures",
          [](const UnbalanceRecord& r, const std::string& dir) {
            fs::create_directories(dir);
            const UnbalanceReport report = report_of(r);
            py::gil_scoped_release release;
            const std::string title = fmt::format("Unbalance response: {}", r.model->name());
            plot_unbalance_bode(report, title, fs::path(dir) / "unbalance_bode");
            plot_unbalance_polar(report, r.probes.front(), title,
                                 fs::path(dir) / "unbalance_polar");
          },
          py::arg("dir"),
          "The command line's Bode, polar and support-load pictures (gnuplot) into `dir`.");

  m.def(
      "unbalance_response",
      [](const std::shared_ptr<RotorModel>& model, const std::vector<py::dict>& unbalances,
         const std::vector<double>& rad_s, const std::vector<int>& probe_ids) {
        if (unbalances.empty())
          throw InputError({"<Python>", 0, 0}, "unbalances", "give at least one unbalance");
        UnbalanceRecord out{model, {}, {}, 0, {}};
        std::vector<Unbalance> list;
        for (std::size_t i = 0; i < unbalances.size(); ++i) {
          const py::dict& d = unbalances[i];
          const std::string where = fmt::format("unbalances[{}]", i);
          for (const auto& [key, value] : d) {
            const std::string k = py::str(key);
            if (k != "node" && k != "amount" && k != "phase_deg")
              throw InputError({"<Python>", 0, 0}, where + "." + k,
                               "unknown key (expected node, amount, phase_deg)");
          }
          if (!d.contains("node") || !d.contains("amount"))
            throw InputError({"<Python>", 0, 0}, where, "needs node and amount");
          Unbalance u;
          u.node = node_position(*model, d["node"].cast<int>(), where + ".node");
          u.amount = d["amount"].cast<double>();
          if (!(u.amount > 0) || !std::isfinite(u.amount))
            throw InputError({"<Python>", 0, 0}, where + ".amount",
                             "expected a positive amount (turn the phase by 180 deg instead)");
          const double phase_deg = d.contains("phase_deg") ? d["phase_deg"].cast<double>() : 0.0;
          u.phase = phase_deg * std::numbers::pi / 180.0;
          list.push_back(u);
          if (i == 0)
            out.reference_label =
                unbalances.size() == 1
                    ? fmt::format("the unbalance at node {}", node_id(*model, u.node))
                    : fmt::format("the first unbalance (node {}, {:g} deg)",
                                  node_id(*model, u.node), phase_deg);
        }
        out.reference_angle = list.front().phase;
        const auto add_probe = [&](Index p) {
          if (std::find(out.probes.begin(), out.probes.end(), p) == out.probes.end())
            out.probes.push_back(p);
        };
        for (int id : probe_ids) add_probe(node_position(*model, id, "probes"));
        if (probe_ids.empty())
          for (const Unbalance& u : list) add_probe(u.node);
        const std::vector<double> speeds = checked_speeds(rad_s, "rpm");
        py::gil_scoped_release release;
        out.response = unbalance(*model, list, speeds);
        return out;
      },
      py::arg("model"), py::arg("unbalances"), py::arg("rad_s"), py::arg("probes"));
}

FrequencyResponseReport frequency_report(
    const FrequencyRecord& r, const std::vector<std::tuple<int, std::string>>& responses) {
  FrequencyResponseReport report{r.model.get(), &r.response, {}};
  for (std::size_t i = 0; i < responses.size(); ++i) {
    const auto& [node, dof] = responses[i];
    const Index p = node_position(*r.model, node, fmt::format("responses[{}].node", i));
    report.responses.push_back(global_dof(p, dof_kind(*r.model, dof)));
  }
  if (report.responses.empty())
    throw InputError({"<Python>", 0, 0}, "responses", "give at least one (node, dof)");
  return report;
}

void bind_frequency_response(py::module_& m) {
  py::class_<FrequencyRecord>(m, "FrequencyResult", R"(Steady response to harmonic forces of fixed
direction at each excitation frequency, the rotor spinning at one speed: receptances / FRFs.)")
      .def_property_readonly("model",
                             [](const FrequencyRecord& r) { return mutable_handle(r.model); })
      .def_property_readonly(
          "spin_rpm", [](const FrequencyRecord& r) { return rad_s_to_rpm(r.response.spin_speed); })
      .def_property_readonly(
          "frequencies_rad_s",
          [](const FrequencyRecord& r) { return to_numpy(r.response.frequencies); })
      .def_property_readonly("frequencies_hz",
                             [](const FrequencyRecord& r) {
                               std::vector<double> hz;
                               for (double w : r.response.frequencies) hz.push_back(rad_s_to_hz(w));
                               return to_numpy(hz);
                             })
      .def(
          "amplitude",
          [](const FrequencyRecord& r, int node) {
            const Index p = node_position(*r.model, node, "node");
            Eigen::MatrixXcd out(static_cast<Index>(r.response.frequencies.size()), kDofsPerNode);
            for (std::size_t k = 0; k < r.response.frequencies.size(); ++k)
              out.row(static_cast<Index>(k)) =
                  r.response.amplitudes[k].segment<6>(p * kDofsPerNode).transpose();
            return global_dof_columns(r.model->rotor_frame(), out);
          },
          py::arg("node"),
          "(frequencies, 6) complex amplitudes at node id: q(t) = Re(Q e^{iωt}); per unit force, "
          "the "
          "receptance (length/force, rad/moment …).")
      .def(
          "csv",
          [](const FrequencyRecord& r, const std::vector<std::tuple<int, std::string>>& responses) {
            return frequency_response_csv(frequency_report(r, responses));
          },
          py::arg("responses"),
          "frf.csv of the command line for the (node id, dof) responses, as text.")
      .def(
          "save_picture",
          [](const FrequencyRecord& r, const std::vector<std::tuple<int, std::string>>& responses,
             const std::string& dir) {
            fs::create_directories(dir);
            const FrequencyResponseReport report = frequency_report(r, responses);
            py::gil_scoped_release release;
            plot_frequency_response(
                report,
                fmt::format("Frequency response of {} at {:.6g} rpm", r.model->name(),
                            rad_s_to_rpm(r.response.spin_speed)),
                fs::path(dir) / "frf");
          },
          py::arg("responses"), py::arg("dir"),
          "The command line's Bode picture of the responses, frf.png and frf.svg, into `dir`.");

  m.def(
      "frequency_response",
      [](const std::shared_ptr<RotorModel>& model, double spin,
         const std::vector<std::tuple<int, std::string, Complex>>& forces,
         const std::vector<double>& frequencies) {
        checked_speeds({spin}, "rpm");
        checked_speeds(frequencies, "frequencies_hz");
        std::vector<HarmonicForce> list;
        for (std::size_t i = 0; i < forces.size(); ++i) {
          const auto& [node, dof, amplitude] = forces[i];
          const Index p = node_position(*model, node, fmt::format("forces[{}].node", i));
          list.push_back({global_dof(p, dof_kind(*model, dof)), amplitude});
        }
        if (list.empty()) throw InputError({"<Python>", 0, 0}, "forces", "give at least one force");
        FrequencyRecord out{model, {}};
        py::gil_scoped_release release;
        out.response = frequency_response(*model, spin, list, frequencies);
        return out;
      },
      py::arg("model"), py::arg("spin_rad_s"), py::arg("forces"), py::arg("frequencies_rad_s"));
}

void bind_static(py::module_& m) {
  py::class_<StaticRecord>(m, "StaticResult", "A static deflection under gravity and nodal loads.")
      .def_property_readonly("model", [](const StaticRecord& r) { return mutable_handle(r.model); })
      .def_property_readonly(
          "displacement",
          [](const StaticRecord& r) {
            const Index n = static_cast<Index>(r.model->nodes().size());
            Matrix out(n, kDofsPerNode);
            for (Index i = 0; i < n; ++i) out.row(i) = r.q.segment<6>(i * kDofsPerNode).transpose();
            return global_dof_columns(r.model->rotor_frame(), out);
          },
          "(nodes, 6): ux uy uz (length unit), rx ry rz (rad), in model node order.")
      .def_property_readonly(
          "q", [](const StaticRecord& r) { return r.q; },
          "The full DOF vector, in the rotor frame (model.describe_dof names each).")
      .def(
          "section_forces",
          [](const StaticRecord& r) {
            return section_forces_dict(*r.model, static_section_forces(*r.model, r.q, r.gravity));
          },
          "The shear, bending moment, axial force and torque along the shafts (theory.md "
          "§4.6): a dict of element, start_node, end_node, z_start, z_end (positions along the "
          "rotor) and resultants (elements, 2, 6): at each element's start and end, Sx Sy N "
          "(force unit) Mx My T (moment unit) in the rotor frame (its x, y the lateral axes: "
          "the global y, z for a rotor along x), what the part beyond exerts on the part "
          "before.")
      .def(
          "section_forces_csv",
          [](const StaticRecord& r) {
            return static_section_forces_csv(*r.model,
                                             static_section_forces(*r.model, r.q, r.gravity));
          },
          "section_forces.csv of the command line, as text.")
      .def("csv", [](const StaticRecord& r) { return static_csv(*r.model, r.q); })
      .def(
          "to_csv",
          [](const StaticRecord& r, const std::string& path) {
            write_text(path, static_csv(*r.model, r.q));
          },
          py::arg("path"), "static.csv of the command line.");

  m.def(
      "static_deflection",
      [](const std::shared_ptr<RotorModel>& model, const Eigen::Vector3d& gravity,
         const std::vector<std::tuple<int, std::string, double>>& loads) {
        LoadSet set;
        set.gravity = model->rotor_frame().to_rotor_frame(gravity);
        for (std::size_t i = 0; i < loads.size(); ++i) {
          const auto& [node, dof, value] = loads[i];
          const Index p = node_position(*model, node, fmt::format("loads[{}].node", i));
          set.constant.push_back({global_dof(p, dof_kind(*model, dof)), value});
        }
        StaticRecord out{model, {}, set.gravity};
        py::gil_scoped_release release;
        out.q = static_deflection(*model, set);
        return out;
      },
      py::arg("model"), py::arg("gravity"), py::arg("loads"));
}

}  // namespace

void bind_analyses(py::module_& m) {
  bind_mode(m);
  bind_modes(m);
  bind_campbell(m);
  bind_unbalance(m);
  bind_frequency_response(m);
  bind_static(m);
}

}  // namespace rubdyn::python
