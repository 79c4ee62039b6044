#include "rubdyn/io/model_reader.hpp"

#include <fmt/format.h>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "io/detail/bulk_data.hpp"
#include "io/detail/dmig.hpp"
#include "io/detail/model_tables.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/elements/matrix_element.hpp"
#include "rubdyn/elements/node_mass.hpp"
#include "rubdyn/elements/point_mass.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/scalar_spring.hpp"
#include "rubdyn/elements/spin_inertia.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace fs = std::filesystem;
namespace {

struct NodeTable {
  RotorFrame axis;  // the file's global frame → the model's rotor frame
  std::vector<Node> nodes;
  std::map<int, Index> index_of;
  std::vector<SourceLocation> locations;  // of each [[node]] table, for later errors
};

struct SpoolTable {
  std::vector<Spool> spools;  // empty: the whole model is one spool
  std::vector<int> node_spool;
};

UnitSystem read_units(TableReader& root) {
  TableReader units = root.table("units");
  const std::string system = units.choice("system", {"in-lbf-s", "SI"});
  units.finish();
  return system == "SI" ? UnitSystem::SI : UnitSystem::InLbfS;
}

std::map<std::string, Material> read_materials(TableReader& root, UnitSystem units) {
  std::map<std::string, Material> out;
  for (TableReader t : root.table_array("material")) {
    Material m;
    m.name = t.string("name");
    if (out.count(m.name)) t.fail("name", fmt::format("material \"{}\" is defined twice", m.name));
    m.youngs_modulus = t.number("E", Check::Positive);
    const bool has_nu = t.has("nu"), has_g = t.has("G");
    if (has_nu == has_g) t.fail_here("give exactly one of 'nu' (Poisson's ratio) and 'G'");
    if (has_nu) {
      const double nu = t.number("nu");
      if (!(nu > -1.0 && nu < 0.5)) t.fail("nu", fmt::format("expected -1 < nu < 0.5, got {}", nu));
      m.shear_modulus = m.youngs_modulus / (2.0 * (1.0 + nu));
    } else {
      m.shear_modulus = t.number("G", Check::Positive);
    }
    const bool has_rho = t.has("rho"), has_lbm = t.has("rho_lbm_per_in3");
    if (has_rho == has_lbm)
      t.fail_here("give exactly one of 'rho' (consistent density unit) and 'rho_lbm_per_in3'");
    if (has_rho) {
      m.density = t.number("rho", Check::NonNegative);  // 0: a massless shaft (Laval, Jeffcott)
    } else {
      if (units != UnitSystem::InLbfS)
        t.fail("rho_lbm_per_in3", "lbm/in^3 is accepted only in an in-lbf-s model");
      m.density = t.number("rho_lbm_per_in3", Check::NonNegative) / kGcInPerS2;
    }
    t.finish();
    out.emplace(m.name, m);
  }
  return out;
}

// The direction the rotor runs in (`rotor_axis`: a global axis "x", "y" or "z", z when absent, or
// a global direction [x, y, z]): the model is made in the rotor's frame, and the file's
// positions, directions and DOF names are global (a skew frame's DOFs are named primed).
RotorFrame read_rotor_axis(TableReader& root) {
  if (!root.has("rotor_axis")) return RotorAxis::Z;
  if (root.is_string("rotor_axis"))
    return *parse_rotor_axis(root.choice("rotor_axis", {"x", "y", "z"}));
  const std::vector<double> v = root.number_list("rotor_axis");
  if (v.size() != 3)
    root.fail("rotor_axis", "expected \"x\", \"y\", \"z\" or a direction [x, y, z]");
  const auto frame = RotorFrame::along(Vector3(v[0], v[1], v[2]));
  if (!frame) root.fail("rotor_axis", "expected a direction [x, y, z] that is not zero");
  return *frame;
}

NodeTable read_nodes(TableReader& root, const RotorFrame& axis) {
  NodeTable table;
  table.axis = axis;
  const std::string axial = axis.aligned() ? axis.name() : "x, y or z";
  std::vector<TableReader> items = root.table_array("node");
  if (items.empty())
    root.fail("node", fmt::format("missing: the model needs [[node]] entries (id, {})", axial));
  for (TableReader& t : items) {
    const int id = t.integer("id");
    // The coordinate along the rotor is required; the other two place a node of the structure
    // off the rotor axis.
    const std::optional<double> given[] = {t.optional_number("x"), t.optional_number("y"),
                                           t.optional_number("z")};
    // Along a skew rotor axis any coordinate places a node along it.
    int along = -1;
    for (int k = 0; k < 3; ++k)
      if (axis.aligned() && axis.axis()[k] == 1.0) along = k;
    const bool placed = along >= 0 ? given[along].has_value() : given[0] || given[1] || given[2];
    if (!placed)
      t.fail_here(fmt::format("missing '{}': a node's position along the rotor (rotor_axis = {})",
                              axial, axis.name()));
    const Vector3 global(given[0].value_or(0.0), given[1].value_or(0.0), given[2].value_or(0.0));
    const Vector3 p = axis.to_rotor_frame(global);
    if (table.index_of.count(id)) t.fail("id", fmt::format("node {} is defined twice", id));
    table.index_of[id] = static_cast<Index>(table.nodes.size());
    table.nodes.push_back({id, p.z(), p.x(), p.y()});
    table.locations.push_back(t.location());
    t.finish();
  }
  return table;
}

Index node_ref(TableReader& t, std::string_view key, int id, const NodeTable& nodes) {
  const auto it = nodes.index_of.find(id);
  if (it == nodes.index_of.end()) t.fail(key, fmt::format("node {} is not defined", id));
  return it->second;
}

// The spools, read before the elements so that a shaft across two spools is reported at its
// own table.
SpoolTable read_spools(TableReader& root, const NodeTable& nodes) {
  SpoolTable table;
  table.node_spool.assign(nodes.nodes.size(), kNoSpool);
  for (TableReader t : root.table_array("spool")) {
    Spool spool;
    spool.name = t.string("name");
    for (const Spool& other : table.spools)
      if (other.name == spool.name)
        t.fail("name", fmt::format("spool \"{}\" is defined twice", spool.name));
    const bool reference = table.spools.empty();
    spool.speed_ratio = t.optional_number("speed_ratio").value_or(1.0);
    if (reference && spool.speed_ratio != 1.0)
      t.fail("speed_ratio",
             fmt::format("the first spool is the reference: its speed ratio is 1, got {}",
                         spool.speed_ratio));
    if (!std::isfinite(spool.speed_ratio) || spool.speed_ratio == 0.0)
      t.fail("speed_ratio", fmt::format("expected a speed ratio other than 0 (negative: "
                                        "counter-rotating), got {}",
                                        spool.speed_ratio));
    if (!reference && !t.has("speed_ratio"))
      t.fail_here(fmt::format("spool \"{}\": give its speed_ratio to the reference spool \"{}\"",
                              spool.name, table.spools.front().name));
    const std::vector<int> ids = t.integer_list("nodes");
    if (ids.empty()) t.fail("nodes", "expected at least one node");
    for (const int id : ids) {
      const Index n = node_ref(t, "nodes", id, nodes);
      int& owner = table.node_spool[static_cast<std::size_t>(n)];
      const int self = static_cast<int>(table.spools.size());  // this spool, not yet stored
      if (owner == self) t.fail("nodes", fmt::format("node {} is listed twice", id));
      if (owner != kNoSpool)
        t.fail("nodes", fmt::format("node {} is already on spool \"{}\"", id,
                                    table.spools[static_cast<std::size_t>(owner)].name));
      owner = self;
      spool.nodes.push_back(n);
    }
    t.finish();
    table.spools.push_back(std::move(spool));
  }
  if (table.spools.empty()) table.node_spool.assign(nodes.nodes.size(), 0);
  return table;
}

// Finite inputs can still give an element infinite or NaN matrices (E = 1e308, G = 1e-300): that
// is an error at the element's table, not a "singular" matrix later.
void check_element(const TableReader& t, const Element& element, const NodeTable& nodes) {
  try {
    check_element_matrices(element, nodes.nodes);
  } catch (const ModelError& e) {
    t.fail_here(e.what());
  }
}

// The node ids of a [[shaft]] or [[beam]]: a chain of at least two.
std::vector<int> read_chain(TableReader& t) {
  std::vector<int> ids = t.integer_list("nodes");
  if (ids.size() < 2) t.fail("nodes", "expected at least two nodes");
  return ids;
}

// The material a [[shaft]] or [[beam]] names.
std::map<std::string, Material>::const_iterator read_material_ref(
    TableReader& t, const std::map<std::string, Material>& materials) {
  const std::string name = t.string("material");
  const auto mat = materials.find(name);
  if (mat == materials.end())
    t.fail("material", fmt::format("material \"{}\" is not defined", name));
  return mat;
}

// A [[shaft]]'s own damping, beyond the model's [damping]: `damping = { model = "rayleigh",
// alpha, beta }` or `{ model = "structural", g }` (the model's reference frequency).
ShaftDamping read_shaft_damping(TableReader& shaft) {
  ShaftDamping d;
  std::optional<TableReader> t = shaft.optional_table("damping");
  if (!t) return d;
  if (t->choice("model", {"rayleigh", "structural"}) == "rayleigh") {
    d.alpha = t->number("alpha", Check::NonNegative);
    d.beta = t->number("beta", Check::NonNegative);
  } else {
    d.loss_factor = t->number("g", Check::NonNegative);
  }
  t->finish();
  return d;
}

void read_shafts(TableReader& root, const NodeTable& nodes, const SpoolTable& spools,
                 const std::map<std::string, Material>& materials,
                 std::vector<std::shared_ptr<const Element>>& out, std::set<Index>& on_shaft) {
  const auto spool_name = [&](Index n) {
    const int s = spools.node_spool[static_cast<std::size_t>(n)];
    return s == kNoSpool
               ? std::string("no spool")
               : fmt::format("spool \"{}\"", spools.spools[static_cast<std::size_t>(s)].name);
  };
  for (TableReader t : root.table_array("shaft")) {
    const std::vector<int> ids = read_chain(t);
    const auto mat = read_material_ref(t, materials);
    ShaftSection s;
    s.outer_diameter = t.number("outer_diameter", Check::Positive);
    s.inner_diameter = t.optional_number("inner_diameter", Check::NonNegative).value_or(0.0);
    if (s.inner_diameter >= s.outer_diameter)
      t.fail("inner_diameter", fmt::format("expected inner_diameter < outer_diameter ({}), got {}",
                                           s.outer_diameter, s.inner_diameter));
    std::optional<double> kappa = cowper_shear_coefficient(s, mat->second.poisson_ratio());
    if (t.is_string("shear")) {
      if (t.choice("shear", {"cowper", "none"}) == "none") kappa.reset();
    } else if (t.has("shear")) {
      kappa = t.number("shear", Check::Positive);
    }
    const bool rotary_inertia = t.optional_boolean("rotary_inertia").value_or(true);
    const ShaftDamping damping = read_shaft_damping(t);
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
      const Index a = node_ref(t, "nodes", ids[i], nodes);
      const Index b = node_ref(t, "nodes", ids[i + 1], nodes);
      const double length = std::abs(nodes.nodes[b].z - nodes.nodes[a].z);
      // Along a skew axis global positions cannot be exact: one line to 1e-6 of the node's
      // distance from the origin (a deck's 8-character fields, a typed direction's digits).
      const Node &na = nodes.nodes[a], &nb = nodes.nodes[b];
      const double scale =
          nodes.axis.is_skew()
              ? 1e-6 * std::max({1.0, std::abs(na.z), std::abs(nb.z), std::hypot(na.x, na.y)})
              : 0.0;
      if (std::abs(na.x - nb.x) > scale || std::abs(na.y - nb.y) > scale)
        t.fail("nodes",
               fmt::format("nodes {} and {} are not on one line along the rotor axis ({}): "
                           "a shaft runs along it (the structure's beams in other "
                           "directions are [[beam]])",
                           ids[i], ids[i + 1], nodes.axis.name()));
      if (!(length > 0))
        t.fail("nodes", fmt::format("nodes {} and {} are at the same {}: zero-length element",
                                    ids[i], ids[i + 1], nodes.axis.name()));
      if (spools.node_spool[static_cast<std::size_t>(a)] !=
          spools.node_spool[static_cast<std::size_t>(b)])
        t.fail("nodes", fmt::format("node {} is on {} and node {} on {}: a shaft turns with one "
                                    "spool (join two spools by a [[support]] between their "
                                    "nodes: an intershaft bearing)",
                                    ids[i], spool_name(a), ids[i + 1], spool_name(b)));
      // Elements run from the lower to the higher z so that the local axis is +z.
      const bool forward = nodes.nodes[b].z > nodes.nodes[a].z;
      out.push_back(std::make_shared<TimoshenkoShaft>(forward ? a : b, forward ? b : a, length, s,
                                                      mat->second, kappa, rotary_inertia, damping));
      check_element(t, *out.back(), nodes);
      on_shaft.insert(a);
      on_shaft.insert(b);
    }
    t.finish();
  }
}

