// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/MechanismLoadModel.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace hydrosim {

using namespace SimTK;

namespace {

// The pose fits the strokes when every length is within this of its stroke [m]: far below any
// sensor's resolution (5 nm), so the load is that of the pose the sensors give.
constexpr double kPoseTolerance_m = 1e-10;
constexpr int kMaxNewtonSteps = 20;
// Chord steps with the last sample's J before the Newton steps refresh it: its error over one
// sample's motion is ~1e-4, so two steps take the residual from micrometres below the tolerance.
constexpr int kChordSteps = 3;

} // namespace

MechanismLoadModel::MechanismLoadModel(const UrdfMechanism& urdf, const Vec3& gravity,
                                       const std::vector<std::pair<Station, Station>>& actuators,
                                       const std::vector<double>& midLengths, const std::optional<Station>& payload)
    : urdf_(urdf), matter_(system_), forces_(system_), gravity_(forces_, matter_, gravity), g_(gravity),
      mid_(midLengths) {
    if (actuators.size() != midLengths.size() || actuators.empty())
        throw std::invalid_argument("MechanismLoadModel: one mid-stroke length per actuator, at least one actuator");
    urdf_.addTo(matter_);
    for (const auto& [barrel, rod] : actuators)
        mounts_.push_back({{urdf_.body(barrel.link).getMobilizedBodyIndex(), barrel.point},
                           {urdf_.body(rod.link).getMobilizedBodyIndex(), rod.point}});
    if (payload) payload_ = BodyStation{urdf_.body(payload->link).getMobilizedBodyIndex(), payload->point};
    system_.realizeTopology();
    state_ = system_.getDefaultState();
    system_.realizeModel(state_);
    loads_.resize(mounts_.size());
    previous_.resize(mounts_.size());
}

void MechanismLoadModel::reset(const Vector& q) {
    state_.updQ() = q;
    qPrevious_.resize(0);
    started_ = false;
    factored_ = false;
    tPrevious_s_ = 0;
}

void MechanismLoadModel::factorJacobian() {
    const ::Eigen::MatrixXd J = actuatorLengthJacobian(matter_, state_, mounts_);
    if (matter_.getNumConstraints() == 0) {
        jacobian_.compute(J);
    } else {
        // Through the constraints: the lengths' rows and the position constraints' (P = d(perr)/du),
        // for the pose (J du = dl, P du = -perr) and the loads ([J^T P^T] (F, lambda) = -f).
        Matrix P;
        matter_.calcP(state_, P);
        ::Eigen::MatrixXd A(J.rows() + P.nrow(), J.cols());
        A.topRows(J.rows()) = J;
        for (int r = 0; r < P.nrow(); ++r)
            for (int k = 0; k < P.ncol(); ++k) A(J.rows() + r, k) = P(r, k);
        jacobian_.compute(A);
    }
    factored_ = true;
}

std::vector<double> MechanismLoadModel::lengths() const {
    std::vector<double> l;
    for (const ActuatorMount& m : mounts_) {
        const Vec3 a = matter_.getMobilizedBody(m.barrel.body).findStationLocationInGround(state_, m.barrel.point);
        const Vec3 b = matter_.getMobilizedBody(m.rod.body).findStationLocationInGround(state_, m.rod.point);
        l.push_back((b - a).norm());
    }
    return l;
}

void MechanismLoadModel::evaluate(std::vector<LoadSample>& out) {
    const int nu = state_.getNU(), n = int(mounts_.size());
    // The generalized forces of gravity on the links, and of one kilogram at the payload point.
    Vector f, fp(nu, 0.0);
    matter_.multiplyBySystemJacobianTranspose(state_, gravity_.getBodyForces(state_), f);
    if (payload_) matter_.multiplyByStationJacobianTranspose(state_, payload_->body, payload_->point, g_, fp);
    ::Eigen::MatrixXd rhs(nu, 2);
    for (int k = 0; k < nu; ++k) {
        rhs(k, 0) = -f[k];
        rhs(k, 1) = -fp[k];
    }
    const ::Eigen::MatrixXd F = jacobian_.transpose().solve(rhs); // rows n.. are the constraints' multipliers
    for (int i = 0; i < n; ++i) {
        out[std::size_t(i)].force_N = F(i, 0);
        out[std::size_t(i)].payloadRegressor_N_per_kg = F(i, 1);
        out[std::size_t(i)].rate_N_per_s = out[std::size_t(i)].payloadRegressorRate_N_per_kg_s = 0;
    }
}

