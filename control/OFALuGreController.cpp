#include <hydrosim/control/OFALuGreController.h>

#include <hydrosim/control/numerics/Projection.h>

#include <hydrosim/control/numerics/DirectionalDerivative.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace hydrosim {

namespace {

using AD = DirectionalScalar;

void check(bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("OFALuGreController: ") + what);
}

} // namespace

OFALuGreController::OFALuGreController(const OFALuGreParameters& p, const HydraulicDesignModel& model, double Ts)
    : p_(p), model_(model), Ts_(Ts), c1_(model.c1()), c2_(model.c2()), nominal_(p.nominalFriction),
      obs_(p.omega0_rad_per_s, p.omega1_m_per_s2, Ts), friction_(nominal_, p.observer),
      eso_(ESOParameters{p.esoOmega0_rad_per_s, 0.0, 0.0, 0.0}, model, Ts) {
    check(Ts > 0, "sample period must be > 0 s");
    check(p.k1_per_s > 0 && p.k2s_per_s >= 0 && p.k3s_V_s2_per_m >= 0 && p.k4s_per_s >= 0, "gains must be >= 0 (k1 > 0)");
    for (int i = 0; i < 3; ++i) {
        check(p.thetaMin[i] <= p.theta0[i] && p.theta0[i] <= p.thetaMax[i], "needs theta_min <= theta(0) <= theta_max");
        check(p.gamma[i] >= 0, "adaptation rates must be >= 0");
    }
    check(p.frictionBandwidth_rad_per_s > 0, "friction feedforward bandwidth must be > 0 rad/s");
    reset();
}

void OFALuGreController::reset() {
    obs_.reset();
    friction_.reset();
    theta_ = p_.theta0;
    thetaRate_ = {0, 0, 0};
    x3_ = F_ = 0;
    x2_ = e2_ = a2_ = a2dot_ = frictionTarget_ = u_ = frictionVelocity_ = 0;
    started_ = false;
}

template <class T> T OFALuGreController::alpha2(const Alpha2Args<T>& a) const {
    T friction;
    if (filtered()) {
        friction = a.F;
    } else {
        const T& v = p_.frictionFromReference ? a.vd : a.x2;
        const T N = nominal_.relaxationRate(v);
        friction = a.theta3 * v;
        if (p_.frictionCompensation) friction += a.theta1 * a.z1 + a.theta2 * (v - N * a.z2);
    }
    const T x2eq = a.vd - p_.k1_per_s * (a.x1 - a.xd);
    return friction + a.ad - p_.k1_per_s * (a.x2 - a.vd) - p_.k2s_per_s * (a.x2 - x2eq);
}
template double OFALuGreController::alpha2(const Alpha2Args<double>&) const;

// Across the sample that just ended, with the values held over it and the command applied.
void OFALuGreController::advance(double uApplied) {
    if (p_.frictionCompensation) friction_.advance(frictionVelocity_, e2_, Ts_);
    if (p_.adaptation)
        for (int i = 0; i < 3; ++i) theta_[i] = projectedStep(theta_[i], thetaRate_[i], Ts_, p_.thetaMin[i], p_.thetaMax[i]);
    if (eso()) {
        eso_.advanceWithFriction(yNext_, frictionTarget_, uApplied);
        x3_ = eso_.state()(2);
    }
    if (filtered()) {
        const double decay = std::exp(-p_.frictionBandwidth_rad_per_s * Ts_);
        F_ = frictionTarget_ + (F_ - frictionTarget_) * decay;
    }
    if (eso()) return;
    // x^3' = -lambda x^3 + f with f held: exact over Ts.
    const double lambda = c2_ + p_.k4s_per_s;
    const double f = model_.g(uApplied, x3_) * uApplied - c1_ * x2_ + p_.k4s_per_s * a2_;
    x3_ = lambda > 0 ? f / lambda + (x3_ - f / lambda) * std::exp(-lambda * Ts_) : x3_ + f * Ts_;
}

