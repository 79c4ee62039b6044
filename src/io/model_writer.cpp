#include "rubdyn/io/model_writer.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <map>
#include <optional>

#include "io/detail/dmig.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/frame_beam.hpp"
#include "rubdyn/elements/matrix_element.hpp"
#include "rubdyn/elements/node_mass.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/scalar_spring.hpp"
#include "rubdyn/elements/spin_inertia.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/model/assembly.hpp"

namespace rubdyn {
namespace {

// A TOML float that reads back as the same double: 17 digits, and a '.' or an exponent so that
// it is not an integer.
std::string number(double v) {
  std::string s = fmt::format("{:.17g}", v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

std::string triple(const Eigen::Vector3d& v) {
  return fmt::format("[{}, {}, {}]", number(v.x()), number(v.y()), number(v.z()));
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

class Writer {
 public:
  Writer(const RotorModel& model, std::optional<std::string> matrices_file)
      : model_(model), frame_(model.rotor_frame()), matrices_file_(std::move(matrices_file)) {}

  /// The DMIG bulk data of the matrix elements written so far (run() first).
  const std::string& matrices() const { return matrices_; }

  std::string run(const std::string& source) {
    out_ =
        fmt::format("# {} as a rubdyn model (docs/input.md), written by rubdyn import\n", source);
    out_ += fmt::format("name = {}\n", quoted(model_.name()));
    // Positions, directions and DOF names in the global frame, as the reader takes them.
    if (frame_.is_skew()) {
      const Eigen::Vector3d a = frame_.axis();
      out_ +=
          fmt::format("rotor_axis = [{}, {}, {}]\n", number(a.x()), number(a.y()), number(a.z()));
    } else if (frame_.aligned() != RotorAxis::Z) {
      out_ += fmt::format("rotor_axis = \"{}\"\n", to_string(*frame_.aligned()));
    }
    out_ += fmt::format("\n[units]\nsystem = \"{}\"\n", to_string(model_.units()));
    materials();
    for (const Node& n : model_.nodes()) {
      const Eigen::Vector3d p = global(Eigen::Vector3d(n.x, n.y, n.z));
      out_ += fmt::format("\n[[node]]\nid = {}\n", n.id);
      for (int k = 0; k < 3; ++k)
        if (p[k] != 0.0 || frame_.is_skew() || frame_.axis()[k] == 1.0)
          out_ += fmt::format("{} = {}\n", "xyz"[k], number(p[k]));
    }
    spools();
    for (const auto& e : model_.elements()) element(*e);
    fixed();
    rigid_links();
    constraints();
    damping();
    return out_;
  }

 private:
  int id(Index node) const { return model_.nodes()[static_cast<std::size_t>(node)].id; }
  Eigen::Vector3d global(const Eigen::Vector3d& v) const { return frame_.to_global(v); }
  Eigen::Matrix3d global_tensor(const Eigen::Matrix3d& t) const {
    const Eigen::Matrix3d& r = frame_.rotation();
    return r * t * r.transpose();
  }
  std::string dof(Dof d) const { return frame_.dof_name(d); }

  // Each beam's material by name; two different materials of one name are named apart.
  void materials() {
    for (const auto& e : model_.elements()) {
      const auto* beam = dynamic_cast<const FrameBeam*>(e.get());
      if (beam == nullptr) continue;
      const Material& m = beam->material();
      std::string name = m.name.empty() ? "material" : m.name;
      for (int k = 2;; ++k) {
        const auto it = names_.find(name);
        if (it == names_.end()) break;
        const Material& o = it->second;
        if (o.youngs_modulus == m.youngs_modulus && o.shear_modulus == m.shear_modulus &&
            o.density == m.density)
          break;
        name = fmt::format("{} ({})", m.name, k);
      }
      if (names_.emplace(name, m).second)
        out_ += fmt::format("\n[[material]]\nname = {}\nE = {}\nG = {}\nrho = {}\n", quoted(name),
                            number(m.youngs_modulus), number(m.shear_modulus), number(m.density));
      material_of_[beam] = name;
    }
  }

  void spools() {
    const auto& s = model_.spools();
    const bool every_node = s.size() == 1 && s.front().name == "rotor" &&
                            s.front().nodes.size() == model_.nodes().size();
    if (every_node) return;  // the default: one spool of every node
    for (const Spool& spool : s) {
      out_ += fmt::format("\n[[spool]]\nname = {}\nnodes = [", quoted(spool.name));
      for (std::size_t i = 0; i < spool.nodes.size(); ++i)
        out_ += fmt::format("{}{}", i ? ", " : "", id(spool.nodes[i]));
      out_ += "]\n";
      if (&spool != &s.front())
        out_ += fmt::format("speed_ratio = {}\n", number(spool.speed_ratio));
    }
  }

  static std::string shear(const std::optional<double>& k) {
    return k ? number(*k) : std::string("\"none\"");
  }

  void beam(const FrameBeam& b) {
    const BeamSection& s = b.section();
    const BeamMassOptions& m = b.mass_options();
    // The local y axis is an orientation vector that gives the same frame.
    const Eigen::Vector3d v = b.local_axes().row(1);
    out_ += fmt::format(
        "\n[[beam]]\nnodes = [{}, {}]\nmaterial = {}\norientation = {}\narea = {}\ni1 = {}\n"
        "i2 = {}\nj = {}\n",
        id(b.nodes()[0]), id(b.nodes()[1]), quoted(material_of_.at(&b)), triple(global(v)),
        number(s.area), number(s.i1), number(s.i2), number(s.torsion_constant));
    if (s.shear_factor1 == s.shear_factor2)
      out_ += fmt::format("shear = {}\n", shear(s.shear_factor1));
    else
      out_ +=
          fmt::format("shear1 = {}\nshear2 = {}\n", shear(s.shear_factor1), shear(s.shear_factor2));
    if (s.nonstructural_mass != 0.0)
      out_ += fmt::format("nonstructural_mass = {}\n", number(s.nonstructural_mass));
    if (b.loss_factor() != 0.0) out_ += fmt::format("g = {}\n", number(b.loss_factor()));
    if (m.kind == BeamMass::Lumped) {
      out_ += "mass = \"lumped\"\n";
    } else {
      out_ += fmt::format("rotary_inertia = {}\nshear_in_mass = {}\n", m.rotary_inertia,
                          m.shear_in_mass);
    }
    out_ += fmt::format("torsional_inertia = {}\n", m.torsional_inertia);
    if (!b.offsets().a.isZero(0.0))
      out_ += fmt::format("offset_a = {}\n", triple(global(b.offsets().a)));
    if (!b.offsets().b.isZero(0.0))
      out_ += fmt::format("offset_b = {}\n", triple(global(b.offsets().b)));
  }

  // A 6×6 mass as one rigid body's: m, the offset c from M_ur = −m S(c), J = M_rr + m S(c)².
  void rigid_mass(const NodeMass& e) {
    const Matrix6& M = e.matrix();
    const double m = M(0, 0);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    if (m > 0) {
      const Eigen::Matrix3d s = -M.topRightCorner<3, 3>() / m;
      c << s(2, 1), s(0, 2), s(1, 0);
    }
    Eigen::Matrix3d S;
    S << 0, -c.z(), c.y(), c.z(), 0, -c.x(), -c.y(), c.x(), 0;
    const Eigen::Matrix3d J = M.bottomRightCorner<3, 3>() + m * S * S;
    const double scale = std::max(M.cwiseAbs().maxCoeff(), 1e-300);
    if ((rigid_body_mass(m, J, c) - M).cwiseAbs().maxCoeff() > 1e-12 * scale)
      throw ModelError(fmt::format(
          "the mass at node {} is not one rigid body's (a CONM1's general 6x6 matrix): the model "
          "file has no table for it",
          id(e.nodes()[0])));
    out_ += fmt::format("\n[[rigid_mass]]\nnode = {}\nmass = {}\ninertia = {}\n", id(e.nodes()[0]),
                        number(m), triple(global_tensor(J).diagonal()));
    const Eigen::Matrix3d Jg = global_tensor(J);
    const Eigen::Vector3d products(Jg(0, 1), Jg(0, 2), Jg(1, 2));
    if (!products.isZero(0.0)) out_ += fmt::format("products = {}\n", triple(products));
    if (!c.isZero(0.0)) out_ += fmt::format("offset = {}\n", triple(global(c)));
  }

  void scalar_spring(const ScalarSpring& e) {
    out_ += fmt::format("\n[[scalar_spring]]\nnode = {}\ndof = \"{}\"\n", id(e.end_a().node),
                        dof(e.end_a().dof));
    if (e.end_b())
      out_ +=
          fmt::format("to_node = {}\nto_dof = \"{}\"\n", id(e.end_b()->node), dof(e.end_b()->dof));
    out_ +=
        fmt::format("k = {}\nc = {}\n", number(e.spring_stiffness()), number(e.spring_damping()));
  }

  void support(const SpringDamper& e) {
    // The coefficient keys of [[support]] (docs/input.md §2.9): (row, column) of the 6×6 block.
    static constexpr struct {
      const char* suffix;
      int row, col;
    } kKeys[] = {{"xx", 0, 0}, {"yy", 1, 1}, {"xy", 0, 1},  {"yx", 1, 0},  {"zz", 2, 2},
                 {"rx", 3, 3}, {"ry", 4, 4}, {"rxy", 3, 4}, {"ryx", 4, 3}, {"rz", 5, 5}};
    const SupportCoefficients& c = e.coefficients();
    const SupportSpeedTable& table = e.speed_table();
    Eigen::Matrix<double, 6, 6> covered = Eigen::Matrix<double, 6, 6>::Zero();
    for (const auto& k : kKeys) covered(k.row, k.col) = 1;
    // A coupling no key holds (a deck's CBUSH turned into a skew rotor frame) makes the support
    // write its whole 6 × 6 matrices. Turned, a spring also keeps round-off on couplings it does
    // not have (1e-16 of its stiffness): below 1e-13 of its largest coefficient they are none.
    double largest_k = c.stiffness.cwiseAbs().maxCoeff(),
           largest_c = c.damping.cwiseAbs().maxCoeff();
    for (const SupportCoefficients& set : table.coefficients) {
      largest_k = std::max(largest_k, set.stiffness.cwiseAbs().maxCoeff());
      largest_c = std::max(largest_c, set.damping.cwiseAbs().maxCoeff());
    }
    const double round_off = frame_.is_skew() ? 1e-13 : 0.0;
    const auto held = [&](const SupportCoefficients& set, int i, int j) {
      return std::abs(set.stiffness(i, j)) > round_off * largest_k ||
             std::abs(set.damping(i, j)) > round_off * largest_c;
    };
    bool uncovered = false;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        if (covered(i, j) == 0 &&
            (held(c, i, j) ||
             std::any_of(table.coefficients.begin(), table.coefficients.end(),
                         [&](const SupportCoefficients& set) { return held(set, i, j); }))) {
          if (e.speed_dependent())
            throw ModelError(fmt::format(
                "support at node {}: its coefficient ({}, {}) has no [[support]] key, and a "
                "speed table has no 6 x 6 form",
                id(e.nodes()[0]), i + 1, j + 1));
          uncovered = true;
        }
    out_ += "\n[[support]]\n";
    if (!e.name().empty()) out_ += fmt::format("name = {}\n", quoted(std::string(e.name())));
    if (e.grounded())
      out_ += fmt::format("node = {}\n", id(e.nodes()[0]));
    else
      out_ += fmt::format("nodes = [{}, {}]\n", id(e.nodes()[0]), id(e.nodes()[1]));
    bool any = false;
    if (uncovered) {
      for (const auto& [key, m] : {std::pair{"stiffness", &c.stiffness}, {"damping", &c.damping}}) {
        if (m->isZero(0.0)) continue;
        std::vector<std::string> rows;
        for (int i = 0; i < 6; ++i) {
          std::vector<std::string> row;
          for (int j = 0; j < 6; ++j) row.push_back(number(held(c, i, j) ? (*m)(i, j) : 0.0));
          rows.push_back(fmt::format("[{}]", fmt::join(row, ", ")));
        }
        out_ += fmt::format("{} = [{}]\n", key, fmt::join(rows, ",\n  "));
        any = true;
      }
    }
    // A speed table: `speed_rpm`, then each coefficient as one value per speed.
    if (e.speed_dependent()) {
      std::string speeds;
      for (double w : table.speeds) {
        if (!speeds.empty()) speeds += ", ";
        speeds += number(rad_s_to_rpm(w));
      }
      out_ += fmt::format("speed_rpm = [{}]\n", speeds);
    }
    for (const auto& k : kKeys) {
      if (uncovered) break;
      for (const char letter : {'k', 'c'}) {
        const auto entry = [&](const SupportCoefficients& set) {
          return (letter == 'k' ? set.stiffness : set.damping)(k.row, k.col);
        };
        if (!e.speed_dependent()) {
          if (entry(c) == 0.0) continue;
          out_ += fmt::format("{}{} = {}\n", letter, k.suffix, number(entry(c)));
          any = true;
          continue;
        }
        std::string values;
        bool nonzero = false;
        for (const SupportCoefficients& set : table.coefficients) {
          if (!values.empty()) values += ", ";
          values += number(entry(set));
          nonzero = nonzero || entry(set) != 0.0;
        }
        if (!nonzero) continue;
        out_ += fmt::format("{}{} = [{}]\n", letter, k.suffix, values);
        any = true;
      }
    }
    if (!any) out_ += "kxx = 0.0\n";  // a support needs a coefficient; this one is all zero
    if (const auto& arms = e.arms()) {
      const Node& a = model_.nodes()[static_cast<std::size_t>(e.nodes()[0])];
      out_ += fmt::format("spring_point = {}\n",
                          triple(global(Eigen::Vector3d(a.x, a.y, a.z) + arms->first)));
    }
    if (const auto& fuse = e.fuse())
      out_ += fmt::format("fuse_load = {}\nfuse_residual = {}\nfuse_time = {}\n",
                          number(fuse->load), number(fuse->residual), number(fuse->time));
  }

  void element(const Element& e) {
    if (const auto* b = dynamic_cast<const FrameBeam*>(&e)) return beam(*b);
    if (const auto* m = dynamic_cast<const NodeMass*>(&e)) return rigid_mass(*m);
    if (const auto* s = dynamic_cast<const ScalarSpring*>(&e)) return scalar_spring(*s);
    if (const auto* s = dynamic_cast<const SpringDamper*>(&e)) return support(*s);
    if (const auto* d = dynamic_cast<const RigidDisk*>(&e)) {
      out_ += fmt::format(
          "\n[[disk]]\nnode = {}\nmass = {}\npolar_inertia = {}\ndiametral_inertia = {}\n",
          id(d->nodes()[0]), number(d->properties().mass), number(d->properties().polar_inertia),
          number(d->properties().diametral_inertia));
      return;
    }
    if (const auto* m = dynamic_cast<const MatrixElement*>(&e)) return superelement(*m);
    if (const auto* g = dynamic_cast<const SpinInertia*>(&e)) {
      out_ += fmt::format("\n[[spin_inertia]]\nnode = {}\npolar_inertia = {}\n", id(g->nodes()[0]),
                          number(g->polar_inertia()));
      return;
    }
    throw ModelError(fmt::format(
        "the {} element at node {} has no table in the model file: it cannot be written as TOML",
        e.kind(), id(e.nodes()[0])));
  }

  // A matrix element (a deck's DMIG, a condensed a-set, a skew spring) as a [[superelement]]:
  // its matrices as DMIGs K<n>, M<n>, B<n> of the matrices file beside the model.
  void superelement(const MatrixElement& e) {
    if (!matrices_file_)
      throw ModelError(
          fmt::format("the matrix element \"{}\" at node {} is written with a "
                      "matrices file beside the model: name one",
                      e.name(), id(e.nodes()[0])));
    const int n = ++superelements_;
    const std::pair<const char*, MatrixKind> parts[] = {{"stiffness", MatrixKind::Stiffness},
                                                        {"mass", MatrixKind::Mass},
                                                        {"damping", MatrixKind::Damping}};
    std::string keys;
    for (const auto& [key, kind] : parts) {
      // NASTRAN's letters: K stiffness, M mass, B damping.
      const char letter = key[0] == 's' ? 'K' : key[0] == 'm' ? 'M' : 'B';
      const std::string dmig = fmt::format("{}{}", letter, n);
      const std::string text = bulk::dmig_text(
          dmig, assemble_element_matrix(model_.dof_count(), e, *e.sparse_matrix(kind)), model_);
      if (text.empty()) continue;
      matrices_ += text;
      keys += fmt::format("{} = \"{}\"\n", key, dmig);
    }
    if (keys.empty()) return;  // all zero: it adds nothing
    out_ += fmt::format("\n[[superelement]]\nname = {}\nfile = {}\n{}",
                        quoted(std::string(e.name())), quoted(*matrices_file_), keys);
  }

  void fixed() {
    std::map<Index, std::vector<std::string>> by_node;
    for (Index d : model_.fixed_dofs())
      by_node[d / kDofsPerNode].push_back(
          fmt::format("\"{}\"", dof(static_cast<Dof>(d % kDofsPerNode))));
    for (const auto& [node, dofs] : by_node)
      out_ += fmt::format(
          "\n[[fixed]]\nnodes = [{}]\ndofs = [{}]\n", id(node),
          dofs.size() == kDofsPerNode ? "\"all\"" : fmt::format("{}", fmt::join(dofs, ", ")));
  }

  void rigid_links() {
    for (const RigidLink& link : model_.rigid_links()) {
      std::vector<std::string> ids, dofs;
      for (Index d : link.dependent) ids.push_back(std::to_string(id(d)));
      for (Dof c : link.components) dofs.push_back(fmt::format("\"{}\"", dof(c)));
      out_ += fmt::format("\n[[rigid_link]]\nnode = {}\nnodes = [{}]\ndofs = [{}]\n",
                          id(link.independent), fmt::join(ids, ", "), fmt::join(dofs, ", "));
    }
  }

  void constraints() {
    for (const LinearConstraint& c : model_.constraints()) {
      std::vector<std::string> terms;
      for (const auto& [dof, factor] : c.terms)
        terms.push_back(
            fmt::format("{{node = {}, dof = \"{}\", factor = {}}}", id(dof / kDofsPerNode),
                        this->dof(static_cast<Dof>(dof % kDofsPerNode)), number(factor)));
      // No term: the DOF is held at zero (a condensed DOF that nothing moves).
      out_ += fmt::format(
          "\n[[constraint]]  # {}\nnode = {}\ndof = \"{}\"\nterms = {}\n", c.name,
          id(c.dependent / kDofsPerNode), dof(static_cast<Dof>(c.dependent % kDofsPerNode)),
          terms.empty() ? std::string("[]") : fmt::format("[\n  {}\n]", fmt::join(terms, ",\n  ")));
    }
  }

  void damping() {
    out_ += "\n[damping]\n";
    std::visit(
        [&](const auto& d) {
          using T = std::decay_t<decltype(d)>;
          if constexpr (std::is_same_v<T, NoDamping>) {
            out_ += "model = \"none\"\n";
          } else if constexpr (std::is_same_v<T, StructuralDamping>) {
            out_ += fmt::format("model = \"structural\"\ng = {}\n", number(d.g));
            if (d.reference_frequency)
              out_ +=
                  fmt::format("reference_frequency_rad_s = {}\n", number(*d.reference_frequency));
          } else if constexpr (std::is_same_v<T, ModalDamping>) {
            out_ += fmt::format("model = \"modal\"\nzeta = {}\n", number(d.zeta));
          } else {
            out_ += fmt::format("model = \"rayleigh\"\nalpha = {}\nbeta = {}\n", number(d.alpha),
                                number(d.beta));
          }
        },
        model_.damping());
  }

  const RotorModel& model_;
  RotorFrame frame_;
  std::optional<std::string> matrices_file_;
  std::string out_, matrices_;
  int superelements_ = 0;
  std::map<std::string, Material> names_;
  std::map<const FrameBeam*, std::string> material_of_;
};

}  // namespace

std::string model_to_toml(const RotorModel& model, const std::string& source) {
  return Writer(model, std::nullopt).run(source);
}

ModelText model_to_toml_files(const RotorModel& model, const std::string& source,
                              const std::string& matrices_file) {
  Writer w(model, matrices_file);
  ModelText out;
  out.toml = w.run(source);
  if (!w.matrices().empty())
    out.matrices =
        fmt::format(
            "$ The matrices of {}'s superelements (rubdyn import of {}), as DMIG bulk data: units "
            "{}, mass in the model's units (no WTMASS).\n",
            model.name(), source, to_string(model.units())) +
        w.matrices();
  return out;
}

}  // namespace rubdyn
