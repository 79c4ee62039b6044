#include "rubdyn/io/nastran_export.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>

#include "io/detail/dmig.hpp"
#include "io/detail/large_field.hpp"
#include "io/detail/nastran_interaction_cards.hpp"
#include "rubdyn/analysis/guyan_reduction.hpp"
#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/core/error.hpp"

namespace rubdyn {
namespace {

using bulk::large_integer;
using bulk::large_real;

// NASTRAN's component digit of a model DOF (ux → 1 … rz → 6): in the global frame for an aligned
// rotor frame; for a skew one in the grids' displacement system, which is the rotor frame.
int component(Index dof, const RotorFrame& frame) {
  const Dof d = static_cast<Dof>(dof % kDofsPerNode);
  return static_cast<int>(global_dof_kind(frame, d).value_or(d)) + 1;
}

class Writer {
 public:
  Writer(const RotorModel& model, const NastranExportOptions& options)
      : model_(model), options_(options) {
    for (const Node& n : model.nodes())
      if (n.id < 1 || n.id > 99999999)
        throw ModelError(fmt::format("node {}: NASTRAN grid ids run from 1 to 99999999", n.id));
  }

  std::string deck() {
    const LinearRotorSystem sys = build_linear_system(model_);
    const double w = options_.speed;
    SparseMatrix stiffness = sys.stiffness_at(w), mass = sys.mass, damping = sys.damping_at(w);
    if (w != 0) damping += w * sys.gyroscopic;
    written_.assign(model_.nodes().size(), options_.boundary.empty());
    if (!options_.boundary.empty()) {
      // Condensed: the matrices on the boundary's DOFs, in the model's DOF numbering.
      std::vector<Index> nodes;
      for (int id : options_.boundary) nodes.push_back(model_.node_index(id));
      const GuyanReduction r = guyan_reduce(model_, sys, nodes, w);
      stiffness = scatter(r.stiffness, r.dofs);
      mass = scatter(r.mass, r.dofs);
      damping = scatter(r.damping, r.dofs);
      for (Index n : nodes) written_[static_cast<std::size_t>(n)] = true;
    }
    // A matrix with no entry is left out (a DMIG needs one), with its case control line.
    const std::vector<std::pair<std::string, std::string>> dmigs = {
        {"K2GG", matrix("KRUBDYN", stiffness)},
        {"M2GG", matrix("MRUBDYN", mass)},
        {"B2GG", matrix("BRUBDYN", damping)}};
    if (!options_.boundary.empty() && !options_.interactions.empty())
      throw ModelError(
          "a condensed deck holds its boundary grids only: export the interactions "
          "with the whole model");
    const bulk::InteractionCards contacts = bulk::interaction_cards(
        model_, options_.interactions, static_cast<int>(model_.rigid_links().size()) + 1);
    header(dmigs, contacts);
    grids();
    constraints(contacts.clamped);
    if (options_.boundary.empty()) {  // a condensed model's links are in its matrices
      links();
      multipoint_constraints();
    }
    out_ += contacts.bulk;
    for (const auto& [key, text] : dmigs) out_ += text;
    out_ += "ENDDATA\n";
    return std::move(out_);
  }

 private:
  int id(Index node) const { return model_.nodes()[static_cast<std::size_t>(node)].id; }

  void header(const std::vector<std::pair<std::string, std::string>>& dmigs,
              const bulk::InteractionCards& contacts) {
    out_ += fmt::format(
        "$ rubdyn model \"{}\"{} as NASTRAN bulk data; units {} (WTMASS 1).\n"
        "$ Its matrices are DMIG{}.\n"
        "$ To INCLUDE the bulk data in another deck, give its case control the lines below too\n"
        "$ (and PARAM,AUTOSPC,NO: the model's own fixed DOFs are SPC set 1).\n"
        "SOL 103\nCEND\n{}{}",
        model_.name(), options_.source.empty() ? "" : " (from " + options_.source + ")",
        to_string(model_.units()),
        options_.speed != 0
            ? fmt::format("; the damping is C + Omega G at Omega = {:.9g} rad/s (the rotor at that "
                          "speed)",
                          options_.speed)
            : "; the rotor at rest (no gyroscopic terms)",
        !contacts.clamped.empty() ||
                std::any_of(
                    model_.fixed_dofs().begin(), model_.fixed_dofs().end(),
                    [&](Index d) { return written_[static_cast<std::size_t>(d / kDofsPerNode)]; })
            ? "SPC = 1\n"
            : "",
        options_.boundary.empty() && !model_.constraints().empty() ? "MPC = 1\n" : "");
    if (!options_.interactions.empty())
      out_.insert(out_.find("SOL 103"),
                  "$ Its gaps (CGAP, NLRGAP) act in a nonlinear transient (SOL 129 or 400, with\n"
                  "$ TSTEPNL): the modes leave them out.\n");
    out_ += contacts.case_control;
    if (!options_.boundary.empty())
      out_.insert(out_.find("SOL 103"),
                  fmt::format("$ Condensed (Guyan) onto grids {}:\n$ exact in statics, and "
                              "in dynamics where the interior has no mass.\n",
                              fmt::join(options_.boundary, ", ")));
    for (const auto& [key, text] : dmigs)
      if (!text.empty()) out_ += fmt::format("{} = {}\n", key, text.substr(8, 7));
    out_ += "BEGIN BULK\nPARAM,AUTOSPC,NO\n";
  }

