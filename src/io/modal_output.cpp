#include "rubdyn/io/modal_output.hpp"

#include <fmt/format.h>
#include <map>

#include "rubdyn/core/units.hpp"

namespace rubdyn {
namespace {

nlohmann::json mode_json(const Mode& m, const std::vector<std::string>& spools, bool with_shape) {
  nlohmann::json j = {
      {"eigenvalue_real_1_per_s", m.eigenvalue.real()},
      {"eigenvalue_imag_rad_s", m.eigenvalue.imag()},
      {"natural_frequency_rad_s", m.natural_frequency},
      {"natural_frequency_hz", rad_s_to_hz(m.natural_frequency)},
      {"damped_frequency_rad_s", m.damped_frequency},
      {"damped_frequency_hz", rad_s_to_hz(m.damped_frequency)},
      {"damping_ratio", m.damping_ratio},
      {"log_decrement",
       std::isfinite(m.log_decrement) ? nlohmann::json(m.log_decrement) : nlohmann::json(nullptr)},
      {"kind", to_string(m.kind)},
      {"whirl", to_string(m.whirl)},
      {"whirl_ratio", m.whirl_ratio},
      {"spool", spool_name(spools, m.spool.spool)},
      {"spool_share", m.spool.share},
      {"energy_share",
       {{"lateral", m.shares.lateral},
        {"axial", m.shares.axial},
        {"torsional", m.shares.torsional}}},
      {"rigid_body", m.rigid_body},
      {"overdamped", m.overdamped},
      {"stable", m.stable},
      {"residual", m.residual},
      {"spurious", m.spurious},
  };
  if (with_shape && m.shape.size() > 0) {
    nlohmann::json shape = nlohmann::json::array();
    for (Index i = 0; i < m.shape.size(); ++i)
      shape.push_back({m.shape[i].real(), m.shape[i].imag()});
    j["shape"] = shape;
  }
  return j;
}

nlohmann::json units_json(const RotorModel& model) {
  const UnitNames u = unit_names(model.units());
  return {{"system", to_string(model.units())},
          {"length", u.length},
          {"force", u.force},
          {"mass", u.mass},
          {"frequency", "rad/s and Hz as the key says"},
          {"speed", "rpm and rad/s as the key says"}};
}

}  // namespace

std::string spool_name(const std::vector<std::string>& spools, int spool) {
  if (spool == kNoSpool || spool >= static_cast<int>(spools.size())) return "none";
  return spools[static_cast<std::size_t>(spool)];
}

std::string mode_flags(const Mode& m, const std::string& separator) {
  std::string f;
  auto add = [&](const char* s) { f += f.empty() ? std::string(s) : separator + s; };
  if (m.rigid_body) add("rigid-body");
  if (m.overdamped) add("overdamped");
  if (!m.stable) add("unstable");
  if (m.spurious) add("spurious");
  return f;
}

std::string modes_csv(const ModalResult& r) {
  std::string out =
      "speed_rpm,speed_rad_s,mode,eigenvalue_real_1_per_s,eigenvalue_imag_rad_s,"
      "natural_frequency_hz,damped_frequency_hz,damping_ratio,log_decrement,kind,whirl,"
      "whirl_ratio,flags,spool,spool_share\n";
  for (std::size_t i = 0; i < r.modes.size(); ++i) {
    const Mode& m = r.modes[i];
    out += fmt::format(
        "{:.10g},{:.10g},{},{:.10g},{:.10g},{:.10g},{:.10g},{:.6g},{},{},{},{:.4f},{},{},{:.4f}\n",
        rad_s_to_rpm(r.speed), r.speed, i + 1, m.eigenvalue.real(), m.eigenvalue.imag(),
        rad_s_to_hz(m.natural_frequency), rad_s_to_hz(m.damped_frequency), m.damping_ratio,
        std::isfinite(m.log_decrement) ? fmt::format("{:.6g}", m.log_decrement) : "",
        to_string(m.kind), to_string(m.whirl), m.whirl_ratio, mode_flags(m, ";"),
        spool_name(r.spool_names, m.spool.spool), m.spool.share);
  }
  return out;
}

nlohmann::json modes_json(const RotorModel& model, const ModalResult& r) {
  nlohmann::json nodes = nlohmann::json::array();
  // Each node's position along the rotor, keyed by the axis it runs along (z' when skew).
  const std::string axial = model.rotor_frame().axis_name(2);
  for (const Node& n : model.nodes()) nodes.push_back({{"id", n.id}, {axial, n.z}});
  // The shapes' six components a node, in the model's (rotor-frame) order, named as the frame
  // names them.
  std::vector<std::string> order;
  for (int d = 0; d < kDofsPerNode; ++d)
    order.push_back(model.rotor_frame().dof_name(static_cast<Dof>(d)));
  nlohmann::json modes = nlohmann::json::array();
  for (const Mode& m : r.modes) modes.push_back(mode_json(m, r.spool_names, true));
  return {
      {"model", model.name()},  {"units", units_json(model)}, {"speed_rpm", rad_s_to_rpm(r.speed)},
      {"speed_rad_s", r.speed}, {"dof_order", order},         {"nodes", nodes},
      {"modes", modes}};
}

std::vector<std::string> branch_labels(const CampbellResult& r) {
  std::map<std::string, int> counts;
  std::vector<std::string> labels;
  for (const CampbellBranch& b : r.branches) {
    const Mode& first = b.points.front();
    const char* prefix = first.rigid_body                ? "R"
                         : b.kind == ModeKind::Axial     ? "A"
                         : b.kind == ModeKind::Torsional ? "T"
                         : b.kind == ModeKind::Coupled   ? "C"
                                                         : "";
    const char* suffix = b.whirl == Whirl::Forward    ? "F"
                         : b.whirl == Whirl::Backward ? "B"
                         : b.whirl == Whirl::Planar   ? "P"
                         : *prefix == '\0'            ? "L"
                                                      : "";
    const std::string key = std::string(prefix) + suffix;
    const int n = ++counts[key];
    labels.push_back(*prefix == '\0' ? fmt::format("{}{}", n, suffix)
                                     : fmt::format("{}{}{}", prefix, n, suffix));
  }
  return labels;
}

std::vector<std::string> spool_names(const CampbellResult& r) {
  std::vector<std::string> names;
  for (const Spool& s : r.spools) names.push_back(s.name);
  return names;
}

std::string campbell_csv(const CampbellResult& r) {
  const auto labels = branch_labels(r);
  std::string out =
      "speed_rpm,speed_rad_s,branch,label,kind,whirl,damped_frequency_hz,natural_frequency_hz,"
      "damping_ratio,tracking_mac,spool\n";
  const std::vector<std::string> spools = spool_names(r);
  for (std::size_t k = 0; k < r.speeds.size(); ++k) {
    for (std::size_t b = 0; b < r.branches.size(); ++b) {
      const Mode& m = r.branches[b].points[k];
      out += fmt::format("{:.10g},{:.10g},{},{},{},{},{:.10g},{:.10g},{:.6g},{:.6f},{}\n",
                         rad_s_to_rpm(r.speeds[k]), r.speeds[k], b + 1, labels[b],
                         to_string(m.kind), to_string(m.whirl), rad_s_to_hz(m.damped_frequency),
                         rad_s_to_hz(m.natural_frequency), m.damping_ratio,
                         r.branches[b].tracking_mac[k], spool_name(spools, m.spool.spool));
    }
  }
  return out;
}

std::string critical_speeds_csv(const CampbellResult& r) {
  const auto labels = branch_labels(r);
  std::string out =
      "speed_rpm,speed_rad_s,harmonic,branch,label,whirl,kind,damping_ratio,refined,spool,"
      "spool_speed_rpm,spool_whirl\n";
  for (const CriticalSpeed& c : r.critical_speeds) {
    const Spool& spool = r.spools.at(static_cast<std::size_t>(c.spool));
    out += fmt::format("{:.10g},{:.10g},{:g},{},{},{},{},{:.6g},{},{},{:.10g},{}\n",
                       rad_s_to_rpm(c.speed), c.speed, c.harmonic, c.branch + 1,
                       labels[static_cast<std::size_t>(c.branch)], to_string(c.whirl),
                       to_string(c.kind), c.damping_ratio, c.refined ? "true" : "false", spool.name,
                       rad_s_to_rpm(spool.speed_ratio * c.speed), to_string(c.spool_whirl));
  }
  return out;
}

nlohmann::json campbell_json(const RotorModel& model, const CampbellResult& r) {
  const auto labels = branch_labels(r);
  const std::vector<std::string> spools = spool_names(r);
  nlohmann::json spool_list = nlohmann::json::array();
  for (const Spool& s : r.spools)
    spool_list.push_back({{"name", s.name}, {"speed_ratio", s.speed_ratio}});
  nlohmann::json speeds_rpm = nlohmann::json::array();
  for (double s : r.speeds) speeds_rpm.push_back(rad_s_to_rpm(s));
  nlohmann::json branches = nlohmann::json::array();
  for (std::size_t b = 0; b < r.branches.size(); ++b) {
    const CampbellBranch& br = r.branches[b];
    nlohmann::json wd = nlohmann::json::array(), zeta = nlohmann::json::array();
    for (const Mode& m : br.points) {
      wd.push_back(m.damped_frequency);
      zeta.push_back(m.damping_ratio);
    }
    branches.push_back({{"branch", b + 1},
                        {"label", labels[b]},
                        {"kind", to_string(br.kind)},
                        {"whirl", to_string(br.whirl)},
                        {"spool", spool_name(spools, br.points.back().spool.spool)},
                        {"damped_frequency_rad_s", wd},
                        {"damping_ratio", zeta},
                        {"tracking_mac", br.tracking_mac}});
  }
  nlohmann::json critical = nlohmann::json::array();
  for (const CriticalSpeed& c : r.critical_speeds) {
    critical.push_back(
        {{"speed_rpm", rad_s_to_rpm(c.speed)},
         {"speed_rad_s", c.speed},
         {"harmonic", c.harmonic},
         {"spool", r.spools.at(static_cast<std::size_t>(c.spool)).name},
         {"spool_speed_rpm",
          rad_s_to_rpm(r.spools.at(static_cast<std::size_t>(c.spool)).speed_ratio * c.speed)},
         {"branch", c.branch + 1},
         {"label", labels[static_cast<std::size_t>(c.branch)]},
         {"whirl", to_string(c.whirl)},
         {"spool_whirl", to_string(c.spool_whirl)},
         {"kind", to_string(c.kind)},
         {"damping_ratio", c.damping_ratio},
         {"refined", c.refined}});
  }
  return {{"model", model.name()},
          {"units", units_json(model)},
          {"speeds_rpm", speeds_rpm},
          {"speeds_rad_s", r.speeds},
          {"harmonics", r.harmonics},
          {"spools", spool_list},
          {"branches", branches},
          {"critical_speeds", critical},
          {"min_tracking_mac", r.min_tracking_mac},
          {"untracked_steps", r.untracked_steps}};
}

}  // namespace rubdyn