double OFALuGreController::update(const ControllerInput& in) {
    yNext_ = in.y_m;
    if (started_) advance(in.uApplied_V);
    else if (eso()) eso_.initialize(ExtendedStateObserver::Vector4(in.y_m, 0, 0, 0), in.y_m);
    started_ = true;
    if (!eso()) obs_.update(in.y_m);  // with the ESO the velocity observer has no use

    const double x1 = in.y_m, x2 = eso() ? eso_.state()(1) : obs_.velocity();
    const ReferenceSample& r = in.ref;
    const double e1 = x1 - r.x_m, x2eq = r.v_m_per_s - p_.k1_per_s * e1, e2 = x2 - x2eq;
    const double z1 = p_.frictionCompensation ? friction_.z1() : 0.0;
    const double z2 = p_.frictionCompensation ? friction_.z2() : 0.0;
    const double fv = p_.frictionFromReference ? r.v_m_per_s : x2;  // the friction model's velocity
    const double N = nominal_.relaxationRate(fv);
    // OFAC: with the observers off, the estimate of z' would be x^2 itself and turn sigma1 into a
    // viscous term nine times sigma2; in the paper's own grouping OFAC's friction model is the
    // viscous theta3 x2 alone, so the z' regressor is off with the observers.
    const std::array<double, 3> phi{z1, p_.frictionCompensation ? fv - N * z2 : 0.0, fv};
    frictionTarget_ = theta_[0] * phi[0] + theta_[1] * phi[1] + theta_[2] * phi[2];
    for (int i = 0; i < 3; ++i)
        thetaRate_[i] = p_.adaptation ? projectRate(theta_[i], -p_.gamma[i] * phi[i] * e2, p_.thetaMin[i], p_.thetaMax[i]) : 0.0;

    args_ = {x1, x2, theta_[0], theta_[1], theta_[2], z1, z2, r.x_m, r.v_m_per_s, r.a_m_per_s2, F_};
    double x2rate;
    if (eso()) {
        const double e = in.y_m - eso_.state()(0);  // the ESO's own x^2' with this friction model
        x2rate = eso_.state()(2) - frictionTarget_ + eso_.gains()(1) * e;
    } else {
        x2rate = p_.velocityRate == OFALuGreParameters::VelocityRate::Observer ? obs_.pRate() : obs_.velocityRateMeasured();
    }
    dir_ = {x2,
            x2rate,
            thetaRate_[0],
            thetaRate_[1],
            thetaRate_[2],
            p_.frictionCompensation ? friction_.z1Rate(fv, e2) : 0.0,
            p_.frictionCompensation ? friction_.z2Rate(fv, e2) : 0.0,
            r.v_m_per_s,
            r.a_m_per_s2,
            r.j_m_per_s3,
            filtered() ? p_.frictionBandwidth_rad_per_s * (frictionTarget_ - F_) : 0.0};
    const Alpha2Args<AD> ad{seeded(args_.x1, dir_.x1),         seeded(args_.x2, dir_.x2),
                            seeded(args_.theta1, dir_.theta1), seeded(args_.theta2, dir_.theta2),
                            seeded(args_.theta3, dir_.theta3), seeded(args_.z1, dir_.z1),
                            seeded(args_.z2, dir_.z2),         seeded(args_.xd, dir_.xd),
                            seeded(args_.vd, dir_.vd),         seeded(args_.ad, dir_.ad),
                            seeded(args_.F, dir_.F)};
    const AD a2 = alpha2(ad);
    a2_ = a2.value();
    a2dot_ = rateOf(a2);

    const double v = c1_ * x2 + c2_ * x3_ + a2dot_ - (eso() ? eso_.state()(3) : 0.0);
    u_ = v / model_.g(v, x3_) - p_.k3s_V_s2_per_m * (x3_ - a2_);
    x2_ = x2;
    e2_ = e2;
    frictionVelocity_ = fv;
    return u_;
}

std::vector<std::string> OFALuGreController::signalNames() const {
    return {"theta1_hat_per_s2", "theta2_hat_per_s", "theta3_hat_per_s", "x2_hat_m_per_s", "x3_hat_m_per_s2",
            "z1_hat_m",          "z2_hat_m",         "alpha2_m_per_s2",  "alpha2_rate_m_per_s3"};
}
void OFALuGreController::signalValues(double* out) const {
    const double v[] = {theta_[0], theta_[1], theta_[2], x2_, x3_, friction_.z1(), friction_.z2(), a2_, a2dot_};
    std::copy(std::begin(v), std::end(v), out);
}

} // namespace hydrosim