// A disk's mass and inertias, or its geometry (material, width, diameters) to compute them from.
DiskProperties read_disk_properties(TableReader& t,
                                    const std::map<std::string, Material>& materials) {
  const bool inertias = t.has("mass") || t.has("polar_inertia") || t.has("diametral_inertia");
  const bool geometry =
      t.has("material") || t.has("width") || t.has("outer_diameter") || t.has("inner_diameter");
  if (inertias && geometry)
    t.fail(t.has("material") ? "material" : "width",
           "give the disk's mass, polar_inertia and diametral_inertia, or its material, width "
           "and diameters, not both");
  DiskProperties p;
  if (!geometry) {
    p.mass = t.number("mass", Check::NonNegative);
    p.polar_inertia = t.number("polar_inertia", Check::NonNegative);
    p.diametral_inertia = t.number("diametral_inertia", Check::NonNegative);
    return p;
  }
  const auto mat = read_material_ref(t, materials);
  const double width = t.number("width", Check::Positive);
  const double outer = t.number("outer_diameter", Check::Positive);
  const double inner = t.optional_number("inner_diameter", Check::NonNegative).value_or(0.0);
  if (inner >= outer)
    t.fail("inner_diameter",
           fmt::format("expected inner_diameter < outer_diameter ({}), got {}", outer, inner));
  return disk_from_geometry(mat->second.density, width, outer, inner);
}

