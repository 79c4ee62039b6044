//                        rubdyn example: rotor_criticals
//
// Compile with: cmake --build build --target rubdyn_example_rotor_criticals
//
// Sample runs:  build/examples/cpp/rotor_criticals
//               build/examples/cpp/rotor_criticals 4
//               build/examples/cpp/rotor_criticals 40
//
// Description:  This example builds a rotor in code, without any input file, and prints its
//               critical speeds: the spin speeds at which a whirling mode's frequency equals
//               the spin speed (the 1x/rev line of a Campbell diagram), where an unbalance
//               drives the rotor at resonance.
//
//               The rotor is a uniform solid steel shaft, 1 m long and 50 mm in diameter, on two
//               stiff bearings at its ends, with a 20 kg disk at midspan (SI units). The optional
//               argument is the number of shaft elements (default 10, even, so that a node sits
//               at midspan).
//
//               The example shows how a model is put together (nodes, elements, a RotorModel),
//               how its linear system and a modal solver are formed, and how the Campbell
//               diagram finds critical speeds. It checks the first critical speed against the
//               classical estimate for a disk at midspan, sqrt(k/m) with the shaft's bending
//               stiffness k = 48 EI/L^3 and the disk plus 17/35 of the shaft's mass, and exits
//               with status 1 if the two differ by more than 2 %.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <vector>

#include "rubdyn/analysis/campbell.hpp"
#include "rubdyn/analysis/linear_system.hpp"
#include "rubdyn/analysis/modal_analysis.hpp"
#include "rubdyn/core/units.hpp"
#include "rubdyn/elements/rigid_disk.hpp"
#include "rubdyn/elements/spring_damper.hpp"
#include "rubdyn/elements/timoshenko_shaft.hpp"
#include "rubdyn/model/rotor_model.hpp"

using namespace rubdyn;

