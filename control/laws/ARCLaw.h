// SPDX-License-Identifier: Apache-2.0
#pragma once
// The paper's backstepping adaptive robust law (docs/design/controllers.md steps 2, 6, 8; paper Eq. 18-31):
//   e1 = y - x1d,  x2eq = x1d' - k1 e1,  e^2 = x^2 - x2eq                               (Eq. 18)
//   a2 = F/M + x1d'' - k1 (x^2 - x1d') - k2s (x^2 - x2eq)                               (Eq. 21, 28)
// (k2s scheduled on a weighed payload's inertia where the file says so: k2s_mass_exponent)
//   u  = (c1 x^2 + c2 x^3 + a2'c - d) / g(., x^3) - k3s (x^3 - a2)                      (Eq. 31)
// with F/M the friction block's estimate (or its band limit), d the estimator's disturbance (0
// for the paper's estimator), and a2'c, the computable part of da2/dt (Eq. 30), the AutoDiff
// directional derivative of alpha2() along the estimates' rates (control/ComposedController).
// No state.
#include <hydrosim/control/HydraulicDesignModel.h>

#include <cmath>

namespace hydrosim {

struct ARCLawParameters {
    double k1_per_s = 500, k2s_per_s = 3000, k3s_V_s2_per_m = 0.015; // paper Sect. 4
    // k3s as written: per unit of x3 (V s^2/m, the paper's) or of force (V/N, k3sPhysical), which
    // ControllerFactory turns into V s^2/m with the design mass (k3s M), so that one value gives
    // the same pressure-loop rate k3s g on any load: g M does not depend on M.
    bool k3sPhysical = false;
    // Where a payload is weighed: k2s times r^kappa, r the actuator's effective mass without the
    // payload over that with it (control/ComposedController); 0: k2s as written.
    double k2sMassExponent = 0;
};

class ARCLaw {
public:
    explicit ARCLaw(const ARCLawParameters& p) : p_(p) {}

    // e^2 [m/s].
    double velocityError(double x1, double x2, double xd, double vd) const {
        const double e1 = x1 - xd, x2eq = vd - p_.k1_per_s * e1;
        return x2 - x2eq;
    }
    // a2 [m/s^2] from positions [m], velocities [m/s], x1d'' [m/s^2] and F/M [m/s^2].
    template <class T>
    T alpha2(const T& x1, const T& x2, const T& xd, const T& vd, const T& ad, const T& friction) const {
        const T x2eq = vd - p_.k1_per_s * (x1 - xd);
        return friction + ad - p_.k1_per_s * (x2 - vd) - k2sScale_ * p_.k2s_per_s * (x2 - x2eq);
    }
    // From now on k2s r^kappa, r the effective mass without the payload over that with it.
    // (Called at every sample; the ratio changes only with the weighed payload's steps.)
    void scheduleK2s(double massRatio) {
        if (massRatio == scheduledRatio_) return;
        scheduledRatio_ = massRatio;
        k2sScale_ = p_.k2sMassExponent == 0 ? 1.0 : std::pow(massRatio, p_.k2sMassExponent);
    }
    // The command [V] (unsaturated).
    double command(const HydraulicDesignModel& m, double x2, double x3, double d, double a2, double a2dot) const {
        const double v = m.c1() * x2 + m.c2() * x3 + a2dot - d;
        return v / m.g(v, x3) - p_.k3s_V_s2_per_m * (x3 - a2);
    }

private:
    ARCLawParameters p_;
    double k2sScale_ = 1, scheduledRatio_ = 1; // k2s's factor, and the mass ratio it is for
};

} // namespace hydrosim
