// SPDX-License-Identifier: Apache-2.0
#pragma once
// An indirect estimate of a payload's mass m_p from the cylinders' chamber pressure transducers,
// pooled over every actuator of a mechanism, as excavators' load-weighing systems do
// (docs/mechanisms.md "A payload the controllers do not know"; the indirect adaptation of Mohanty
// and Yao, IEEE TCST 19(3), 2011). Position alone does not give it: the weight is a constant
// force, which the pressures' dynamics leave unobserved up to a constant. Along actuator i
// (docs/design/mechanism-control.md) the force the pressures give, F_i = P1 A1 - P2 A2, less the
// model's load p_i(q), is
//   F_i - p_i(q) = m_p gamma_i(q) + c_i tanh(v_i / v_s) + b_i v_i + m_i a_i + r_i
// with each actuator's unknown friction (Coulomb and viscous, along its reference velocity v_i,
// which the rod follows to micrometres) and inertia (along its reference acceleration a_i) as
// nuisance parameters, and r_i what is left (friction's presliding, the linkage's coupling).
// One m_p for all: least squares over every actuator's rows, in which each counts by its
// information gamma_i^2, so that the excavator's stick (gamma -5.7 N/kg, and rows its coupling
// biases) barely moves what the boom (31.6 N/kg) and the bucket (20.1) weigh.
// The first sample is the arm at rest at its static start (docs/design/mechanisms.md): friction
// and inertia are zero there, so its rows F_i - p_i = m_p gamma_i weigh the payload exactly, and
// they count as rest_weight seconds of rows. The rows since then refine the estimate, all of them
// forgotten over forget_time, so that the rest weighing gives way to the motion's.
//
// State: the normal equations A = sum w phi phi^T, b = sum w phi y (forgotten, with a weak prior
// that keeps the nuisance columns solvable while they are zero), phi = [gamma_i, tanh(v_i/v_s),
// v_i, a_i] in m_p's and actuator i's columns (1 + 3 n unknowns, scaled to O(1)); whether the
// first sample has been seen and the samples since the last solve (every 10 ms); the estimate
// m^_p [kg], within [min, max] (initial, if frozen), reported in steps of the resolution as a
// load-weighing display does.
#include <hydrosim/control/Controller.h>

#include <Eigen/Core>

#include <vector>

namespace hydrosim {

struct PayloadWeigherParameters {
    double min_kg = 0, max_kg = 0, initial_kg = 0; // the estimate's bounds, and its value before a sample
    double forgetTime_s = 2.0; // the rows' memory (exponential forgetting); 0: no forgetting
    double restWeight_s = 4.0; // the rest weighing counts as this many seconds of moving rows; 0: none
    double resolution_kg = 0.1; // the estimate's step (and hysteresis); 0: continuous
    double frictionVelocity_m_per_s = 1e-3; // v_s, the Coulomb regressor's smoothing
    bool frozen = false; // hold the estimate at initial (the sweep that shows what weighing is worth)
};

class PayloadWeigher {
public:
    // std::invalid_argument unless min <= initial <= max, forget_time, rest_weight >= 0, v_s, Ts > 0.
    PayloadWeigher(const PayloadWeigherParameters& p, int actuators, double samplePeriod_s);
    // Back to the start: the next sample is the rest weighing.
    void reset();
    // One sample: per actuator, the force its transducers give [N], the model's load and
    // regressor at the sampled pose, its reference. The estimate after it is estimate_kg().
    void update(const std::vector<double>& forces_N, const std::vector<LoadSample>& loads,
                const std::vector<ReferenceSample>& refs);
    double estimate_kg() const { return estimate_kg_; }
    const PayloadWeigherParameters& parameters() const { return p_; }

private:
    PayloadWeigherParameters p_;
    int n_;
    double forget_; // a row's weight after one more sample, exp(-Ts/forget_time)
    double restRows_; // the rest weighing's weight, in rows: rest_weight / Ts
    Eigen::MatrixXd A_;
    Eigen::VectorXd b_;
    bool started_ = false;
    long solveEvery_ = 1, rowsSinceSolve_ = 0; // samples between solves of the normal equations
    double estimate_kg_ = 0;
};

} // namespace hydrosim