void read_disks(TableReader& root, const NodeTable& nodes,
                const std::map<std::string, Material>& materials,
                std::vector<std::shared_ptr<const Element>>& out, std::set<Index>& massive) {
  for (TableReader t : root.table_array("disk")) {
    const Index n = node_ref(t, "node", t.integer("node"), nodes);
    const DiskProperties p = read_disk_properties(t, materials);
    t.finish();
    out.push_back(std::make_shared<RigidDisk>(n, p));
    check_element(t, *out.back(), nodes);
    if (p.mass > 0 && p.polar_inertia > 0 && p.diametral_inertia > 0) massive.insert(n);
  }
}

void read_point_masses(TableReader& root, const NodeTable& nodes,
                       std::vector<std::shared_ptr<const Element>>& out) {
  for (TableReader t : root.table_array("point_mass")) {
    const Index n = node_ref(t, "node", t.integer("node"), nodes);
    PointMassProperties p;
    if (t.has("mass")) {
      if (t.has("mass_x") || t.has("mass_y") || t.has("mass_z"))
        t.fail("mass", "give either 'mass' or 'mass_x', 'mass_y', 'mass_z', not both");
      p.mass_x = p.mass_y = p.mass_z = t.number("mass", Check::NonNegative);
    } else {
      // Global components: the diagonal of the translations' mass in the global frame, which is
      // Rᵀ diag(m) R in the rotor frame. An aligned turn keeps it diagonal (a permutation).
      const Vector3 global(t.number("mass_x", Check::NonNegative),
                           t.number("mass_y", Check::NonNegative),
                           t.number("mass_z", Check::NonNegative));
      const Eigen::Matrix3d& r = nodes.axis.rotation();
      Eigen::Matrix3d turned = r.transpose() * global.asDiagonal() * r;
      turned = 0.5 * (turned + turned.transpose()).eval();  // symmetric to the last bit
      if (nodes.axis.is_skew() && (global.array() != global.x()).any()) {
        t.finish();
        Matrix6 m = Matrix6::Zero();
        m.topLeftCorner<3, 3>() = turned;
        out.push_back(std::make_shared<NodeMass>(n, m));
        check_element(t, *out.back(), nodes);
        continue;
      }
      p.mass_x = turned(0, 0);
      p.mass_y = turned(1, 1);
      p.mass_z = turned(2, 2);
    }
    t.finish();
    out.push_back(std::make_shared<PointMass>(n, p));
    check_element(t, *out.back(), nodes);
  }
}

// Gyroscopic terms of a node whose inertia other tables hold (a NASTRAN rotor's CONM2s).
void read_spin_inertias(TableReader& root, const NodeTable& nodes,
                        std::vector<std::shared_ptr<const Element>>& out) {
  for (TableReader t : root.table_array("spin_inertia")) {
    const Index n = node_ref(t, "node", t.integer("node"), nodes);
    const double ip = t.number("polar_inertia", Check::NonNegative);
    t.finish();
    out.push_back(std::make_shared<SpinInertia>(n, ip));
  }
}

