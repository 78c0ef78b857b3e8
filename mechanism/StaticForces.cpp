#include <hydrosim/mechanism/StaticForces.h>

#include <Eigen/Dense>

#include <cstdio>
#include <stdexcept>

namespace hydrosim {

using namespace SimTK;

std::vector<double> staticActuatorForces(const MultibodySystem& system, const State& s0,
                                         const std::vector<ActuatorMount>& mounts, const std::vector<double>& appliedNow_N) {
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

    // J (m x nu): each actuator's length rate per mobility.
    Eigen::MatrixXd J(m, nu);
    for (int i = 0; i < m; ++i) {
        const ActuatorMount& a = mounts[std::size_t(i)];
        const Vec3 pa = matter.getMobilizedBody(a.barrel.body).findStationLocationInGround(s, a.barrel.point);
        const Vec3 pb = matter.getMobilizedBody(a.rod.body).findStationLocationInGround(s, a.rod.point);
        const Vec3 d = pb - pa;
        if (!(d.norm() > 0)) throw std::invalid_argument("staticActuatorForces: an actuator of zero length");
        const UnitVec3 n(d);
        RowVector_<Vec3> Ja, Jb;
        matter.calcStationJacobian(s, a.barrel.body, a.barrel.point, Ja);
        matter.calcStationJacobian(s, a.rod.body, a.rod.point, Jb);
        for (int k = 0; k < nu; ++k) J(i, k) = dot(n, Jb[k] - Ja[k]);
    }
    // What holds the pose besides the actuators' present forces: J^T F = -(f - J^T F_now).
    Eigen::VectorXd now(m), rhs(nu);
    for (int i = 0; i < m; ++i) now(i) = appliedNow_N[std::size_t(i)];
    for (int k = 0; k < nu; ++k) rhs(k) = -f[k];
    rhs += J.transpose() * now;
    const Eigen::MatrixXd Jt = J.transpose();
    const Eigen::VectorXd F = Jt.completeOrthogonalDecomposition().solve(rhs);
    const double residual = (Jt * F - rhs).norm(), scale = std::max(rhs.norm(), 1e-12);
    if (residual > 1e-9 * scale) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "the actuators cannot hold the mechanism at rest at its initial pose: the best forces leave "
                      "%.3g of its %.3g load unbalanced (too few actuators, or none along the load)",
                      residual, rhs.norm());
        throw std::runtime_error(buf);
    }
    return std::vector<double>(F.data(), F.data() + m);
}

} // namespace hydrosim
