#include "rubdyn/io/static_output.hpp"

#include <fmt/format.h>

#include "rubdyn/core/error.hpp"
#include "rubdyn/core/units.hpp"

namespace rubdyn {

std::string static_csv(const RotorModel& model, const Vector& q) {
  if (q.size() != model.dof_count())
    throw ModelError(
        fmt::format("static_csv: {} values for a model of {} DOFs", q.size(), model.dof_count()));
  const UnitNames u = unit_names(model.units());
  // The position along the rotor first, the displacements in the global frame, and the two other
  // coordinates (a structure node's position) last: for a rotor along z, z … x, y.
  const RotorFrame& a = model.rotor_frame();
  std::string csv =
      fmt::format("node,{1}_{0},ux_{0},uy_{0},uz_{0},rx_rad,ry_rad,rz_rad,{2}_{0},{3}_{0}\n",
                  u.length, a.axis_name(2), a.axis_name(0), a.axis_name(1));
  for (std::size_t i = 0; i < model.nodes().size(); ++i) {
    const Vector s =
        global_dof_columns(
            a, q.segment<kDofsPerNode>(static_cast<Index>(i) * kDofsPerNode).transpose())
            .transpose();
    const Node& n = model.nodes()[i];
    csv +=
        fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                    n.id, n.z, s[0], s[1], s[2], s[3], s[4], s[5], n.x, n.y);
  }
  return csv;
}

}  // namespace rubdyn
