#include "rubdyn/elements/rigid_disk.hpp"

namespace rubdyn {

RigidDisk::RigidDisk(Index node, DiskProperties properties)
    : Element({node}), properties_(properties) {}

Matrix RigidDisk::mass() const {
  Matrix m = zero();
  m(0, 0) = m(1, 1) = m(2, 2) = properties_.mass;
  m(3, 3) = m(4, 4) = properties_.diametral_inertia;
  m(5, 5) = properties_.polar_inertia;  // torsional inertia about the spin axis
  return m;
}

Matrix RigidDisk::gyroscopic() const {
  Matrix g = zero();
  g(3, 4) = properties_.polar_inertia;
  g(4, 3) = -properties_.polar_inertia;
  return g;
}

}  // namespace rubdyn
