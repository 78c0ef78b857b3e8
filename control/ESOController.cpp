#include <hydrosim/control/ESOController.h>

#include <hydrosim/control/numerics/DirectionalDerivative.h>

#include <cmath>
#include <stdexcept>

namespace hydrosim {

ESOController::ESOController(const ESOCParameters& p, const HydraulicDesignModel& model, double Ts)
    : p_(p), model_(model), Ts_(Ts), eso_(p.observer, model, Ts) {}

void ESOController::reset() {
    started_ = false;
    tPrev_s_ = 0;
    refVelocityPrev_m_per_s_ = 0;
    eso_.initialize(ExtendedStateObserver::Vector4::Zero(), 0.0);
}

double ESOController::alpha2Rate(const Alpha2Arguments& at, const Alpha2Arguments& dir) const {
    const DirectionalScalar a = alpha2(seeded(at.x1d, dir.x1d), seeded(at.v1d, dir.v1d), seeded(at.a1d, dir.a1d),
                                       seeded(at.x1, dir.x1), seeded(at.x2hat, dir.x2hat));
    return rateOf(a);
}

double ESOController::update(const ControllerInput& in) {
    if (!started_) {
        ExtendedStateObserver::Vector4 x0;
        x0 << in.y_m, 0.0, 0.0, 0.0;
        eso_.initialize(x0, in.y_m);
        started_ = true;
    } else {
        const double dt = in.t_s - tPrev_s_;
        if (std::abs(dt - Ts_) > 1e-6 * Ts_)
            throw std::logic_error("ESOController: samples must come every Ts = " + std::to_string(Ts_) + " s, got " +
                                   std::to_string(dt) + " s");
        eso_.advance(in.y_m, refVelocityPrev_m_per_s_, in.uApplied_V);
    }
    tPrev_s_ = in.t_s;
    refVelocityPrev_m_per_s_ = in.ref.v_m_per_s;

    const ExtendedStateObserver::Vector4& x = eso_.state();
    // xh2' does not depend on u.
    const double x2hatRate = eso_.derivative(in.y_m, in.ref.v_m_per_s, 0.0)(1);
    const Alpha2Arguments at{in.ref.x_m, in.ref.v_m_per_s, in.ref.a_m_per_s2, in.y_m, x(1)};
    const Alpha2Arguments dir{in.ref.v_m_per_s, in.ref.a_m_per_s2, in.ref.j_m_per_s3, x(1), x2hatRate};
    const double a2 = alpha2(at);
    const double a2rate = alpha2Rate(at, dir);
    const double numerator =
        model_.c1() * x(1) + model_.c2() * x(2) - x(3) + a2rate - p_.v3_per_s * (x(2) - a2);  // [m/s^3]
    return numerator / model_.g(numerator, x(2));
}

std::vector<std::string> ESOController::signalNames() const {
    return {"eso_x1_m", "eso_x2_m_per_s", "eso_x3_m_per_s2", "eso_x4_m_per_s3"};
}
void ESOController::signalValues(double* out) const {
    const ExtendedStateObserver::Vector4& x = eso_.state();
    for (int i = 0; i < 4; ++i) out[i] = x(i);
}

} // namespace hydrosim
