// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/JointFriction.h>

#include <cmath>

namespace hydrosim {

void JointFriction::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&, SimTK::Vector_<SimTK::Vec3>&,
                              SimTK::Vector& mobilityForces) const {
    const double u = body_.getOneU(s, SimTK::MobilizerUIndex(0));
    body_.applyOneMobilityForce(s, SimTK::MobilizerUIndex(0), -friction_ * std::tanh(u / kJointFrictionSpeed),
                                mobilityForces);
}

} // namespace hydrosim
