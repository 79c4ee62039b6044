// The gyroscopic terms of a rotor node whose inertia other elements already hold: a polar
// inertia Ip about the spin axis z gives Ω G with G(rx, ry) = Ip, G(ry, rx) = −Ip (a rigid
// disk's), and no mass or stiffness of its own. A NASTRAN deck's rotor (ROTORG, RSPINR) has its
// masses in CONM2s and beams, which do not spin: this is how its rotor grids gyrate.
#pragma once

#include "rubdyn/elements/element.hpp"

namespace rubdyn {

class SpinInertia final : public Element {
 public:
  /// `polar_inertia` Ip ≥ 0 (mass·length²) at node position `node`; ModelError otherwise.
  SpinInertia(Index node, double polar_inertia);
  std::string_view kind() const override { return "spin_inertia"; }
  Matrix gyroscopic() const override;
  bool spins() const override { return true; }
  double polar_inertia() const { return polar_inertia_; }

 private:
  double polar_inertia_;
};

}  // namespace rubdyn