// Coefficient keys of a support: (row, column) in the 6×6 block on ux, uy, uz, rx, ry, rz.
struct CoefficientKey {
  std::string_view suffix;
  int row, col;
};
constexpr CoefficientKey kSupportKeys[] = {{"xx", 0, 0},  {"yy", 1, 1}, {"xy", 0, 1}, {"yx", 1, 0},
                                           {"zz", 2, 2},  {"rx", 3, 3}, {"ry", 4, 4}, {"rxy", 3, 4},
                                           {"ryx", 4, 3}, {"rz", 5, 5}};

void read_supports(TableReader& root, const NodeTable& nodes,
                   std::vector<std::shared_ptr<const Element>>& out) {
  std::set<std::string> names;
  for (TableReader t : root.table_array("support")) {
    // The name labels the support's load in CSV columns and HDF5 groups.
    const std::string name = t.optional_string("name").value_or("");
    if (!name.empty() &&
        name.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                               "0123456789_-") != std::string::npos)
      t.fail("name", fmt::format("\"{}\": use letters, digits, '_' and '-' only", name));
    if (!name.empty() && !names.insert(name).second)
      t.fail("name", fmt::format("support \"{}\" is defined twice", name));
    // With `speed_rpm`, a coefficient is one number for every speed or an array of one per
    // speed (a bearing's tables, as ROSS takes them).
    SupportSpeedTable table;
    if (t.has("speed_rpm")) {
      for (double rpm : t.number_list("speed_rpm", Check::NonNegative))
        table.speeds.push_back(rpm_to_rad_s(rpm));
      for (std::size_t i = 1; i < table.speeds.size(); ++i)
        if (!(table.speeds[i] > table.speeds[i - 1]))
          t.fail("speed_rpm", "speeds must be strictly ascending");
      if (table.speeds.empty()) t.fail("speed_rpm", "expected at least one speed");
    }
    const std::size_t speeds = std::max<std::size_t>(1, table.speeds.size());
    table.coefficients.assign(speeds, SupportCoefficients{});
    bool any = false;
    for (const auto& key : kSupportKeys) {
      for (const char kind : {'k', 'c'}) {
        const std::string name = fmt::format("{}{}", kind, key.suffix);
        std::vector<double> values;
        if (t.is_array(name)) {
          if (table.speeds.empty())
            t.fail(name, "one value per speed needs the speeds: give 'speed_rpm' too");
          values = t.number_list(name);
          if (values.size() != speeds)
            t.fail(name, fmt::format("expected {} values, one per speed in 'speed_rpm'", speeds));
        } else if (auto v = t.optional_number(name)) {
          values.assign(speeds, *v);
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
          SupportCoefficients& c = table.coefficients[i];
          (kind == 'k' ? c.stiffness : c.damping)(key.row, key.col) = values[i];
          any = true;
          if (key.row == key.col && values[i] < 0)
            t.fail(name, fmt::format("expected a number >= 0, got {}", values[i]));
        }
      }
    }
    // Or the whole 6 × 6 matrices on the rotor frame's ux … rz: a spring whose couplings no key
    // holds (a deck's CBUSH turned into a skew rotor frame).
    for (const char* key : {"stiffness", "damping"}) {
      if (!t.has(key)) continue;
      if (any)
        t.fail(key,
               "give the coefficient keys (kxx, ...) or the 6 x 6 stiffness and damping, "
               "not both");
      if (!table.speeds.empty()) t.fail(key, "a 6 x 6 matrix holds no speed table: give keys");
      const std::vector<std::vector<double>> rows = t.number_rows(key, 6, 6);
      SupportCoefficients& c = table.coefficients[0];
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j)
          (key[0] == 's' ? c.stiffness : c.damping)(i, j) =
              rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        if (rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(i)] < 0)
          t.fail(key, fmt::format("diagonal entry {} is negative", i + 1));
      }
    }
    if (t.has("stiffness") || t.has("damping")) any = true;
    if (!any) t.fail_here("a support needs at least one coefficient (kxx, kyy, cxx, ...)");
    const bool has_node = t.has("node"), has_nodes = t.has("nodes");
    if (has_node == has_nodes)
      t.fail_here("give 'node' (support to ground) or 'nodes' = [a, b] (between two nodes)");
    std::vector<Index> ends;
    if (has_node) {
      ends.push_back(node_ref(t, "node", t.integer("node"), nodes));
    } else {
      const std::vector<int> ids = t.integer_list("nodes");
      if (ids.size() != 2 || ids[0] == ids[1]) t.fail("nodes", "expected two different nodes");
      ends = {node_ref(t, "nodes", ids[0], nodes), node_ref(t, "nodes", ids[1], nodes)};
    }
    std::shared_ptr<SpringDamper> support =
        !table.speeds.empty() ? std::make_shared<SpringDamper>(ends, std::move(table), name)
        : ends.size() == 1
            ? std::make_shared<SpringDamper>(ends[0], table.coefficients[0], name)
            : std::make_shared<SpringDamper>(ends[0], ends[1], table.coefficients[0], name);
    // Between two nodes, the spring may act at a point of its own (global), rigid arms carrying
    // the nodes' motion to it (a NASTRAN CBUSH between grids apart).
    if (t.has("spring_point")) {
      if (ends.size() != 2) t.fail("spring_point", "belongs to a support between two nodes");
      const std::vector<double> v = t.number_list("spring_point");
      if (v.size() != 3) t.fail("spring_point", "expected [x, y, z] (length)");
      const Vector3 point = nodes.axis.to_rotor_frame(Vector3(v[0], v[1], v[2]));
      const auto at = [&](Index n) {
        const Node& node = nodes.nodes[static_cast<std::size_t>(n)];
        return Vector3(node.x, node.y, node.z);
      };
      try {
        support->set_arms(point - at(ends[0]), point - at(ends[1]));
      } catch (const ModelError& e) {
        t.fail("spring_point", e.what());
      }
    }
    // A load-reduction device: `fuse_load`, with `fuse_residual` and `fuse_time`.
    if (t.has("fuse_load")) {
      SupportFuse fuse;
      fuse.load = t.number("fuse_load", Check::Positive);
      fuse.residual = t.optional_number("fuse_residual", Check::NonNegative).value_or(0.0);
      if (!(fuse.residual < 1))
        t.fail("fuse_residual", fmt::format("expected a share below 1, got {}", fuse.residual));
      fuse.time = t.optional_number("fuse_time", Check::NonNegative).value_or(0.0);
      try {
        support->set_fuse(fuse);
      } catch (const ModelError& e) {
        t.fail("fuse_load", e.what());
      }
    } else {
      for (const char* key : {"fuse_residual", "fuse_time"})
        if (t.has(key)) t.fail(key, "belongs to a fuse: give 'fuse_load' too");
    }
    out.push_back(std::move(support));
    check_element(t, *out.back(), nodes);
    t.finish();
  }
}

