// SPDX-License-Identifier: Apache-2.0
#pragma once
// The actuator forces that hold a mechanism at rest at its pose (docs/design/mechanisms.md "Static initial
// pressures"): with J = dl/du (each actuator's length rate per mobility, from Simbody's station
// Jacobians) and f the generalized forces of everything else applied at rest (gravity, other
// forces at the state's velocity, usually zero), the actuator forces F (extending positive, along
// the line from the barrel pin to the rod eye) solve J^T F = -f. With more actuators than
// mobilities the least-norm F among those that hold the pose; with fewer, or actuators that
// cannot push against the load's direction, there is none: std::runtime_error saying how far off
// the best F is. The friction at rest is zero (docs/design/mechanisms.md); the cylinders then get their
// pressures from F with HydraulicActuator::setStaticState (P1 A1 - P2 A2 = F, P1 + P2 = Ps + Pr).
#include <hydrosim/run/ActuatorJacobian.h>

#include <string>
#include <utility>
#include <vector>

namespace hydrosim {

// F [N] per mount at the state s. The system's forces at s are taken as they are, less what the
// actuators themselves apply there, appliedNow_N per mount (zero for cylinders at equal pressure
// and areas, at rest mid-stroke), so the actuators may be part of the system.
// mobilities (one per mobility: its name and the unit of its generalized force, {"joint
// 'boom_joint'", "N*m"}), if given, name those left unbalanced in the message.
std::vector<double> staticActuatorForces(const SimTK::MultibodySystem& system, const SimTK::State& s,
                                         const std::vector<ActuatorMount>& mounts,
                                         const std::vector<double>& appliedNow_N,
                                         const std::vector<std::pair<std::string, std::string>>& mobilities = {});

} // namespace hydrosim
