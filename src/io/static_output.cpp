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
  // x and y (a structure node's position) come last, after the columns of a rotor on z.
  std::string csv =
      fmt::format("node,z_{0},ux_{0},uy_{0},uz_{0},rx_rad,ry_rad,rz_rad,x_{0},y_{0}\n", u.length);
  for (std::size_t i = 0; i < model.nodes().size(); ++i) {
    const auto s = q.segment<kDofsPerNode>(static_cast<Index>(i) * kDofsPerNode);
    const Node& n = model.nodes()[i];
    csv +=
        fmt::format("{},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n",
                    n.id, n.z, s[0], s[1], s[2], s[3], s[4], s[5], n.x, n.y);
  }
  return csv;
}

}  // namespace rubdyn
