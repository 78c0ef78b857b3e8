// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/StaticForces.h>

#include <hydrosim/run/ActuatorJacobian.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <string>
#include <stdexcept>

namespace hydrosim {

using namespace SimTK;

std::vector<double> staticActuatorForces(const MultibodySystem& system, const State& s0,
                                         const std::vector<ActuatorMount>& mounts,
                                         const std::vector<double>& appliedNow_N,
                                         const std::vector<std::pair<std::string, std::string>>& mobilities) {
    if (appliedNow_N.size() != mounts.size())
        throw std::invalid_argument("staticActuatorForces: one applied force per mount");
    const SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    State s = s0;
    system.realize(s, Stage::Dynamics);
    const int nu = s.getNU(), m = int(mounts.size());

    // f: every generalized force applied at s.
    Vector f;
    matter.multiplyBySystemJacobianTranspose(s, system.getRigidBodyForces(s, Stage::Dynamics), f);
    f += system.getMobilityForces(s, Stage::Dynamics);

    const ::Eigen::MatrixXd J = actuatorLengthJacobian(matter, s, mounts);
    // What holds the pose besides the actuators' present forces: J^T F = -(f - J^T F_now).
    ::Eigen::VectorXd now(m), rhs(nu);
    for (int i = 0; i < m; ++i) now(i) = appliedNow_N[std::size_t(i)];
    for (int k = 0; k < nu; ++k) rhs(k) = -f[k];
    rhs += J.transpose() * now;
    // With constraints, their forces G^T lambda hold the pose too: [J^T G^T] (F, lambda) = rhs, whose
    // F is unique where the actuators drive independent motions (lambda need not be: a planar
    // linkage's ball closures are redundant).
    const ::Eigen::MatrixXd G = constraintJacobian(matter, s);
    ::Eigen::MatrixXd Jt(nu, m + G.rows());
    Jt << J.transpose(), G.transpose();
    const ::Eigen::VectorXd x = Jt.completeOrthogonalDecomposition().solve(rhs);
    const ::Eigen::VectorXd F = x.head(m);
    const ::Eigen::VectorXd left = Jt * x - rhs;
    // Relative to the load, and absolute for a load that is (nearly) none: an arm standing straight
    // up carries almost nothing, and rounding is not an unbalanced load.
    const double tolerance = std::max(1e-9 * rhs.norm(), 1e-9);
    if (left.norm() > tolerance) {
        std::string which;
        char buf[200];
        for (int k = 0; k < nu; ++k)
            if (std::abs(left(k)) > tolerance) {
                const bool named = std::size_t(k) < mobilities.size();
                const std::string name = named ? mobilities[std::size_t(k)].first : "mobility " + std::to_string(k);
                const std::string unit = named ? " " + mobilities[std::size_t(k)].second : "";
                std::snprintf(buf, sizeof buf, "%s%.4g%s at %s", which.empty() ? "" : ", ", left(k), unit.c_str(),
                              name.c_str());
                which += buf;
            }
        throw std::runtime_error(
            "the actuators cannot hold the mechanism at rest at its initial pose: the best forces "
            "leave " +
            which +
            " unbalanced (add an <actuator> whose length changes with those coordinates, or "
            "start from a pose where they carry no load)");
    }
    return std::vector<double>(F.data(), F.data() + m);
}

} // namespace hydrosim
