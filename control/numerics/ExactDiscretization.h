// SPDX-License-Identifier: Apache-2.0
#pragma once
// Exact discretisation of a linear observer x' = A x + B w over one sample period Ts, for inputs
// held constant (zero-order hold) or moving linearly between two samples (first-order hold):
//   x[k+1] = Phi x[k] + Gamma0 w[k] + Gamma1 (w[k+1] - w[k])
// Phi = e^(A Ts), Gamma0 = \int_0^Ts e^(A s) ds B, Gamma1 = \int_0^Ts e^(A (Ts - s)) B s/Ts ds, all
// from one matrix exponential of the augmented matrix [[A, B, 0], [0, 0, I/Ts], [0, 0, 0]] Ts
// (Eigen's MatrixFunctions). Exact for any stiffness, so high-gain observers are stable at Ts.
#include <Eigen/Core>

namespace hydrosim {

struct ExactDiscretization {
    Eigen::MatrixXd Phi, Gamma0, Gamma1;
    ExactDiscretization() = default;
    ExactDiscretization(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double Ts_s);
};

} // namespace hydrosim
