// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/ActuatorJacobian.h>

#include <Eigen/Dense>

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

::Eigen::MatrixXd constraintJacobian(const SimbodyMatterSubsystem& matter, const State& s) {
    Matrix Gs;
    if (matter.getNumConstraints() > 0) matter.calcG(s, Gs);
    ::Eigen::MatrixXd G(Gs.nrow(), s.getNU());
    for (int r = 0; r < Gs.nrow(); ++r)
        for (int k = 0; k < s.getNU(); ++k) G(r, k) = Gs(r, k);
    return G;
}

std::vector<double> effectiveActuatorMasses(const SimbodyMatterSubsystem& matter, const State& s,
                                            const std::vector<ActuatorMount>& mounts, const PointMass* added) {
    const ::Eigen::MatrixXd J = actuatorLengthJacobian(matter, s, mounts);
    const int nu = s.getNU();
    std::vector<double> masses;
    if (matter.getNumConstraints() == 0 && !added) {
        Vector row(nu), MinvRow;
        for (::Eigen::Index i = 0; i < J.rows(); ++i) {
            for (int k = 0; k < nu; ++k) row[k] = J(i, k);
            matter.multiplyByMInv(s, row, MinvRow);
            double mobility = 0; // J_i M^-1 J_i^T [1/kg]
            for (int k = 0; k < nu; ++k) mobility += row[k] * MinvRow[k];
            masses.push_back(mobility > 0 ? 1.0 / mobility : INFINITY);
        }
        return masses;
    }
    // The mobility M^-1, restricted by the constraints where there are any (G u' = b): the
    // accelerations a force f gives are P f with P = M^-1 - M^-1 G^T (G M^-1 G^T)^+ G M^-1, the
    // pseudo-inverse because a planar linkage's ball closures are redundant.
    ::Eigen::MatrixXd Minv(nu, nu);
    if (added) {
        Matrix Ms, Js;
        matter.calcM(s, Ms);
        matter.calcStationJacobian(s, added->at.body, added->at.point, Js);
        ::Eigen::MatrixXd M(nu, nu), Jp(3, nu);
        for (int r = 0; r < nu; ++r)
            for (int k = 0; k < nu; ++k) M(r, k) = Ms(r, k);
        for (int r = 0; r < 3; ++r)
            for (int k = 0; k < nu; ++k) Jp(r, k) = Js(r, k);
        M.noalias() += added->mass_kg * Jp.transpose() * Jp;
        Minv = M.ldlt().solve(::Eigen::MatrixXd::Identity(nu, nu));
    } else {
        Vector unit(nu, 0.0), column;
        for (int k = 0; k < nu; ++k) {
            unit[k] = 1;
            matter.multiplyByMInv(s, unit, column);
            unit[k] = 0;
            for (int r = 0; r < nu; ++r) Minv(r, k) = column[r];
        }
    }
    ::Eigen::MatrixXd P = Minv;
    const ::Eigen::MatrixXd G = constraintJacobian(matter, s);
    if (G.rows() > 0) {
        const ::Eigen::MatrixXd GMinv = G * Minv;
        const ::Eigen::MatrixXd S = GMinv * G.transpose();
        P -= GMinv.transpose() * S.completeOrthogonalDecomposition().pseudoInverse() * GMinv;
    }
    for (::Eigen::Index i = 0; i < J.rows(); ++i) {
        const double mobility = J.row(i) * P * J.row(i).transpose(); // J_i P J_i^T [1/kg]
        // Rounding leaves a mobility of order 1e-16 of M^-1's where the constraints forbid the motion.
        masses.push_back(mobility > 1e-12 * std::max(1.0, Minv.norm()) * J.row(i).squaredNorm() ? 1.0 / mobility
                                                                                                : INFINITY);
    }
    return masses;
}

} // namespace hydrosim
