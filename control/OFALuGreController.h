#pragma once
// Output feedback adaptive robust control with LuGre friction compensation (the paper's OFALuGre,
// CONTROLLERS.md steps 1-8; paper Eq. 15-31). With frictionCompensation = false it is the paper's
// OFAC: z^1 = z^2 = 0 and phi1 = [0, 0, x^2] (the viscous model; see update()), the same law otherwise.
//   velocity     control/estimators/VelocityObserver (Eq. 15)
//   friction     control/estimators/DualFrictionObserver (Eq. 16-17)
//   errors       e1 = y - x1d, x2eq = x1d' - k1 e1, e^2 = x^2 - x2eq               (Eq. 18)
//   virtual      a2 = th^T phi1 + x1d'' - k1 (x^2 - x1d') - k2s (x^2 - x2eq),
//                phi1 = [z^1, x^2 - N(x^2) z^2, x^2]                                (Eq. 21, 28)
//   adaptation   th' = Proj(-Gamma phi1 e^2), thmin <= th <= thmax                 (Eq. 11-14)
//   pressure     x^3' = g(u, x^3) u - c1 x^2 - c2 x^3 - k4s (x^3 - a2)
//   command      u = (c1 x^2 + c2 x^3 + a2'c) / g(., x^3) - k3s (x^3 - a2)          (Eq. 31)
// a2'c, the computable part of da2/dt (Eq. 30), is the forward-mode AutoDiff derivative of one
// function evaluating a2 along (x1 -> x^2, x^2 -> x^2', th -> th', z^ -> z^', x1d -> its rates).
// States: x^1 [m], p [m/s] (observer), z^1, z^2 [m], th1 [1/s^2], th2, th3 [1/s], x^3 [m/s^2],
// and F [m/s^2] when the friction feedforward is band-limited.
// Across a sample: the observer and the friction estimates exactly (see their headers), x^3 by
// the exact exponential of its linear part with its inputs held, th by one projected Euler step
// (its rates are slow); all with the command actually held over that sample.
// The paper's law with the paper's gains saturates the valve on the simulated plant; the options
// below (the ESOC's extended state observer for x^2 and x^3, friction on the reference velocity,
// a band limit on the friction feedforward) are the modifications README "Controllers" measures.
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/estimators/DualFrictionObserver.h>
#include <hydrosim/control/estimators/ExtendedStateObserver.h>
#include <hydrosim/control/HydraulicDesignModel.h>
#include <hydrosim/control/estimators/VelocityObserver.h>
#include <hydrosim/physics/LuGreFriction.h>

#include <array>
#include <cmath>

namespace hydrosim {

struct OFALuGreParameters {
    // Paper Sect. 4.
    double k1_per_s = 500, k2s_per_s = 3000, k3s_V_s2_per_m = 0.015, k4s_per_s = 400;
    double omega0_rad_per_s = 300, omega1_m_per_s2 = 0.01;
    std::array<double, 3> thetaMin{-1e7, 500, 100}, thetaMax{1e7, 1500, 200}, theta0{8e6, 1200, 150};
    std::array<double, 3> gamma{2e7, 4e8, 2e3};
    DualFrictionObserverParameters observer;
    LuGreParameters nominalFriction;       // g_s and the sigma0 inside N (sigma1, sigma2 unused)

    bool frictionCompensation = true;      // false: OFAC
    bool adaptation = true;
    // How x^2' is formed for a2'c: the paper's computable part p' alone, or p' + w0 (y' - x^2)
    // with y' the measured rate over the last sample.
    enum class VelocityRate { Observer, Measured } velocityRate = VelocityRate::Measured;
    // Bandwidth [rad/s] of a first-order filter on the friction feedforward th^T phi1 before it
    // enters a2, so that a2'c carries its rate w_f (target - F) and no more; INFINITY = the
    // paper's law (th^T phi1 enters a2 and is differentiated through N, z^ and th).
    double frictionBandwidth_rad_per_s = INFINITY;
    // Evaluate the friction regressor phi1 and drive the dual observer with the reference velocity
    // x1d' instead of x^2 (desired compensation, as in Yao's DCARC). The paper's law (false) feeds
    // the estimated bristle spring theta1 z^1 (8e6 1/s^2) back through x^2: any mismatch with the
    // plant's bristles is a stiffness fifty times the loop's own k1 k2s, of either sign.
    bool frictionFromReference = false;
    // The state estimates: the paper's (velocity observer and the model-only x^3 above), or the
    // ESOC's extended state observer (control/estimators/ExtendedStateObserver) at bandwidth esoOmega0 with
    // this controller's friction estimate th^T phi1 as its friction model; then x^2, x^3 and the
    // lumped disturbance x^4 come from it, x^2' is its own, and u gains -x^4/g as in the ESOC.
    enum class StateObserver { Paper, ESO } stateObserver = StateObserver::Paper;
    double esoOmega0_rad_per_s = 800;
};

class OFALuGreController : public Controller {
public:
    OFALuGreController(const OFALuGreParameters& p, const HydraulicDesignModel& model, double samplePeriod_s);
    std::string name() const override { return p_.frictionCompensation ? "OFALuGre" : "OFAC"; }
    void reset() override;
    double update(const ControllerInput& in) override;
    std::vector<std::string> signalNames() const override;
    void signalValues(double* out) const override;

    // a2 at one set of arguments; public so that a test can compare its AD rate with differences.
    template <class T> struct Alpha2Args {
        T x1, x2, theta1, theta2, theta3, z1, z2, xd, vd, ad, F;
    };
    template <class T> T alpha2(const Alpha2Args<T>& a) const;
    // The arguments of the last update and the direction a2'c was taken along.
    const Alpha2Args<double>& lastArgs() const { return args_; }
    const Alpha2Args<double>& lastDirection() const { return dir_; }
    double lastAlpha2() const { return a2_; }
    double lastAlpha2Rate() const { return a2dot_; }
    const std::array<double, 3>& theta() const { return theta_; }
    const VelocityObserver& velocityObserver() const { return obs_; }
    const DualFrictionObserver& frictionObserver() const { return friction_; }

private:
    bool filtered() const { return std::isfinite(p_.frictionBandwidth_rad_per_s); }
    bool eso() const { return p_.stateObserver == OFALuGreParameters::StateObserver::ESO; }
    void advance(double uApplied_V);

    OFALuGreParameters p_;
    HydraulicDesignModel model_;
    double Ts_, c1_, c2_;
    LuGreFriction nominal_;
    VelocityObserver obs_;
    DualFrictionObserver friction_;
    ExtendedStateObserver eso_;

    bool started_ = false;
    std::array<double, 3> theta_{}, thetaRate_{};
    double x3_ = 0, F_ = 0;
    // Held from the last sample for the advance across the next one.
    double yNext_ = 0, x2_ = 0, e2_ = 0, a2_ = 0, a2dot_ = 0, frictionTarget_ = 0, u_ = 0, frictionVelocity_ = 0;
    Alpha2Args<double> args_{}, dir_{};
};

} // namespace hydrosim
