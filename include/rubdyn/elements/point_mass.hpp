// Point mass at a node: translational mass only (may differ per direction).
#pragma once

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

struct PointMassProperties {
  double mass_x = 0.0;  ///< mass unit
  double mass_y = 0.0;
  double mass_z = 0.0;
};

class PointMass final : public Element {
 public:
  PointMass(Index node, PointMassProperties properties);
  std::string_view kind() const override { return "point_mass"; }
  Matrix mass() const override;

 private:
  PointMassProperties properties_;
};

}  // namespace rubdyn
