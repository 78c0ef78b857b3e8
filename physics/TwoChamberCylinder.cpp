// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/physics/TwoChamberCylinder.h>

#include <algorithm>

namespace hydrosim {

TwoChamberCylinder::TwoChamberCylinder(const ActuatorParameters& p)
    : fluid_(p.bulkModulus_Pa, p.airFraction, p.airPolytropicIndex), A1_(p.area1_m2()), A2_(p.area2_m2()),
      Arod_(A1_ - A2_), V1mid_(p.chamber1MidVolume_m3()), V2mid_(p.chamber2MidVolume_m3()),
      Ci_(p.internalLeakage_m3_per_s_Pa), Ce_(p.externalLeakage_m3_per_s_Pa) {}

void TwoChamberCylinder::volumes(double x, double& V1, double& V2) const {
    // A floor keeps a non-physical state (rod through the cap) from dividing by zero; the
    // simulation's range check reports such a state.
    V1 = std::max(V1mid_ + A1_ * x, 1e-3 * V1mid_);
    V2 = std::max(V2mid_ - A2_ * x, 1e-3 * V2mid_);
}

void TwoChamberCylinder::pressureRates(double P1, double P2, double x, double v, double Q1, double Q2, double& P1dot,
                                       double& P2dot) const {
    double V1, V2;
    volumes(x, V1, V2);
    const double leak = Ci_ * (P1 - P2);
    const double b1 = fluid_.bulkModulus_Pa(P1), b2 = fluid_.bulkModulus_Pa(P2);
    P1dot = b1 / V1 * (Q1 - A1_ * v - leak - Ce_ * P1);
    P2dot = b2 / V2 * (-Q2 + A2_ * v + leak - Ce_ * P2);
}

void TwoChamberCylinder::powers(double P1, double P2, double x, double v, double P1dot, double P2dot, double Pr,
                                ActuatorPowers& out) const {
    double V1, V2;
    volumes(x, V1, V2);
    const double p1 = P1 - Pr, p2 = P2 - Pr, dP = P1 - P2;
    out.leakageLoss_W = Ci_ * dP * dP + Ce_ * (P1 * p1 + P2 * p2);
    out.rod_W = (p1 * A1_ - p2 * A2_) * v;
    out.chamberStorage_W = p1 * V1 / fluid_.bulkModulus_Pa(P1) * P1dot + p2 * V2 / fluid_.bulkModulus_Pa(P2) * P2dot;
}

} // namespace hydrosim