Vector3 position(const Node& n) { return {n.x, n.y, n.z}; }

// A DOF name (global in an aligned rotor frame, primed in a skew one) as the rotor-frame DOF it
// is.
Dof read_dof_name(TableReader& t, std::string_view key, const std::string& name,
                  const RotorFrame& frame) {
  if (const auto d = frame.parse_dof(name)) return *d;
  for (int d = 0; d < kDofsPerNode; ++d)
    if (name == dof_name(static_cast<Dof>(d)))
      t.fail(key, fmt::format("'{}' is a global DOF, and the rotor axis {} is skew: a DOF is one "
                              "of the rotor frame's, ux', uy', uz', rx', ry' or rz'",
                              name, frame.name()));
  t.fail(key, fmt::format(
                  "'{}' is not a DOF: expected {}", name,
                  frame.is_skew() ? "ux', uy', uz', rx', ry' or rz'" : "ux, uy, uz, rx, ry or rz"));
}

// Three numbers at `key`; zero when it is absent.
Vector3 read_triple(TableReader& t, std::string_view key, Check check) {
  if (!t.has(key)) return Vector3::Zero();
  const std::vector<double> v = t.number_list(key, check);
  if (v.size() != 3) t.fail(key, "expected three numbers");
  return {v[0], v[1], v[2]};
}

// A beam's shear area factor K at `key`: a number > 0, or "none" (no shear deformation).
std::optional<double> read_shear_factor(TableReader& t, std::string_view key) {
  if (t.is_string(key)) {
    t.choice(key, {"none"});
    return std::nullopt;
  }
  return t.number(key, Check::Positive);
}

// The non-rotating structure's beams (theory.md §2.13): a chain of elements along `nodes`.
void read_beams(TableReader& root, const NodeTable& nodes,
                const std::map<std::string, Material>& materials,
                std::vector<std::shared_ptr<const Element>>& out, std::set<Index>& on_beam) {
  for (TableReader t : root.table_array("beam")) {
    const std::vector<int> ids = read_chain(t);
    const auto mat = read_material_ref(t, materials);
    const std::vector<double> v = t.number_list("orientation");
    if (v.size() != 3) t.fail("orientation", "expected [vx, vy, vz]");
    BeamSection s;
    const bool tube = t.has("outer_diameter");
    if (tube) {
      for (const char* key : {"area", "i1", "i2", "j"})
        if (t.has(key))
          t.fail(key,
                 "give a tube (outer_diameter, inner_diameter) or a section (area, i1, i2, "
                 "j), not both");
      ShaftSection d;
      d.outer_diameter = t.number("outer_diameter", Check::Positive);
      d.inner_diameter = t.optional_number("inner_diameter", Check::NonNegative).value_or(0.0);
      if (d.inner_diameter >= d.outer_diameter)
        t.fail("inner_diameter", "expected inner_diameter < outer_diameter");
      s.area = d.area();
      s.i1 = s.i2 = d.second_moment();
      s.torsion_constant = d.polar_moment();
      if (!t.has("shear")) {
        s.shear_factor1 = s.shear_factor2 =
            cowper_shear_coefficient(d, mat->second.poisson_ratio());
      }
    } else {
      s.area = t.number("area", Check::Positive);
      s.i1 = t.number("i1", Check::NonNegative);
      s.i2 = t.number("i2", Check::NonNegative);
      s.torsion_constant = t.number("j", Check::NonNegative);
    }
    if (t.has("shear") && (t.has("shear1") || t.has("shear2")))
      t.fail("shear", "give 'shear' (both planes) or 'shear1' and 'shear2', not both");
    if (t.has("shear")) s.shear_factor1 = s.shear_factor2 = read_shear_factor(t, "shear");
    if (t.has("shear1")) s.shear_factor1 = read_shear_factor(t, "shear1");
    if (t.has("shear2")) s.shear_factor2 = read_shear_factor(t, "shear2");
    s.nonstructural_mass =
        t.optional_number("nonstructural_mass", Check::NonNegative).value_or(0.0);
    BeamMassOptions mass;
    if (t.has("mass") && t.choice("mass", {"consistent", "lumped"}) == "lumped")
      mass.kind = BeamMass::Lumped;
    mass.rotary_inertia = t.optional_boolean("rotary_inertia").value_or(true);
    mass.shear_in_mass = t.optional_boolean("shear_in_mass").value_or(true);
    mass.torsional_inertia = t.optional_boolean("torsional_inertia").value_or(true);
    if (mass.kind == BeamMass::Lumped)
      for (const char* key : {"rotary_inertia", "shear_in_mass"})
        if (t.has(key)) t.fail(key, "a lumped mass has no shape functions: a consistent mass key");
    // Rigid offsets of the ends from the nodes: one element's, so only between two nodes.
    BeamOffsets offsets;
    if ((t.has("offset_a") || t.has("offset_b")) && ids.size() != 2)
      t.fail(t.has("offset_a") ? "offset_a" : "offset_b",
             "offsets belong to one element: give 'nodes' two nodes");
    offsets.a = nodes.axis.to_rotor_frame(read_triple(t, "offset_a", Check::Any));
    offsets.b = nodes.axis.to_rotor_frame(read_triple(t, "offset_b", Check::Any));
    // The beam's own structural loss factor: (g / ω_ref) K_e joins the damping.
    const double g = t.optional_number("g", Check::NonNegative).value_or(0.0);
    t.finish();
    for (std::size_t i = 0; i + 1 < ids.size(); ++i) {
      const Index a = node_ref(t, "nodes", ids[i], nodes);
      const Index b = node_ref(t, "nodes", ids[i + 1], nodes);
      try {
        out.push_back(
            std::make_shared<FrameBeam>(a, b, position(nodes.nodes[static_cast<std::size_t>(a)]),
                                        position(nodes.nodes[static_cast<std::size_t>(b)]),
                                        nodes.axis.to_rotor_frame(Vector3(v[0], v[1], v[2])), s,
                                        mat->second, mass, offsets, g));
      } catch (const ModelError& e) {
        t.fail("nodes", fmt::format("nodes {} and {}: {}", ids[i], ids[i + 1], e.what()));
      }
      check_element(t, *out.back(), nodes);
      on_beam.insert(a);
      on_beam.insert(b);
    }
  }
}

