#include "rubdyn/model/spool_torques.hpp"

namespace rubdyn {

double SpoolTorques::drag(double speed) const {
  if (!(speed > 0)) return 0.0;
  return -(drag_constant + speed * (drag_linear + speed * drag_quadratic));
}

double SpoolTorques::drag_slope(double speed) const {
  if (!(speed > 0)) return 0.0;
  return -(drag_linear + 2 * speed * drag_quadratic);
}

}  // namespace rubdyn
