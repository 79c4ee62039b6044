// Unit systems. Inside rubdyn every quantity is in one consistent system chosen by the model file;
// conversions happen once, at input. Angles are radians and speeds rad/s internally.
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace rubdyn {

enum class UnitSystem {
  InLbfS,  ///< in, lbf, s; mass lbf·s²/in; density lbf·s²/in⁴
  SI,      ///< m, N, s; mass kg; density kg/m³
};

/// Names of the consistent units of a system, for outputs and messages.
struct UnitNames {
  std::string length, force, mass, density, inertia, stiffness, rotational_stiffness, damping,
      rotational_damping, pressure, moment;
};

UnitNames unit_names(UnitSystem system);

/// The unit speeds were given in, which the pictures' speed axes follow: rpm (frequencies then
/// in Hz), or rad/s (frequencies in rad/s too).
enum class SpeedUnit { Rpm, RadS };
std::string_view to_string(UnitSystem system);
/// The system named "SI" or "in-lbf-s" (as to_string writes them); std::nullopt otherwise.
std::optional<UnitSystem> parse_unit_system(std::string_view name);

/// Standard gravity in the system's length unit per s² (386.088 in/s² or 9.80665 m/s²).
double standard_gravity(UnitSystem system);

/// g_c = 386.088 lbm·in/(lbf·s²): converts a density in lbm/in³ to lbf·s²/in⁴.
inline constexpr double kGcInPerS2 = 386.08858267716535;

inline constexpr double kRadPerSPerRpm = 2.0 * std::numbers::pi / 60.0;
constexpr double rpm_to_rad_s(double rpm) { return rpm * kRadPerSPerRpm; }
constexpr double rad_s_to_rpm(double rad_s) { return rad_s / kRadPerSPerRpm; }
constexpr double rad_s_to_hz(double rad_s) { return rad_s / (2.0 * std::numbers::pi); }

}  // namespace rubdyn
