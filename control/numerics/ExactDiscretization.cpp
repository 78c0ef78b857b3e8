// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/numerics/ExactDiscretization.h>

#include <unsupported/Eigen/MatrixFunctions>

#include <stdexcept>

namespace hydrosim {

ExactDiscretization::ExactDiscretization(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double Ts) {
    const Eigen::Index n = A.rows(), m = B.cols();
    if (A.cols() != n || B.rows() != n || !(Ts > 0))
        throw std::invalid_argument("ExactDiscretization: A must be square, B must have A's rows, Ts > 0");
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
    M.topLeftCorner(n, n) = A;
    M.block(0, n, n, m) = B;
    M.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m) / Ts;
    const Eigen::MatrixXd E = (M * Ts).exp();
    Phi = E.topLeftCorner(n, n);
    Gamma0 = E.block(0, n, n, m);
    Gamma1 = E.block(0, n + m, n, m);
}

} // namespace hydrosim
