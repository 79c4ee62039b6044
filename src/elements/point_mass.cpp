#include "rubdyn/elements/point_mass.hpp"

namespace rubdyn {

PointMass::PointMass(Index node, PointMassProperties properties)
    : Element({node}), properties_(properties) {}

Matrix PointMass::mass() const {
  Matrix m = zero();
  m(0, 0) = properties_.mass_x;
  m(1, 1) = properties_.mass_y;
  m(2, 2) = properties_.mass_z;
  return m;
}

}  // namespace rubdyn
