// SPDX-License-Identifier: Apache-2.0
#pragma once
// The pose of a mechanism whose coordinates constraints couple (UrdfMechanism::isConstrained: a
// <mimic> or a loop closure): the coordinates a scenario gives keep their values, the others start
// from theirs (a guess, which picks the assembly branch of a linkage) and move until every
// constraint holds (Gauss-Newton steps on the constraint errors, least-norm where they are
// redundant).
#include <hydrosim/run/UrdfMechanism.h>

#include <vector>

namespace hydrosim {

// q, held: per KinematicMap coordinate of urdf (a joint with several coordinates is held if any
// of them is). The result: q with the free coordinates moved, every constraint's error below
// tolerance (m or rad). std::runtime_error saying by how much the constraints stay unmet when no
// pose of the free coordinates meets them.
std::vector<double> assemblePose(const UrdfMechanism& urdf, const std::vector<double>& q, const std::vector<bool>& held,
                                 double tolerance = 1e-10);

} // namespace hydrosim
