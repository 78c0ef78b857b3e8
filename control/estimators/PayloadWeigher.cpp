// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/estimators/PayloadWeigher.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrosim {

namespace {

// Typical magnitudes of the regressors, so that the normal equations are O(1) in every entry:
// gamma [N/kg], the smoothed sign [-], v_ref [m/s], a_ref [m/s^2].
constexpr double kScale[4] = {10.0, 1.0, 0.01, 0.01};
// The prior's weight on every unknown, in scaled units (about 1e-11 of one row's): it keeps the
// nuisance columns solvable while the arm is at rest, and moves no estimate the rows determine.
constexpr double kPrior = 1e-9;
// The normal equations are solved this often [s] (and at the rest weighing): the estimate moves
// over forget_time, seconds, and a solve costs as much as a sample's rows many times over.
constexpr double kSolvePeriod_s = 0.01;

} // namespace

PayloadWeigher::PayloadWeigher(const PayloadWeigherParameters& p, int actuators, double Ts) : p_(p), n_(actuators) {
    if (!(p.min_kg <= p.initial_kg && p.initial_kg <= p.max_kg))
        throw std::invalid_argument("PayloadWeigher: needs min <= initial <= max");
    if (!(p.frictionVelocity_m_per_s > 0) || !(p.forgetTime_s >= 0) || !(p.restWeight_s >= 0) ||
        !(p.resolution_kg >= 0) || !(Ts > 0) || actuators < 1)
        throw std::invalid_argument(
            "PayloadWeigher: needs v_s > 0, forget_time, rest_weight, resolution >= 0, Ts > 0 "
            "and an actuator");
    forget_ = p.forgetTime_s > 0 ? std::exp(-Ts / p.forgetTime_s) : 1.0;
    restRows_ = p.restWeight_s / Ts;
    solveEvery_ = std::max(1L, std::lround(kSolvePeriod_s / Ts));
    reset();
}

void PayloadWeigher::reset() {
    const int N = 1 + 3 * n_;
    A_ = Eigen::MatrixXd::Identity(N, N) * kPrior;
    b_ = Eigen::VectorXd::Zero(N);
    b_(0) = kPrior * p_.initial_kg * kScale[0];
    started_ = false;
    rowsSinceSolve_ = 0;
    estimate_kg_ = p_.initial_kg;
}

void PayloadWeigher::update(const std::vector<double>& forces, const std::vector<LoadSample>& loads,
                            const std::vector<ReferenceSample>& refs) {
    if (int(forces.size()) != n_ || int(loads.size()) != n_ || int(refs.size()) != n_)
        throw std::invalid_argument("PayloadWeigher: one force, load and reference per actuator");
    if (p_.frozen) return;
    const bool atRest = !started_;
    started_ = true;
    if (atRest && !(restRows_ > 0)) return;
    // The old rows fade; the prior stays as it is.
    A_ *= forget_;
    b_ *= forget_;
    A_.diagonal().array() += kPrior * (1 - forget_);
    b_(0) += kPrior * (1 - forget_) * p_.initial_kg * kScale[0];
    const double w = atRest ? restRows_ : 1.0;
    for (int i = 0; i < n_; ++i) {
        const std::size_t k = std::size_t(i);
        const double y = forces[k] - loads[k].force_N;
        const ReferenceSample& r = refs[k];
        // At rest the friction and the inertia are zero, whatever the reference's acceleration says.
        const double row[4] = {loads[k].payloadRegressor_N_per_kg / kScale[0],
                               atRest ? 0.0 : std::tanh(r.v_m_per_s / p_.frictionVelocity_m_per_s) / kScale[1],
                               atRest ? 0.0 : r.v_m_per_s / kScale[2], atRest ? 0.0 : r.a_m_per_s2 / kScale[3]};
        if (!std::isfinite(y) || !std::isfinite(row[0] + row[1] + row[2] + row[3])) continue; // a missing reading
        const int c[4] = {0, 1 + 3 * i, 2 + 3 * i, 3 + 3 * i};
        for (int j = 0; j < 4; ++j) {
            b_(c[j]) += w * row[j] * y;
            for (int l = 0; l < 4; ++l) A_(c[j], c[l]) += w * row[j] * row[l];
        }
    }
    if (!atRest && ++rowsSinceSolve_ < solveEvery_) return;
    rowsSinceSolve_ = 0;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A_);
    if (ldlt.info() != Eigen::Success) return; // keep the last estimate
    const double m = ldlt.solve(b_)(0) / kScale[0];
    if (!std::isfinite(m)) return;
    // Reported in steps of the resolution, and moved only when the solution leaves the step
    // reported by more than one (hysteresis): no step chatters between two values, and an arm
    // with no payload reports 0 exactly, not the rounding of its rest weighing.
    const double target = std::clamp(m, p_.min_kg, p_.max_kg);
    if (!(p_.resolution_kg > 0)) estimate_kg_ = target;
    else if (atRest || std::abs(target - estimate_kg_) > p_.resolution_kg)
        estimate_kg_ = std::clamp(std::round(target / p_.resolution_kg) / (1 / p_.resolution_kg), p_.min_kg, p_.max_kg);
}

} // namespace hydrosim
