// Models: read from a file or from a dictionary with the model file's keys, and what Python
// needs to see of one (nodes, units, the assembled matrices).
#include <fmt/format.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "dict_document.hpp"
#include "io/detail/model_tables.hpp"
#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/io/model_file.hpp"
#include "rubdyn/io/model_reader.hpp"

namespace rubdyn::python {

py::array_t<double> to_numpy(const std::vector<double>& values) {
  py::array_t<double> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

Index node_position(const RotorModel& model, int id, const std::string& what) {
  for (std::size_t i = 0; i < model.nodes().size(); ++i)
    if (model.nodes()[i].id == id) return static_cast<Index>(i);
  throw ModelError(fmt::format("{}: the model \"{}\" has no node {}", what, model.name(), id));
}

int node_id(const RotorModel& model, Index position) {
  return model.nodes()[static_cast<std::size_t>(position)].id;
}

namespace {

std::shared_ptr<RotorModel> model_from_dict(const py::dict& dict) {
  const TomlDocument document = document_from_dict(dict, "<model built in Python>");
  TableReader root = TableReader::root(document);
  auto model = std::make_shared<RotorModel>(read_model(root));
  root.finish();
  return model;
}

py::dict unit_names_dict(UnitSystem system) {
  const UnitNames u = unit_names(system);
  py::dict d;
  d["length"] = u.length;
  d["force"] = u.force;
  d["mass"] = u.mass;
  d["density"] = u.density;
  d["inertia"] = u.inertia;
  d["stiffness"] = u.stiffness;
  d["rotational_stiffness"] = u.rotational_stiffness;
  d["damping"] = u.damping;
  d["rotational_damping"] = u.rotational_damping;
  d["pressure"] = u.pressure;
  d["moment"] = u.moment;
  d["time"] = "s";
  return d;
}

py::dict matrices(const RotorModel& model) {
  LinearRotorSystem system;
  {
    py::gil_scoped_release release;
    system = build_linear_system(model);
  }
  py::dict d;
  d["M"] = Matrix(system.mass);
  d["K"] = Matrix(system.stiffness);
  d["C"] = Matrix(system.damping);
  d["G"] = Matrix(system.gyroscopic);
  d["Kst"] = Matrix(system.spin_acceleration);
  return d;
}

}  // namespace

void bind_model(py::module_& m) {
  py::class_<RotorModel, std::shared_ptr<RotorModel>>(m, "Model", R"(A rotor model (immutable).

Read one with rubdyn.load_model(path) or build one with rubdyn.ModelBuilder. Every number is in
the model's consistent unit system (units: "in-lbf-s" or "SI"; see unit_names).)")
      .def_property_readonly("name", &RotorModel::name)
      .def_property_readonly(
          "units", [](const RotorModel& r) { return std::string(to_string(r.units())); },
          "The unit system: \"in-lbf-s\" or \"SI\".")
      .def_property_readonly(
          "unit_names", [](const RotorModel& r) { return unit_names_dict(r.units()); },
          "The name of each consistent unit (length, force, mass, ...).")
      .def_property_readonly(
          "node_ids",
          [](const RotorModel& r) {
            std::vector<int> ids;
            for (const Node& n : r.nodes()) ids.push_back(n.id);
            return py::array_t<int>(static_cast<py::ssize_t>(ids.size()), ids.data());
          },
          "The user's node numbers, in model order.")
      .def_property_readonly(
          "node_z",
          [](const RotorModel& r) {
            std::vector<double> z;
            for (const Node& n : r.nodes()) z.push_back(n.z);
            return to_numpy(z);
          },
          "Position of each node along the rotor axis (length unit), in model order.")
      .def_property_readonly(
          "node_positions",
          [](const RotorModel& r) {
            Eigen::MatrixXd p(static_cast<Index>(r.nodes().size()), 3);
            for (std::size_t i = 0; i < r.nodes().size(); ++i) {
              const Node& n = r.nodes()[i];
              p.row(static_cast<Index>(i)) =
                  r.rotor_frame().to_global(Eigen::Vector3d(n.x, n.y, n.z)).transpose();
            }
            return p;
          },
          "(n, 3) array of each node's global x, y, z (length unit), in model order: the "
          "structure's nodes may be off the rotor axis.")
      .def_property_readonly(
          "fixed_dofs",
          [](const RotorModel& r) {
            std::vector<Index> d = r.fixed_dofs();
            return py::array_t<Index>(static_cast<py::ssize_t>(d.size()), d.data());
          },
          "Global indices of the fixed DOFs (6 per node in model order), eliminated exactly.")
      .def_property_readonly(
          "dependent_dofs",
          [](const RotorModel& r) {
            std::vector<Index> d = r.dependent_dofs();
            return py::array_t<Index>(static_cast<py::ssize_t>(d.size()), d.data());
          },
          "Indices of the DOFs that follow others (rigid links, constraints: RBE2, RBE3, MPC), "
          "eliminated exactly: constraint_map() gives how.")
      .def(
          "constraint_map",
          [](const RotorModel& r) {
            if (r.constraint_map().size() == 0)
              return Matrix(Matrix::Identity(r.dof_count(), r.dof_count()));
            return Matrix(r.constraint_map());
          },
          "The (n, n) map q = P q of the rigid links and constraints, as a dense numpy array: "
          "the identity but on dependent_dofs' rows, which hold each one's factors on the DOFs "
          "it follows. matrices() are Pᵀ A P with those rows and columns zero.")
      .def_property_readonly(
          "spools",
          [](const RotorModel& r) {
            py::list out;
            for (const Spool& s : r.spools()) {
              std::vector<int> ids;
              for (Index n : s.nodes) ids.push_back(r.nodes()[static_cast<std::size_t>(n)].id);
              out.append(py::dict(py::arg("name") = s.name, py::arg("speed_ratio") = s.speed_ratio,
                                  py::arg("nodes") = ids));
            }
            return out;
          },
          "The spools, reference first: dicts of name, speed_ratio (of the reference's speed) "
          "and node ids. One spool \"rotor\" of every node if the model gives none.")
      .def_property_readonly("dof_count", &RotorModel::dof_count,
                             "6 per node: ux, uy, uz, rx, ry, rz.")
      .def_property_readonly(
          "rotor_axis", [](const RotorModel& r) { return r.rotor_frame().name(); },
          "The global axis the rotor runs along: \"x\", \"y\" or \"z\", or its direction "
          "\"[x, y, z]\" when it is skew. The model's DOFs (q, matrices, shapes) are in its rotor "
          "frame, whose z is that axis; names, loads and result arrays are global.")
      .def_property_readonly(
          "rotor_frame",
          [](const RotorModel& r) { return Eigen::Matrix3d(r.rotor_frame().rotation()); },
          "R (3 x 3), global = R @ rotor frame: its columns are the rotor frame's x, y and z (the "
          "rotor axis) in the global frame.")
      .def_property_readonly(
          "dof_names",
          [](const RotorModel& r) {
            std::vector<std::string> names;
            for (int d = 0; d < kDofsPerNode; ++d)
              names.push_back(r.rotor_frame().dof_name(static_cast<Dof>(d)));
            return names;
          },
          "The names of a node's six DOFs in the model's order (the rotor frame's): global names "
          "in the rotor frame's order when it is aligned, ux' … rz' when it is skew.")
      .def_property_readonly("element_count",
                             [](const RotorModel& r) { return r.elements().size(); })
      .def_property_readonly(
          "standard_gravity",
          [](const RotorModel& r) { return rubdyn::standard_gravity(r.units()); },
          "9.80665 m/s² or 386.088 in/s², in the model's length unit per s².")
      .def("node_index", &RotorModel::node_index, py::arg("id"),
           "Position (0-based) of node `id` in the model; ModelError if there is none.")
      .def("describe_dof", &RotorModel::describe_dof, py::arg("dof"),
           "\"node 3 uy\" for a DOF index (node position * 6 + component), named in the global "
           "frame.")
      .def("matrices", &matrices,
           "The assembled matrices as dense numpy arrays: M, K, C (supports and the damping "
           "model), G (multiplies the speed, rad/s, times the velocity) and Kst (multiplies the "
           "spin acceleration); DOF order node by node, ux, uy, uz, rx, ry, rz of the rotor frame "
           "(the global ones for a rotor along z; describe_dof names each).")
      .def("__repr__", [](const RotorModel& r) {
        return fmt::format("<rubdyn.Model \"{}\": {} nodes, {} elements, {}>", r.name(),
                           r.nodes().size(), r.elements().size(), to_string(r.units()));
      });

  m.def(
      "load_model",
      [](const std::string& path, std::optional<std::string> units) {
        std::optional<UnitSystem> system;
        if (units) {
          system = parse_unit_system(*units);
          if (!system)
            throw py::value_error(fmt::format("units '{}': expected 'SI' or 'in-lbf-s'", *units));
        }
        py::gil_scoped_release release;
        return std::make_shared<RotorModel>(read_model_or_deck(path, system).model);
      },
      py::arg("path"), py::arg("units") = py::none(),
      "Reads a model file (TOML) or a NASTRAN deck (.bdf, .dat, .nas, .blk), whose unit system "
      "`units` ('SI' or 'in-lbf-s') must be given: decks carry none. Errors name file, line and "
      "key (or card).");
  m.def("model_from_dict", &model_from_dict, py::arg("document"),
        "A model from a dictionary with the keys of a model file.");
}

}  // namespace rubdyn::python
