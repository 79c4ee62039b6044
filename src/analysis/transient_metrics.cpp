#include "rubdyn/analysis/transient_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace rubdyn {

std::vector<ProbePeak> probe_peaks(const RotorModel& model, const TransientResult& r) {
  std::vector<ProbePeak> peaks;
  for (std::size_t p = 0; p < r.probe_nodes.size(); ++p) {
    ProbePeak peak{model.nodes()[static_cast<std::size_t>(r.probe_nodes[p])].id, 0, 0};
    const Matrix& d = r.probe_displacement[p];
    for (Index k = 0; k < d.rows(); ++k) {
      const double radial = std::hypot(d(k, 0), d(k, 1));
      if (radial > peak.radial) peak = {peak.node_id, radial, r.time[static_cast<std::size_t>(k)]};
    }
    peaks.push_back(peak);
  }
  return peaks;
}

InteractionPeaks interaction_peaks(const InteractionHistory& h) {
  InteractionPeaks out;
  std::size_t in_contact = 0;
  for (std::size_t k = 0; k < h.contacts.size(); ++k) {
    const auto row = static_cast<Index>(k);
    out.max_in_plane_force =
        std::max(out.max_in_plane_force, std::hypot(h.load(row, 0), h.load(row, 1)));
    out.max_penetration = std::max(out.max_penetration, h.max_penetration[k]);
    out.max_contacts = std::max(out.max_contacts, h.contacts[k]);
    in_contact += h.contacts[k] > 0 ? 1 : 0;
  }
  if (!h.contacts.empty())
    out.share_of_rows_in_contact =
        static_cast<double>(in_contact) / static_cast<double>(h.contacts.size());
  out.rub_work = h.work.empty() ? 0.0 : h.work.back();
  return out;
}

namespace {

// Σ contacts / Σ contact points at each recorded time, averaged over the recorded span.
double contact_share(const TransientResult& r) {
  int points = 0;
  for (const auto& h : r.interactions) points += h.contact_points;
  if (points == 0 || r.time.empty()) return 0.0;
  std::vector<double> share(r.time.size(), 0.0);
  for (const auto& h : r.interactions)
    for (std::size_t k = 0; k < h.contacts.size() && k < share.size(); ++k)
      share[k] += static_cast<double>(h.contacts[k]) / points;
  const double span = r.time.back() - r.time.front();
  if (r.time.size() == 1 || !(span > 0)) return share.front();
  double integral = 0;
  for (std::size_t k = 1; k < r.time.size(); ++k)
    integral += 0.5 * (share[k] + share[k - 1]) * (r.time[k] - r.time[k - 1]);
  return integral / span;
}

}  // namespace

TransientMetrics transient_metrics(const RotorModel& model, const TransientResult& r) {
  TransientMetrics m;
  bool first = true;
  for (const ProbePeak& p : probe_peaks(model, r))
    if (first || p.radial > m.max_radial_displacement) {
      m.max_radial_displacement = p.radial;
      m.max_radial_node = p.node_id;
      m.time_of_max_radial = p.time;
      first = false;
    }
  for (const auto& h : r.interactions) {
    const InteractionPeaks peaks = interaction_peaks(h);
    m.max_contact_force = std::max(m.max_contact_force, peaks.max_in_plane_force);
    m.max_penetration = std::max(m.max_penetration, peaks.max_penetration);
    m.rub_work += peaks.rub_work;
  }
  for (const SupportLoadHistory& s : r.supports)
    for (Index k = 0; k < s.load.rows(); ++k) {
      const double radial = std::hypot(s.load(k, 0), s.load(k, 1));
      if (radial > m.max_support_force) {
        m.max_support_force = radial;
        m.max_support_force_node = model.nodes()[static_cast<std::size_t>(s.node)].id;
        m.time_of_max_support_force = r.time[static_cast<std::size_t>(k)];
      }
      m.max_support_axial_force = std::max(m.max_support_axial_force, std::abs(s.load(k, 2)));
      m.max_support_moment = std::max(m.max_support_moment, std::hypot(s.load(k, 3), s.load(k, 4)));
    }
  m.contact_share = contact_share(r);
  m.status = r.status;
  m.final_time = r.final_state.time;
  m.steps = r.stats.steps;
  m.newton_iterations = r.stats.newton_iterations;
  m.wall_time = r.wall_time;
  return m;
}

}  // namespace rubdyn