void read_rigid_masses(TableReader& root, const NodeTable& nodes,
                       std::vector<std::shared_ptr<const Element>>& out, std::set<Index>& massive) {
  for (TableReader t : root.table_array("rigid_mass")) {
    const Index n = node_ref(t, "node", t.integer("node"), nodes);
    const double m = t.number("mass", Check::NonNegative);
    const Vector3 diagonal = read_triple(t, "inertia", Check::NonNegative);
    const Vector3 products = read_triple(t, "products", Check::Any);
    const Vector3 offset = nodes.axis.to_rotor_frame(read_triple(t, "offset", Check::Any));
    t.finish();
    Eigen::Matrix3d global;
    global << diagonal.x(), products.x(), products.y(),  //
        products.x(), diagonal.y(), products.z(),        //
        products.y(), products.z(), diagonal.z();
    const Eigen::Matrix3d& r = nodes.axis.rotation();
    const Eigen::Matrix3d J = r.transpose() * global * r;
    try {
      out.push_back(std::make_shared<NodeMass>(n, rigid_body_mass(m, J, offset)));
    } catch (const ModelError& e) {
      t.fail_here(e.what());
    }
    check_element(t, *out.back(), nodes);
    // Mass on every DOF: a mass and an inertia tensor without a zero direction.
    if (m > 0 && Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues().minCoeff() > 0)
      massive.insert(n);
  }
}

void read_scalar_springs(TableReader& root, const NodeTable& nodes,
                         std::vector<std::shared_ptr<const Element>>& out) {
  for (TableReader t : root.table_array("scalar_spring")) {
    const ScalarDof a{node_ref(t, "node", t.integer("node"), nodes),
                      read_dof_name(t, "dof", t.string("dof"), nodes.axis)};
    std::optional<ScalarDof> b;
    if (t.has("to_node")) {
      b = ScalarDof{node_ref(t, "to_node", t.integer("to_node"), nodes), a.dof};
      if (t.has("to_dof")) b->dof = read_dof_name(t, "to_dof", t.string("to_dof"), nodes.axis);
    } else if (t.has("to_dof")) {
      t.fail("to_dof", "to_dof needs to_node (without it the spring goes to ground)");
    }
    if (!t.has("k") && !t.has("c")) t.fail_here("a scalar spring needs k and/or c");
    const double k = t.optional_number("k").value_or(0.0);
    const double c = t.optional_number("c").value_or(0.0);
    t.finish();
    try {
      out.push_back(std::make_shared<ScalarSpring>(a, b, k, c));
    } catch (const ModelError& e) {
      t.fail_here(e.what());
    }
    check_element(t, *out.back(), nodes);
  }
}

// Reduced matrices on boundary nodes (an airframe's or pylon's DMIG): the DMIGs named in
// `stiffness`, `mass` and `damping` of the bulk-data file `file`, whose grids are the model's
// node ids. One matrix element each.
void read_superelements(TableReader& root, const NodeTable& nodes,
                        std::vector<std::shared_ptr<const Element>>& out) {
  for (TableReader t : root.table_array("superelement")) {
    const std::string name = t.string("name");
    fs::path file = t.string("file");
    if (file.is_relative()) file = fs::path(t.file()).parent_path() / file;
    const std::optional<std::string> names[] = {
        t.optional_string("stiffness"), t.optional_string("mass"), t.optional_string("damping")};
    if (!names[0] && !names[1] && !names[2])
      t.fail_here("a superelement needs a stiffness, mass or damping DMIG name");
    t.finish();
    bulk::Deck deck;
    try {
      deck = bulk::read_deck_file(file.string());
    } catch (const InputError& e) {
      if (e.where().file != file.string() || e.where().line > 0) throw;
      t.fail("file", fmt::format("cannot read {}: {}", file.string(), e.detail()));
    }
    const auto cards = bulk::dmig_cards(deck);
    // The DMIG's grids are the model's nodes; a grid the model lacks is an error at its card.
    const bulk::GridLookup grid = bulk::grids_as_nodes(nodes.index_of);
    const char* keys[] = {"stiffness", "mass", "damping"};
    for (int k = 0; k < 3; ++k) {
      if (!names[k]) continue;
      const auto it = cards.find(*names[k]);
      if (it == cards.end())
        t.fail(keys[k], fmt::format("{} has no DMIG named {}", file.string(), *names[k]));
      bulk::DmigMatrix d = bulk::read_dmig(*names[k], it->second, grid);
      // The file's components are global: M = Bᵀ M_global B in the rotor frame.
      d.matrix = to_rotor_frame_blocks(nodes.axis, d.matrix);
      try {
        out.push_back(std::make_shared<MatrixElement>(
            fmt::format("{} {} ({})", name, keys[k], *names[k]), d.nodes,
            k == 0 ? d.matrix : SparseMatrix(), k == 1 ? d.matrix : SparseMatrix(),
            k == 2 ? d.matrix : SparseMatrix()));
      } catch (const ModelError& e) {
        t.fail(keys[k], e.what());
      }
      check_element(t, *out.back(), nodes);
    }
  }
}

