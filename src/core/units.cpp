#include "rubdyn/core/units.hpp"

namespace rubdyn {

UnitNames unit_names(UnitSystem system) {
  if (system == UnitSystem::InLbfS) {
    return {"in",         "lbf",      "lbf*s^2/in",   "lbf*s^2/in^4", "lbf*s^2*in", "lbf/in",
            "lbf*in/rad", "lbf*s/in", "lbf*in*s/rad", "lbf/in^2",     "lbf*in"};
  }
  return {"m", "N", "kg", "kg/m^3", "kg*m^2", "N/m", "N*m/rad", "N*s/m", "N*m*s/rad", "Pa", "N*m"};
}

std::string_view to_string(UnitSystem system) {
  return system == UnitSystem::InLbfS ? "in-lbf-s" : "SI";
}

std::optional<UnitSystem> parse_unit_system(std::string_view name) {
  if (name == "SI") return UnitSystem::SI;
  if (name == "in-lbf-s") return UnitSystem::InLbfS;
  return std::nullopt;
}

double standard_gravity(UnitSystem system) {
  return system == UnitSystem::InLbfS ? kGcInPerS2 : 9.80665;
}

}  // namespace rubdyn