  SparseMatrix scatter(const Matrix& m, const std::vector<Index>& dofs) const {
    std::vector<Eigen::Triplet<double>> t;
    for (Index j = 0; j < m.cols(); ++j)
      for (Index i = 0; i < m.rows(); ++i)
        if (m(i, j) != 0)
          t.emplace_back(dofs[static_cast<std::size_t>(i)], dofs[static_cast<std::size_t>(j)],
                         m(i, j));
    SparseMatrix out(model_.dof_count(), model_.dof_count());
    out.setFromTriplets(t.begin(), t.end());
    return out;
  }

  // The grids at their global places. Along a skew rotor axis each grid's displacement system
  // (CD) is the rotor frame, a CORD2R through the origin: its components are the model's DOFs.
  void grids() {
    const RotorFrame& frame = model_.rotor_frame();
    int cd = 0;
    if (frame.is_skew()) {
      cd = bulk::kRotorFrameSystem;
      const Eigen::Vector3d z = frame.axis(), x = frame.rotation().col(0);
      out_ += fmt::format("$ the rotor frame (z' along the rotor axis {}): every grid's CD\n",
                          frame.name());
      out_ += bulk::large_card(
          "CORD2R", {large_integer(cd), "", large_real(0), large_real(0), large_real(0),
                     large_real(z.x()), large_real(z.y()), large_real(z.z()), large_real(x.x()),
                     large_real(x.y()), large_real(x.z())});
    }
    for (std::size_t i = 0; i < model_.nodes().size(); ++i) {
      if (!written_[i]) continue;
      const Node& n = model_.nodes()[i];
      const Eigen::Vector3d p = frame.to_global(Eigen::Vector3d(n.x, n.y, n.z));
      out_ += fmt::format("GRID*   {}{}{}{}\n*       {}{}\n", large_integer(n.id), large_integer(0),
                          large_real(p.x()), large_real(p.y()), large_real(p.z()),
                          cd ? large_integer(cd) : "");
    }
  }

  // SPC1 set 1: each node's fixed components (in ascending digits), and the clamped grids of
  // rigid casings.
  void constraints(const std::vector<int>& clamped) {
    std::map<Index, std::string> fixed;
    for (Index d : model_.fixed_dofs())
      if (written_[static_cast<std::size_t>(d / kDofsPerNode)])
        fixed[d / kDofsPerNode] += std::to_string(component(d, model_.rotor_frame()));
    for (auto& [node, comps] : fixed) {
      std::sort(comps.begin(), comps.end());
      out_ += fmt::format("SPC1,1,{},{}\n", comps, id(node));
    }
    for (int grid : clamped) out_ += fmt::format("SPC1,1,123456,{}\n", grid);
  }

  void links() {
    int eid = 1;
    for (const RigidLink& l : model_.rigid_links()) {
      std::string comps;
      for (Dof d : l.components)
        comps += std::to_string(component(static_cast<Index>(d), model_.rotor_frame()));
      std::vector<std::string> fields = {std::to_string(eid++), std::to_string(id(l.independent)),
                                         comps};
      for (Index n : l.dependent) fields.push_back(std::to_string(id(n)));
      // Free field: 8 fields a line, continued with '+'.
      out_ += "RBE2";
      for (std::size_t k = 0; k < fields.size(); ++k) {
        if (k > 0 && k % 8 == 0) out_ += ",+\n+";
        out_ += "," + fields[k];
      }
      out_ += "\n";
    }
  }

  // MPC set 1: each constraint as u_d − Σ c_j u_j = 0, the dependent DOF first; G C A triplets
  // in fields 2-4 and 5-7 of each line (field 1 of a continuation blank).
  void multipoint_constraints() {
    for (const LinearConstraint& c : model_.constraints()) {
      std::vector<std::pair<Index, double>> terms = {{c.dependent, 1.0}};
      for (const auto& [dof, factor] : c.terms) terms.emplace_back(dof, -factor);
      std::vector<std::string> fields = {large_integer(1)};
      for (std::size_t k = 0; k < terms.size(); ++k) {
        const std::size_t at = 8 * (k / 2) + 3 * (k % 2) + 2;  // G's field (1-based)
        fields.resize(at + 2);
        fields[at - 1] = large_integer(id(terms[k].first / kDofsPerNode));
        fields[at] = large_integer(component(terms[k].first, model_.rotor_frame()));
        fields[at + 1] = large_real(terms[k].second);
      }
      out_ += bulk::large_card("MPC", fields);
    }
  }

  std::string matrix(const std::string& name, const SparseMatrix& m) const {
    return bulk::dmig_text(name, m, model_,
                           model_.rotor_frame().is_skew() ? bulk::DmigComponents::RotorFrame
                                                          : bulk::DmigComponents::Global);
  }

  const RotorModel& model_;
  const NastranExportOptions& options_;
  std::string out_;
  std::vector<bool> written_;  // the nodes the deck holds
};

}  // namespace

std::string model_to_bulk_data(const RotorModel& model, const NastranExportOptions& options) {
  return Writer(model, options).deck();
}

}  // namespace rubdyn