// A table's `dofs`: DOF names, or ["all"]. A skew rotor frame takes global names as whole
// triplets (ux, uy and uz; rx, ry and rz), which are its own.
std::vector<Dof> read_dof_names(TableReader& t, const RotorFrame& frame) {
  const std::vector<std::string> names = t.string_list("dofs");
  if (names.empty())
    t.fail("dofs", fmt::format("expected DOF names ({}) or [\"all\"]",
                               frame.is_skew() ? "ux', ..., rz'" : "ux, ..., rz"));
  std::vector<Dof> dofs;
  const auto global_triplet = [&](int first) {
    int count = 0;
    for (int k = first; k < first + 3; ++k)
      count += static_cast<int>(
          std::count(names.begin(), names.end(), std::string(dof_name(static_cast<Dof>(k)))));
    return count == 3;
  };
  for (const std::string& name : names) {
    if (name == "all") {
      if (names.size() != 1) t.fail("dofs", "\"all\" stands alone");
      for (int d = 0; d < kDofsPerNode; ++d) dofs.push_back(static_cast<Dof>(d));
      continue;
    }
    int k = 0;  // a global name's kind, for a whole triplet of a skew frame
    while (k < kDofsPerNode && name != dof_name(static_cast<Dof>(k))) ++k;
    const Dof d = frame.is_skew() && k < kDofsPerNode && global_triplet(k / 3 * 3)
                      ? static_cast<Dof>(k)
                      : read_dof_name(t, "dofs", name, frame);
    if (std::find(dofs.begin(), dofs.end(), d) != dofs.end())
      t.fail("dofs", fmt::format("{} is listed twice", name));
    dofs.push_back(d);
  }
  return dofs;
}

// Rigid links (NASTRAN's RBE2): `nodes` follow `node` rigidly on `dofs`.
std::vector<RigidLink> read_rigid_links(TableReader& root, const NodeTable& nodes) {
  std::vector<RigidLink> out;
  for (TableReader t : root.table_array("rigid_link")) {
    RigidLink link;
    link.name = t.context();
    link.independent = node_ref(t, "node", t.integer("node"), nodes);
    for (const int id : t.integer_list("nodes")) {
      const Index n = node_ref(t, "nodes", id, nodes);
      if (n == link.independent) t.fail("nodes", fmt::format("node {} is the link's own node", id));
      link.dependent.push_back(n);
    }
    if (link.dependent.empty()) t.fail("nodes", "expected at least one node");
    link.components = read_dof_names(t, nodes.axis);
    t.finish();
    out.push_back(std::move(link));
  }
  return out;
}

