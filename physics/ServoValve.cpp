// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/physics/ServoValve.h>

#include <hydrosim/physics/OrificeFlow.h>

#include <algorithm>

namespace hydrosim {

double ServoValve::saturated(double u_V) const { return std::clamp(u_V, -p_.maxInput_V, p_.maxInput_V); }

ServoValve::Flows ServoValve::chamberFlows(double xv, double P1, double P2, double Ps, double Pr,
                                           bool loadCheck) const {
    const double dpl = p_.laminarDrop_Pa;
    const auto supplyDrop = [&](double P) { return loadCheck ? std::max(Ps - P, 0.0) : Ps - P; };
    if (xv >= 0) return {kq_ * xv * signedRoot(supplyDrop(P1), dpl), kq_ * xv * signedRoot(P2 - Pr, dpl)};
    return {kq_ * xv * signedRoot(P1 - Pr, dpl), kq_ * xv * signedRoot(supplyDrop(P2), dpl)};
}

double ServoValve::throttlingLoss_W(double xv, const Flows& q, double P1, double P2, double Ps, double Pr) {
    // Q1 and Q2 have the sign of xv times their land's drop (signedRoot is odd), so every product is >= 0.
    if (xv >= 0) return q.Q1_m3_per_s * (Ps - P1) + q.Q2_m3_per_s * (P2 - Pr);
    return -q.Q1_m3_per_s * (P1 - Pr) - q.Q2_m3_per_s * (Ps - P2);
}

double ServoValve::loadFlow(double xv, double PL, double Ps, double Pr) const {
    const double landDrop = 0.5 * (Ps - Pr - (xv >= 0 ? PL : -PL));
    return kq_ * xv * signedRoot(landDrop, p_.laminarDrop_Pa);
}

void ServoValve::spoolRates(double target, double xv, double w, double& xvDot, double& wDot) const {
    const double wv = p_.naturalFrequency_rad_per_s;
    if (p_.order == 2) {
        xvDot = wv * w;
        wDot = wv * (target - xv) - 2.0 * p_.dampingRatio * wv * w;
    } else {
        xvDot = wv * (target - xv);
        wDot = 0;
    }
}

} // namespace hydrosim
