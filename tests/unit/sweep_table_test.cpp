// The sweep table's column names and the pictures' axis labels: quantities with their units.
#include <gtest/gtest.h>

#include <string>

#include "rubdyn/io/sweep_table.hpp"
#include "rubdyn/study/sweep.hpp"

namespace rubdyn {
namespace {

// Pictures name their axes by quantity and unit, not by key path.
TEST(SweepLabels, ParametersAndMetricsGetNamesAndUnits) {
  EXPECT_EQ(parameter_label("speed.rpm", UnitSystem::InLbfS).axis(), "Speed (rpm)");
  EXPECT_EQ(parameter_label("interaction[2].stiffness", UnitSystem::InLbfS).axis(),
            "Contact stiffness, interaction 2 (lbf/in)");
  EXPECT_EQ(parameter_label("interaction.stiffness", UnitSystem::InLbfS).value(1e6),
            "Contact stiffness = 1e+06 lbf/in");
  EXPECT_EQ(parameter_label("interaction.clearance", UnitSystem::SI).axis(), "Clearance (m)");
  EXPECT_EQ(parameter_label("interaction.plowing.coefficient", UnitSystem::SI).axis(),
            "Plowing coefficient D (kg/m^3)");
  EXPECT_EQ(parameter_label("damping.g", UnitSystem::SI).axis(), "Structural loss factor g");
  EXPECT_EQ(parameter_label("damping.g", UnitSystem::SI).value(0.02),
            "Structural loss factor g = 0.02");
  EXPECT_EQ(parameter_label("unbalance[1].amount", UnitSystem::SI).value(0.5),
            "Unbalance, unbalance 1 = 0.5 kg*m");
  EXPECT_EQ(parameter_label("model.support[1].kxx", UnitSystem::SI).axis(),
            "Stiffness kxx, support 1 (N/m)");
  EXPECT_EQ(parameter_label("model.support[1].krx", UnitSystem::InLbfS).axis(),
            "Stiffness krx, support 1 (lbf*in/rad)");
  // A key it does not know: its own words, no unit.
  EXPECT_EQ(parameter_label("transient.newton_tolerance", UnitSystem::SI).axis(),
            "Newton tolerance");
  EXPECT_EQ(metric_label(kMetricColumns[0], UnitSystem::InLbfS),
            "Largest radial displacement (in)");
  EXPECT_EQ(
      metric_label(kMetricColumns[static_cast<std::size_t>(metric_index("steps"))], UnitSystem::SI),
      "Time steps");
}

TEST(SweepLabels, TheTablesMetricColumnsCarryTheirUnits) {
  const std::string header = sweep_csv_header({"speed.rpm"}, UnitSystem::InLbfS);
  EXPECT_TRUE(
      header.starts_with("case,speed.rpm,status,max_radial_displacement_in,max_radial_node,"
                         "time_of_max_radial_s,max_contact_force_lbf,"))
      << header;
  EXPECT_NE(header.find(",rub_work_lbf*in,"), std::string::npos) << header;
  EXPECT_NE(header.find(",max_support_moment_lbf*in,"), std::string::npos) << header;
  EXPECT_EQ(sweep_column_names({"speed.rpm"}).find("_in"), std::string::npos);
}

}  // namespace
}  // namespace rubdyn