// Linear constraints (NASTRAN's MPC): the DOF `dof` of `node` is Σ factor × (the terms' DOFs),
// each DOF named in the global frame.
std::vector<LinearConstraint> read_constraints(TableReader& root, const NodeTable& nodes) {
  std::vector<LinearConstraint> out;
  for (TableReader t : root.table_array("constraint")) {
    LinearConstraint c;
    c.name = t.context();
    c.dependent = global_dof(node_ref(t, "node", t.integer("node"), nodes),
                             read_dof_name(t, "dof", t.string("dof"), nodes.axis));
    if (!t.has("terms"))
      t.fail("terms",
             "missing: expected the DOFs it follows, [{node = ..., dof = ..., factor = ...}, ...] "
             "(a DOF held at zero is a [[fixed]])");
    for (TableReader term : t.table_array("terms")) {
      const Index dof = global_dof(node_ref(term, "node", term.integer("node"), nodes),
                                   read_dof_name(term, "dof", term.string("dof"), nodes.axis));
      if (dof == c.dependent) term.fail("dof", "this is the constraint's own DOF");
      c.terms.emplace_back(dof, term.number("factor"));
      term.finish();
    }
    t.finish();
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<Index> read_fixed(TableReader& root, const NodeTable& nodes) {
  std::set<Index> fixed;
  for (TableReader t : root.table_array("fixed")) {
    const std::vector<int> ids = t.integer_list("nodes");
    if (ids.empty()) t.fail("nodes", "expected at least one node");
    const std::vector<Dof> dofs = read_dof_names(t, nodes.axis);
    t.finish();
    for (const int id : ids) {
      const Index n = node_ref(t, "nodes", id, nodes);
      for (const Dof d : dofs)
        if (!fixed.insert(global_dof(n, d)).second)
          t.fail("dofs", fmt::format("node {} {} is fixed twice", id, nodes.axis.dof_name(d)));
    }
  }
  return {fixed.begin(), fixed.end()};
}

DampingSpec read_damping_from(TableReader& t) {
  const std::string model = t.choice("model", {"none", "structural", "modal", "rayleigh"});
  DampingSpec spec = NoDamping{};
  if (model == "structural") {
    StructuralDamping s;
    s.g = t.number("g", Check::NonNegative);
    const auto hz = t.optional_number("reference_frequency_hz", Check::Positive);
    const auto rad = t.optional_number("reference_frequency_rad_s", Check::Positive);
    if (hz && rad)
      t.fail("reference_frequency_rad_s",
             "give reference_frequency_hz or reference_frequency_rad_s, not both");
    if (hz) s.reference_frequency = 2.0 * std::numbers::pi * *hz;
    if (rad) s.reference_frequency = *rad;
    spec = s;
  } else if (model == "modal") {
    ModalDamping m;
    m.zeta = t.number("zeta", Check::NonNegative);
    if (m.zeta >= 1.0) t.fail("zeta", fmt::format("expected 0 <= zeta < 1, got {}", m.zeta));
    spec = m;
  } else if (model == "rayleigh") {
    RayleighDamping r;
    r.alpha = t.number("alpha", Check::NonNegative);
    r.beta = t.number("beta", Check::NonNegative);
    spec = r;
  }
  t.finish();
  return spec;
}

}  // namespace

DampingSpec read_damping(TableReader& table) { return read_damping_from(table); }

RotorModel read_model(TableReader& root) {
  const std::string name = root.optional_string("name").value_or("rotor");
  const UnitSystem units = read_units(root);
  const auto materials = read_materials(root, units);
  const NodeTable nodes = read_nodes(root, read_rotor_axis(root));
  SpoolTable spools = read_spools(root, nodes);
  std::vector<std::shared_ptr<const Element>> elements;
  std::set<Index> on_shaft, massive;
  read_shafts(root, nodes, spools, materials, elements, on_shaft);
  read_disks(root, nodes, materials, elements, massive);
  read_point_masses(root, nodes, elements);
  read_spin_inertias(root, nodes, elements);
  read_supports(root, nodes, elements);
  std::set<Index> on_beam;
  read_beams(root, nodes, materials, elements, on_beam);
  read_rigid_masses(root, nodes, elements, massive);
  read_scalar_springs(root, nodes, elements);
  read_superelements(root, nodes, elements);
  const std::vector<Index> fixed = read_fixed(root, nodes);
  const std::vector<RigidLink> links = read_rigid_links(root, nodes);
  const std::vector<LinearConstraint> constraints = read_constraints(root, nodes);
  // No default: an undamped model is a choice a loads analysis should state.
  if (!root.has("damping"))
    root.fail("damping",
              "missing: give a [damping] table with model = \"none\", \"structural\" (g), "
              "\"modal\" (zeta) or \"rayleigh\" (alpha, beta)");
  TableReader damping_table = root.table("damping");
  const DampingSpec damping = read_damping_from(damping_table);
  // Every DOF needs inertia or stiffness for the equations of motion to be well posed: a node
  // off the shafts and beams needs a disk or rigid mass with mass and inertias (a point mass
  // alone leaves its rotations massless), unless each of its DOFs is fixed or held by a spring
  // (a node of springs only, as a NASTRAN deck's scalar springs make: massless, like a massless
  // shaft's nodes).
  // The model is made first: the rules of rigid links and constraints across tables (a fixed
  // dependent DOF, a loop) are reported at [[rigid_link]] or [[constraint]].
  const auto made = [&]() {
    try {
      return RotorModel(name, units, nodes.nodes, std::move(elements), damping,
                        std::move(spools.spools), fixed, links, nodes.axis, constraints);
    } catch (const ModelError& e) {
      if (links.empty() && constraints.empty()) throw;
      const bool in_constraint =
          std::string_view(e.what()).find("constraint[") != std::string::npos;
      root.fail(in_constraint || links.empty() ? "constraint" : "rigid_link", e.what());
    }
  }();
  // A dependent DOF follows its link; the others see the mass and stiffness the links gather
  // (Pᵀ M P, Pᵀ K P).
  std::optional<AssembledMatrices> assembled;
  const std::vector<Index>& dependent = made.dependent_dofs();
  for (std::size_t i = 0; i < nodes.nodes.size(); ++i) {
    const auto n = static_cast<Index>(i);
    if (on_shaft.count(n) > 0 || on_beam.count(n) > 0 || massive.count(n) > 0) continue;
    if (!assembled) {
      assembled = assemble(made);
      if (!dependent.empty()) {
        const SparseMatrix& p = made.constraint_map();
        assembled->mass = SparseMatrix(p.transpose()) * assembled->mass * p;
        assembled->stiffness = SparseMatrix(p.transpose()) * assembled->stiffness * p;
      }
    }
    bool held = true;
    for (int d = 0; d < kDofsPerNode; ++d) {
      const Index dof = global_dof(n, static_cast<Dof>(d));
      held = held &&
             (std::binary_search(fixed.begin(), fixed.end(), dof) ||
              std::binary_search(dependent.begin(), dependent.end(), dof) ||
              assembled->mass.coeff(dof, dof) > 0 || assembled->stiffness.coeff(dof, dof) != 0);
    }
    if (!held)
      throw InputError(nodes.locations[i], fmt::format("node[{}]", i + 1),
                       fmt::format("node {} is not on a shaft or beam and has no disk or rigid "
                                   "mass with mass and inertia (nor is each DOF fixed or held by "
                                   "a spring): its DOFs would have no mass",
                                   nodes.nodes[i].id));
  }
  return made;
}

RotorModel read_model_file(const std::string& path) {
  const TomlDocument doc = TomlDocument::from_file(path);
  TableReader root = TableReader::root(doc);
  RotorModel model = read_model(root);
  root.finish();
  return model;
}

RotorModel read_model_string(std::string_view text, std::string source_name) {
  const TomlDocument doc = TomlDocument::from_string(text, std::move(source_name));
  TableReader root = TableReader::root(doc);
  RotorModel model = read_model(root);
  root.finish();
  return model;
}

}  // namespace rubdyn
