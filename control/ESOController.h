#pragma once
// ESOC: the extended-state-observer-based backstepping controller of Yao, Jiao, Ma (IEEE TIE 2014,
// the paper's ref. [33]; the paper's Eq. 45-47), exactly as CONTROLLERS.md "ESOC" writes it.
//
// Observer: control/estimators/ExtendedStateObserver (state xh = [xh1 m, xh2 m/s, xh3 m/s^2, xh4 m/s^3],
// exact discretisation per sample with y on a first-order hold). Control law at each sample:
//
//   z1   = x1 - x1d                 (x1 = y, the sampled position)                     [m]
//   x2eq = x1d' - v1 z1                                                                 [m/s]
//   alpha2 = (bv xh2 + fc atan(bs x1d'))/M + x1d'' - v1 xh2 + v1 x1d' - v2 (xh2 - x2eq)  [m/s^2]
//   alpha2c' = d alpha2/dt + (d alpha2/d x1) xh2 + (d alpha2/d xh2) xh2'                 [m/s^3]
//              with xh2' = xh3 + phi2(xh) + 6 w0^2 (y - xh1), the observer's own derivative,
//              and the reference derivatives up to x1d''' (ControllerInput::ref)
//   u    = [c1 xh2 + c2 xh3 - xh4 + alpha2c' - v3 (xh3 - alpha2)] / g(u, xh3)             [V]
//          g's sign(u) taken from the numerator (g > 0), so no implicit solve is needed.
//
// alpha2c' is the directional derivative of ONE templated function, alpha2(), along
// (x1d, x1d', x1d'', x1, xh2) -> (x1d', x1d'', x1d''', xh2, xh2'), by Eigen's forward-mode
// AutoDiff with one direction; no partial derivative is written by hand.
//
// State: the observer, the previous sample's reference velocity (the observer's atan input is
// frozen at t_k) and whether the first sample has been seen. At the first sample the observer
// starts at xh = [y0, 0, 0, 0] (the plant starts at rest with PL = 0, PLANT.md); from then on
// each update(in) first propagates the observer from the previous sample to in.t_s with
// in.uApplied_V (the command actually held, after saturation), then computes the command.
// Samples must come every Ts (std::logic_error otherwise).
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/estimators/ExtendedStateObserver.h>
#include <hydrosim/control/HydraulicDesignModel.h>

namespace hydrosim {

struct ESOCParameters {
    double v1_per_s = 500, v2_per_s = 400, v3_per_s = 200;      // paper Sect. 4
    ESOParameters observer;                                     // w0 = 200 rad/s; bv, fc, bs of phi
};

class ESOController : public Controller {
public:
    ESOController(const ESOCParameters& p, const HydraulicDesignModel& model, double samplePeriod_s);
    std::string name() const override { return "ESOC"; }
    void reset() override;
    double update(const ControllerInput& in) override;
    // The observer states: eso_x1_m, eso_x2_m_per_s, eso_x3_m_per_s2, eso_x4_m_per_s3.
    std::vector<std::string> signalNames() const override;
    void signalValues(double* out) const override;

    // The point alpha2 is evaluated at, or (as a direction) the rates of its arguments.
    struct Alpha2Arguments {
        double x1d = 0;    // [m]        (direction: x1d'   [m/s])
        double v1d = 0;    // x1d' [m/s] (direction: x1d''  [m/s^2])
        double a1d = 0;    // x1d''      (direction: x1d''' [m/s^3])
        double x1 = 0;     // y [m]      (direction: xh2    [m/s])
        double x2hat = 0;  // xh2 [m/s]  (direction: xh2'   [m/s^2])
    };

    // alpha2 [m/s^2], the virtual control for x3: the one function alpha2c' is differentiated from.
    template <class T>
    T alpha2(const T& x1d, const T& v1d, const T& a1d, const T& x1, const T& x2hat) const {
        const T z1 = x1 - x1d;
        const T x2eq = v1d - p_.v1_per_s * z1;
        return eso_.nominalFrictionPerMass(x2hat, v1d) + a1d - p_.v1_per_s * x2hat + p_.v1_per_s * v1d -
               p_.v2_per_s * (x2hat - x2eq);
    }
    double alpha2(const Alpha2Arguments& a) const { return alpha2(a.x1d, a.v1d, a.a1d, a.x1, a.x2hat); }
    // Its directional derivative at `at` along `direction` by forward-mode AutoDiff [m/s^3].
    double alpha2Rate(const Alpha2Arguments& at, const Alpha2Arguments& direction) const;

    const ExtendedStateObserver& observer() const { return eso_; }
    const ESOCParameters& parameters() const { return p_; }

private:
    ESOCParameters p_;
    HydraulicDesignModel model_;
    double Ts_;
    ExtendedStateObserver eso_;
    bool started_ = false;
    double tPrev_s_ = 0;
    double refVelocityPrev_m_per_s_ = 0;
};

} // namespace hydrosim