int main(int argc, char* argv[]) {
  // 1. Parse the command line: the number of shaft elements.
  const int n = argc > 1 ? std::atoi(argv[1]) : 10;
  if (n < 2 || n % 2 != 0) {
    std::fprintf(stderr, "usage: %s [EVEN_NUMBER_OF_SHAFT_ELEMENTS >= 2]\n", argv[0]);
    return 2;
  }

  // 2. The data, in one consistent unit system (SI: m, N, kg, s). A model never converts units:
  //    whatever system it is declared in, every number must be in that system.
  const double length = 1.0, diameter = 0.05;                                 // m
  const double youngs = 211e9, poisson = 0.3, density = 7810;                 // Pa, -, kg/m³
  const double disk_mass = 20.0, disk_radius = 0.15, disk_thickness = 0.036;  // kg, m, m
  const Material steel{"steel", youngs, youngs / (2 * (1 + poisson)), density};
  const ShaftSection section{diameter, 0.0};  // solid: inner diameter 0

  // 3. Nodes lie on the z axis; a node has 6 DOFs (ux, uy, uz, rx, ry, rz). Node ids are the
  //    user's numbers; elements refer to nodes by their position in this list.
  std::vector<Node> nodes;
  for (int i = 0; i <= n; ++i) nodes.push_back({i + 1, length * i / n});

  // 4. Elements. Timoshenko beams (shear deformation and rotary inertia, with Cowper's shear
  //    coefficient for the section), each running from its lower-z node to its higher-z node.
  std::vector<std::shared_ptr<const Element>> elements;
  const double kappa = cowper_shear_coefficient(section, steel.poisson_ratio());
  for (Index i = 0; i < n; ++i)
    elements.push_back(
        std::make_shared<TimoshenkoShaft>(i, i + 1, length / n, section, steel, kappa));

  //    The disk is rigid and lumped at the midspan node: mass, polar and diametral inertia.
  //    Its polar inertia Ip makes the gyroscopic moments that split each mode into a forward
  //    and a backward whirl as the rotor spins.
  const double ip = disk_mass * disk_radius * disk_radius / 2;
  const double id = ip / 2 + disk_mass * disk_thickness * disk_thickness / 12;
  elements.push_back(std::make_shared<RigidDisk>(n / 2, DiskProperties{disk_mass, ip, id}));

  //    Bearings are springs to ground on the chosen DOFs of a node. Both hold the shaft
  //    laterally (kxx, kyy) and let it tilt freely (a pinned, "simply supported" shaft); the
  //    first also holds it axially (a thrust bearing, kzz) and about z (the drive's coupling,
  //    krz), so that the rotor has no rigid-body motion left.
  SupportCoefficients bearing;
  bearing.stiffness(0, 0) = bearing.stiffness(1, 1) = 1e9;  // N/m
  SupportCoefficients thrust_bearing = bearing;
  thrust_bearing.stiffness(2, 2) = 1e9;  // N/m
  thrust_bearing.stiffness(5, 5) = 1e6;  // N·m/rad
  elements.push_back(std::make_shared<SpringDamper>(0, thrust_bearing));
  elements.push_back(std::make_shared<SpringDamper>(n, bearing));

  // 5. The model: immutable once built. No damping here: the critical speeds of an undamped
  //    rotor are where its natural frequencies meet the 1x/rev line.
  const RotorModel model("shaft with a midspan disk", UnitSystem::SI, nodes, elements, NoDamping{});

  // 6. The linear system (M, K, C, the gyroscopic matrix G) and a modal solver on it. The
  //    Campbell diagram solves the modes at each speed, follows each mode from speed to speed,
  //    and solves for the speeds where a branch's damped frequency equals n x spin (n = 1 here).
  const ModalSolver solver(build_linear_system(model), {});
  CampbellOptions options;
  for (int k = 0; k <= 60; ++k) options.speeds.push_back(rpm_to_rad_s(500.0 * k));  // 0–30000
  options.modes = 6;
  const CampbellResult campbell = campbell_diagram(solver, options);

  std::printf("%s: %d shaft elements, %ld DOFs\n", model.name().c_str(), n,
              static_cast<long>(model.dof_count()));
  std::printf("critical speeds (1x/rev) from 0 to 30000 rpm:\n");
  double first_forward = NAN, first_backward = NAN;
  for (const CriticalSpeed& c : campbell.critical_speeds) {
    if (c.kind != ModeKind::Lateral) continue;  // torsional and axial modes do not whirl
    std::printf("  %9.1f rpm  %-8s whirl\n", rad_s_to_rpm(c.speed),
                std::string(to_string(c.whirl)).c_str());
    if (c.whirl == Whirl::Forward && std::isnan(first_forward)) first_forward = c.speed;
    if (c.whirl == Whirl::Backward && std::isnan(first_backward)) first_backward = c.speed;
  }
  //    The second mode tilts the disk: its gyroscopic moments pull the backward critical speed
  //    down and push the forward one up, far apart (a thin disk, Ip = 2 Id nearly).

  // 7. Check the first critical speed against the estimate for a disk at midspan.
  const double inertia = std::numbers::pi * std::pow(diameter, 4) / 64;           // I (m⁴)
  const double k = 48 * youngs * inertia / std::pow(length, 3);                   // N/m at midspan
  const double shaft_mass = density * section.area() * length;                    // kg
  const double estimate = std::sqrt(k / (disk_mass + 17.0 / 35.0 * shaft_mass));  // rad/s
  const double error = first_forward / estimate - 1;
  std::printf(
      "first forward critical %.1f rpm, backward %.1f rpm; estimate sqrt(k/m) %.1f rpm "
      "(%+.2f %%)\n",
      rad_s_to_rpm(first_forward), rad_s_to_rpm(first_backward), rad_s_to_rpm(estimate),
      100 * error);
  //    The disk does not tilt in the first mode (it sits where the mode shape is flat), so the
  //    gyroscopic moments hardly split the first forward and backward critical speeds.
  if (!(std::abs(error) < 0.02)) {
    std::printf("FAILED: the first critical speed is more than 2 %% from the estimate\n");
    return 1;
  }
  return 0;
}
