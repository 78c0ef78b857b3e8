// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/ActuatorJacobian.h>

#include <cmath>
#include <stdexcept>

namespace hydrosim {

using namespace SimTK;

::Eigen::MatrixXd actuatorLengthJacobian(const SimbodyMatterSubsystem& matter, const State& s,
                                         const std::vector<ActuatorMount>& mounts) {
    const int nu = s.getNU(), m = int(mounts.size());
    ::Eigen::MatrixXd J(m, nu);
    // Row i is n^T (J_rod - J_barrel) = the generalized force of a unit pull along n on the rod eye
    // and its reaction on the barrel pin: two O(n) transpose products, not two 3 x nu Jacobians.
    Vector rod(nu), barrel(nu);
    for (int i = 0; i < m; ++i) {
        const ActuatorMount& a = mounts[std::size_t(i)];
        const Vec3 pa = matter.getMobilizedBody(a.barrel.body).findStationLocationInGround(s, a.barrel.point);
        const Vec3 pb = matter.getMobilizedBody(a.rod.body).findStationLocationInGround(s, a.rod.point);
        const Vec3 d = pb - pa;
        if (!(d.norm() > 0)) throw std::invalid_argument("actuatorLengthJacobian: an actuator of zero length");
        const Vec3 n = d / d.norm();
        matter.multiplyByStationJacobianTranspose(s, a.rod.body, a.rod.point, n, rod);
        matter.multiplyByStationJacobianTranspose(s, a.barrel.body, a.barrel.point, n, barrel);
        for (int k = 0; k < nu; ++k) J(i, k) = rod[k] - barrel[k];
    }
    return J;
}

std::vector<double> effectiveActuatorMasses(const SimbodyMatterSubsystem& matter, const State& s,
                                            const std::vector<ActuatorMount>& mounts) {
    const ::Eigen::MatrixXd J = actuatorLengthJacobian(matter, s, mounts);
    std::vector<double> masses;
    Vector row(s.getNU()), MinvRow;
    for (::Eigen::Index i = 0; i < J.rows(); ++i) {
        for (int k = 0; k < s.getNU(); ++k) row[k] = J(i, k);
        matter.multiplyByMInv(s, row, MinvRow);
        double mobility = 0; // J_i M^-1 J_i^T [1/kg]
        for (int k = 0; k < s.getNU(); ++k) mobility += row[k] * MinvRow[k];
        masses.push_back(mobility > 0 ? 1.0 / mobility : INFINITY);
    }
    return masses;
}

} // namespace hydrosim
