#include "rubdyn/io/interface_loads.hpp"

#include <fmt/format.h>
#include <algorithm>

#include "rubdyn/analysis/support_loads.hpp"
#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {
namespace {

struct InterfaceLoad {
  std::string name;
  int grid = 0;  ///< the node id the structure receives the load at
  Matrix load;   ///< rows: recorded times; 6 columns
};

// Large-field fixed format: 16 columns a field, 4 fields a line, '*' continuations; 9
// significant digits, and a blank column between the numbers.
std::string large(double v) { return fmt::format("{:>16.8E}", v); }

std::vector<InterfaceLoad> collect(const Study& study, const TransientResult& r) {
  const RotorModel& model = *study.model;
  const std::vector<SupportLoadPath> paths = support_load_paths(model);
  std::vector<InterfaceLoad> out;
  for (const std::string& name : study.interface_loads) {
    const auto support = std::find_if(r.supports.begin(), r.supports.end(),
                                      [&](const SupportLoadHistory& h) { return h.name == name; });
    if (support != r.supports.end()) {
      const auto path = std::find_if(paths.begin(), paths.end(),
                                     [&](const SupportLoadPath& p) { return p.name == name; });
      // The structure's side: the second node of a support between nodes, else its own node.
      const Index node = path != paths.end() && path->dofs.size() > kDofsPerNode
                             ? path->dofs[kDofsPerNode] / kDofsPerNode
                             : support->node;
      out.push_back({name, model.nodes()[static_cast<std::size_t>(node)].id, support->load});
      continue;
    }
    const auto contact = std::find_if(r.interactions.begin(), r.interactions.end(),
                                      [&](const InteractionHistory& h) { return h.name == name; });
    if (contact == r.interactions.end())
      throw ModelError(fmt::format(
          "interface load \"{}\": the run has no support or interaction of that name", name));
    const auto spec = std::find_if(study.interactions.begin(), study.interactions.end(),
                                   [&](const InteractionSpec& s) { return s.name == name; });
    const int grid = spec != study.interactions.end() && spec->case_node
                         ? *spec->case_node
                         : model.nodes()[static_cast<std::size_t>(contact->node)].id;
    out.push_back({name, grid, -contact->load});  // the casing's share: the reaction
  }
  return out;
}

}  // namespace

std::string interface_loads_bulk(const Study& study, const TransientResult& r) {
  const UnitNames u = unit_names(study.model->units());
  const int first = study.interface_loads_first_id;
  std::string out = fmt::format(
      "$ rubdyn interface loads of \"{}\"\n"
      "$ The loads the engine puts on the structure, in the global frame: forces in {}, moments\n"
      "$ in {}, time in s. DLOAD {} sums them; INCLUDE this file and select DLOAD = {}.\n",
      study.title, u.force, u.moment, first, first);
  std::vector<int> terms;  // the TLOAD1 ids the DLOAD sums
  const std::vector<InterfaceLoad> loads = collect(study, r);
  for (std::size_t k = 0; k < loads.size(); ++k) {
    const InterfaceLoad& l = loads[k];
    out += fmt::format("$ {}: at grid {}\n", l.name, l.grid);
    // Component by global component (1-6).
    const Matrix global = global_dof_columns(study.model->rotor_frame(), l.load);
    for (int g = 0; g < 6; ++g) {
      if (global.col(g).isZero(0.0)) continue;
      const int id = first + 10 * static_cast<int>(k) + g + 1;
      out += fmt::format("DAREA   {:>8}{:>8}{:>8}{:>8}\n", id, l.grid, g + 1, "1.0");
      out += fmt::format("TLOAD1  {:>8}{:>8}{:>8}{:>8}{:>8}\n", id, id, "", 0, id);
      std::vector<std::string> fields;
      for (Index i = 0; i < l.load.rows(); ++i) {
        fields.push_back(large(r.time[static_cast<std::size_t>(i)]));
        fields.push_back(large(global(i, g)));
      }
      fields.push_back(fmt::format("{:<16}", "ENDT"));
      out += fmt::format("TABLED1*{:>16}{:>16}{:>16}\n*\n", id, "LINEAR", "LINEAR");
      for (std::size_t f = 0; f < fields.size(); f += 4) {
        std::string line = "*       ";
        for (std::size_t j = f; j < std::min(f + 4, fields.size()); ++j) line += fields[j];
        out += line + "\n";
      }
      terms.push_back(id);
    }
  }
  if (terms.empty()) {
    out += "$ every named load is zero over the run: no DLOAD\n";
    return out;
  }
  // Free field, 8 data fields a line: SID and S, then the (scale, TLOAD1) pairs.
  std::vector<std::string> fields = {std::to_string(first), "1.0"};
  for (int id : terms) {
    fields.push_back("1.0");
    fields.push_back(std::to_string(id));
  }
  out += "DLOAD";
  for (std::size_t f = 0; f < fields.size(); ++f)
    out += (f > 0 && f % 8 == 0 ? "\n," : ",") + fields[f];
  out += "\n";
  return out;
}

}  // namespace rubdyn