const std::vector<LoadSample>& MechanismLoadModel::update(const std::vector<double>& strokes, double t) {
    if (strokes.size() != mounts_.size()) throw std::invalid_argument("MechanismLoadModel: one stroke per actuator");
    const int n = int(mounts_.size());
    Vector du(state_.getNU()), dq;
    // The guess: the last pose moved on as over the last sample (the samples are evenly spaced),
    // which leaves a residual of nanometres where the last pose alone leaves micrometres.
    if (started_ && qPrevious_.size() == state_.getNQ()) {
        qStep_ = state_.getQ();
        qStep_ -= qPrevious_;
        qPrevious_ = state_.getQ();
        state_.updQ() += qStep_;
        matter_.normalizeQuaternions(state_);
    } else {
        qPrevious_ = state_.getQ();
    }
    if (!factored_) {
        system_.realize(state_, Stage::Position);
        factorJacobian();
    }
    for (int step = 0;; ++step) {
        system_.realize(state_, Stage::Position);
        const std::vector<double> l = lengths();
        const int mp = int(jacobian_.rows()) - n; // position constraint equations
        const Vector& pErr = state_.getQErr(matter_.getMySubsystemIndex()); // perr first, then quaternions'
        ::Eigen::VectorXd r(n + mp);
        double worst = 0;
        for (int i = 0; i < n; ++i) {
            r(i) = strokes[std::size_t(i)] + mid_[std::size_t(i)] - l[std::size_t(i)];
            worst = std::max(worst, std::abs(r(i)));
        }
        for (int k = 0; k < mp; ++k) {
            r(n + k) = -pErr[k];
            worst = std::max(worst, std::abs(r(n + k)));
        }
        if (worst <= kPoseTolerance_m) break;
        if (step == kMaxNewtonSteps || !std::isfinite(worst)) {
            char buf[200];
            std::snprintf(
                buf, sizeof buf,
                "the controllers' model finds no pose for the sampled strokes at t = %.6f s (a length %.3g m off "
                "after %d Newton steps)",
                t, worst, step);
            throw std::runtime_error(buf);
        }
        if (step >= kChordSteps) factorJacobian();
        const ::Eigen::VectorXd step_u = jacobian_.solve(r);
        for (int k = 0; k < du.size(); ++k) du[k] = step_u(k);
        matter_.multiplyByN(state_, false, du, dq);
        state_.updQ() += dq;
        matter_.normalizeQuaternions(state_);
    }
    factorJacobian();
    evaluate(loads_);
    if (started_ && t > tPrevious_s_) {
        const double dt = t - tPrevious_s_;
        for (std::size_t i = 0; i < loads_.size(); ++i) {
            loads_[i].rate_N_per_s = (loads_[i].force_N - previous_[i].force_N) / dt;
            loads_[i].payloadRegressorRate_N_per_kg_s =
                (loads_[i].payloadRegressor_N_per_kg - previous_[i].payloadRegressor_N_per_kg) / dt;
        }
    }
    previous_ = loads_;
    tPrevious_s_ = t;
    started_ = true;
    return loads_;
}

void MechanismLoadModel::setPose(const Vector& q) {
    state_.updQ() = q;
    system_.realize(state_, Stage::Position);
}

std::vector<LoadSample> MechanismLoadModel::at(const Vector& q) {
    setPose(q);
    factorJacobian();
    std::vector<LoadSample> out(mounts_.size());
    evaluate(out);
    return out;
}

std::vector<double> MechanismLoadModel::payloadInertiaRatios(double m_kg) {
    std::vector<double> ratio(mounts_.size(), 1.0);
    if (!payload_ || !(m_kg > 0)) return ratio;
    const std::vector<double> bare = effectiveActuatorMasses(matter_, state_, mounts_);
    const PointMass added{*payload_, m_kg};
    const std::vector<double> loaded = effectiveActuatorMasses(matter_, state_, mounts_, &added);
    for (std::size_t i = 0; i < ratio.size(); ++i)
        if (std::isfinite(bare[i]) && std::isfinite(loaded[i]) && loaded[i] > 0) ratio[i] = bare[i] / loaded[i];
    return ratio;
}

std::vector<double> MechanismLoadModel::effectiveMasses_kg(const Vector& q) {
    setPose(q);
    return effectiveActuatorMasses(matter_, state_, mounts_);
}

} // namespace hydrosim
