// The supports of a model as load paths: which elements transmit a support load, under which
// name, and the load K_e q + C_e q̇ each transmits at its first node (theory.md §4.5.4), for the
// transient histories and the unbalance response alike.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rubdyn/core/types.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/model/rotor_model.hpp"

namespace rubdyn {

struct SupportLoadPath {
  /// The support's own name (`[[support]] name`), else support_node_<ID> of its first node;
  /// a repeated name gets _2, _3, … in model order.
  std::string name;
  Index node = 0;             ///< its first node (position)
  std::vector<Index> dofs;    ///< the global DOFs of its nodes, 6 per node
  Matrix stiffness, damping;  ///< the element's K_e and C_e on those DOFs (at rest)
  /// A support whose coefficients follow the speed (else null): K_e and C_e at a speed.
  std::shared_ptr<const SpringDamper> speed_table;
  /// K_e and C_e at the reference speed Ω (rad/s): `stiffness`, `damping` without a table.
  Matrix stiffness_at(double speed) const;
  Matrix damping_at(double speed) const;
};

/// Every element of the model that transmits a support load, in model order.
std::vector<SupportLoadPath> support_load_paths(const RotorModel& model);

/// The steady load amplitude a support transmits at speed Ω (rad/s) under the response
/// q(t) = Re(Q e^{iΩt}) (`amplitudes`: one complex amplitude per DOF of the model):
/// (K_e(Ω) + iΩ C_e(Ω)) Q_e at its first node, on fx, fy, fz (force unit), mx, my, mz (moment
/// unit).
Eigen::Matrix<Complex, 6, 1> support_load_amplitude(const SupportLoadPath& support,
                                                    const ComplexVector& amplitudes, double speed);

}  // namespace rubdyn
