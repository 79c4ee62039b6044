#include "io/detail/nastran_interaction_cards.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <variant>

#include <Eigen/Geometry>

#include "rubdyn/core/error.hpp"

namespace rubdyn::bulk {
namespace {

// A large-field real: 16 columns, 12-13 significant digits without the exponent's letter.
std::string real16(double v) {
  if (!std::isfinite(v)) throw ModelError(fmt::format("{} has no NASTRAN form", v));
  if (v == 0) return fmt::format("{:<16}", "0.");
  for (int digits = 15;; --digits) {
    std::string s = fmt::format("{:.{}E}", v, digits);
    const auto e = s.find('E');
    const int exponent = std::stoi(s.substr(e + 1));
    s = s.substr(0, e) + (exponent < 0 ? "-" : "+") + std::to_string(std::abs(exponent));
    if (s.size() <= 16) return fmt::format("{:<16}", s);
  }
}
std::string int16(long long v) { return fmt::format("{:<16d}", v); }
std::string text16(const std::string& s) { return fmt::format("{:<16}", s); }

// A large-field card: its name and fields 1 … n, four a line, '*' continuations.
std::string card(const std::string& name, const std::vector<std::string>& fields) {
  std::string out = fmt::format("{:<8}", name + "*");
  for (std::size_t k = 0; k < fields.size(); ++k) {
    if (k > 0 && k % 4 == 0) out += "\n*       ";
    out += fields[k].empty() ? std::string(16, ' ') : fields[k];
  }
  return out + "\n";
}

class Writer {
 public:
  Writer(const RotorModel& model, int first_element) : model_(model), element_(first_element) {
    for (const Node& n : model.nodes()) next_grid_ = std::max(next_grid_, n.id + 1);
  }

  InteractionCards run(const std::vector<InteractionSpec>& interactions) {
    for (const InteractionSpec& s : interactions) {
      if (!s.casing_ring.empty())
        throw ModelError(
            fmt::format("interaction \"{}\": a flexible casing ring has no NASTRAN "
                        "card: give its casing node",
                        s.name));
      if (const auto* g = std::get_if<GapElementParameters>(&s.parameters)) {
        gap(s, *g);
      } else if (const auto* r = std::get_if<RadialGapParameters>(&s.parameters)) {
        radial_gap(s, *r);
      } else {
        throw ModelError(fmt::format(
            "interaction \"{}\": a {} has no NASTRAN card (CGAP and NLRGAP hold gap elements and "
            "radial gaps)",
            s.name, interaction_type(s.parameters)));
      }
    }
    if (radial_gaps_) out_.case_control = fmt::format("NONLINEAR = {}\n", kNonlinearSet);
    return std::move(out_);
  }

 private:
  static constexpr int kNonlinearSet = 1;

  // The housing grid: the case node, else a new grid at the node, clamped (a rigid casing).
  int housing(const InteractionSpec& s) {
    if (s.case_node) return *s.case_node;
    const Node& n = model_.nodes()[static_cast<std::size_t>(model_.node_index(s.node))];
    const Eigen::Vector3d p = to_global(model_.rotor_axis(), Eigen::Vector3d(n.x, n.y, n.z));
    const int id = next_grid_++;
    out_.bulk += fmt::format("$ the rigid casing of \"{}\"\n", s.name);
    out_.bulk += card("GRID", {int16(id), "", real16(p.x()), real16(p.y()), real16(p.z())});
    out_.clamped.push_back(id);
    return id;
  }

  void gap(const InteractionSpec& s, const GapElementParameters& g) {
    // CORD2R through the origin: its x is the gap's axis (global), its z any normal to it.
    const Eigen::Vector3d x = to_global(model_.rotor_axis(), g.direction.normalized());
    Eigen::Vector3d z = x.unitOrthogonal();
    const int cid = ++systems_, eid = element_++;
    out_.bulk += fmt::format("$ gap element \"{}\"\n", s.name);
    out_.bulk +=
        card("CORD2R", {int16(cid), "", real16(0), real16(0), real16(0), real16(z.x()),
                        real16(z.y()), real16(z.z()), real16(x.x()), real16(x.y()), real16(x.z())});
    const int gb = housing(s);
    out_.bulk +=
        card("CGAP", {int16(eid), int16(eid), int16(s.node), int16(gb), "", "", "", int16(cid)});
    out_.bulk += card("PGAP", {int16(eid), real16(g.opening), "", real16(g.closed_stiffness),
                               real16(g.open_stiffness)});
  }

  void radial_gap(const InteractionSpec& s, const RadialGapParameters& p) {
    const auto refuse = [&](const std::string& what) {
      throw ModelError(fmt::format("interaction \"{}\": NLRGAP has no field for {}", s.name, what));
    };
    if (!p.force_table && p.exponent != 1) refuse("a contact law k δ^e with e != 1");
    if (p.contact_damping != 0) refuse("contact damping");
    if (p.slip != RadialGapParameters::Slip::Spin) refuse("friction against the surface slip");
    if (!p.casing_offset.isZero(0.0)) refuse("a casing offset");
    if (!p.profile.round()) refuse("an out-of-round casing");
    if (p.wear.law != RubStripParameters::Law::None) refuse("a wearing rub strip");
    const int gb = housing(s);
    const int k = ++tables_, g = ++tables_, u = ++tables_;
    out_.bulk += fmt::format("$ radial gap \"{}\"\n", s.name);
    const RotorAxis a = model_.rotor_axis();
    const std::string plane = a == RotorAxis::X ? "YZ" : a == RotorAxis::Y ? "ZX" : "XY";
    out_.bulk +=
        card("NLRGAP", {int16(kNonlinearSet), int16(s.node), int16(gb), text16(plane),
                        int16(p.force_table ? -k : k), int16(g), int16(u), real16(p.radius)});
    if (p.force_table)
      table(k, p.force_table->knots(), p.force_table->values(), extended(*p.force_table));
    else
      table(k, {0.0}, {p.stiffness}, false);
    table(g, {0.0}, {p.clearance}, false);
    // NASTRAN extends a table's first segment back too: from t = 0 it holds its first value.
    std::vector<double> t = p.friction.knots(), mu = p.friction.values();
    if (t.front() > 0) {
      t.insert(t.begin(), 0.0);
      mu.insert(mu.begin(), mu.front());
    }
    table(u, t, mu, extended(p.friction));
    radial_gaps_ = true;
  }

  // EXTRAP 0 extends a table along its end segments, 1 holds its ends.
  static bool extended(const PiecewiseLinear& f) {
    const std::vector<double>& x = f.knots();
    return x.size() > 1 && f.slope(x.back() + 1.0) != 0.0;
  }

  void table(int id, const std::vector<double>& x, const std::vector<double>& y, bool extend) {
    std::vector<std::string> fields = {
        int16(id), text16("LINEAR"), text16("LINEAR"), int16(extend ? 0 : 1), "", "", "", ""};
    for (std::size_t i = 0; i < x.size(); ++i) {
      fields.push_back(real16(x[i]));
      fields.push_back(real16(y[i]));
    }
    fields.push_back(text16("ENDT"));
    out_.bulk += card("TABLED1", fields);
  }

  const RotorModel& model_;
  int element_;
  int next_grid_ = 1;
  int systems_ = 0, tables_ = 0;
  bool radial_gaps_ = false;
  InteractionCards out_;
};

}  // namespace

InteractionCards interaction_cards(const RotorModel& model,
                                   const std::vector<InteractionSpec>& interactions,
                                   int first_element) {
  return Writer(model, first_element).run(interactions);
}

}  // namespace rubdyn::bulk
