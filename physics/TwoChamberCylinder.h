// SPDX-License-Identifier: Apache-2.0
#pragma once
// The cylinder's two chambers (docs/design/mechanisms.md "Single-rod (differential) cylinder"; the
// double rod is the case A1 = A2): their volumes over the stroke, the pressure force and the
// pressures' rates,
//   V1 = V1mid + A1 s,  V2 = V2mid - A2 s
//   P1' = (b1/V1)(Q1 - A1 s' - Ci(P1 - P2) - Ce P1),  P2' = (b2/V2)(-Q2 + A2 s' + Ci(P1 - P2) - Ce P2)
// each chamber's modulus b1, b2 the fluid's at its own pressure (physics/Fluid.h). States (the
// force element's): P1, P2 [Pa, gauge]. s [m] from mid-stroke, s' [m/s], flows [m^3/s].
#include <hydrosim/physics/ActuatorParameters.h>
#include <hydrosim/physics/ActuatorPowers.h>
#include <hydrosim/physics/Fluid.h>

namespace hydrosim {

class TwoChamberCylinder {
public:
    explicit TwoChamberCylinder(const ActuatorParameters& p);

    // P1 A1 - P2 A2 [N], written so that the double rod (A1 = A2) gives (P1 - P2) A exactly.
    double pressureForce_N(double P1, double P2) const { return (P1 - P2) * A2_ + P1 * Arod_; }
    // P1' and P2' [Pa/s] at stroke s, rate sDot, with the valve's flows Q1 (in) and Q2 (out).
    void pressureRates(double P1, double P2, double s, double sDot, double Q1, double Q2, double& P1dot,
                       double& P2dot) const;
    // Where the power goes at that state (physics/ActuatorPowers.h), with the pressures' rates the
    // above gave: the leakage's, the rod's and the chambers' shares (the valve's is the valve's).
    void powers(double P1, double P2, double s, double sDot, double P1dot, double P2dot, double Pr,
                ActuatorPowers& out) const;

private:
    void volumes(double s, double& V1, double& V2) const;

    Fluid fluid_;
    double A1_, A2_, Arod_, V1mid_, V2mid_, Ci_, Ce_;
};

// The paper's reduced plant (Eq. 4), double rod only: one load pressure PL = P1 - P2 with
// P1 + P2 = Ps + Pr, constant volume Vt/4 per side:
//   PL' = (4 be/Vt)(-A s' - Ct PL + QL),  Ct = Ci + Ce/2
class LoadPressureCylinder {
public:
    explicit LoadPressureCylinder(const ActuatorParameters& p)
        : be_(p.bulkModulus_Pa), A_(p.area1_m2()), Vt_(p.totalVolume_m3),
          Ct_(p.internalLeakage_m3_per_s_Pa + 0.5 * p.externalLeakage_m3_per_s_Pa) {}

    double pressureForce_N(double PL) const { return PL * A_; }
    double loadPressureRate(double PL, double sDot, double QL) const {
        return 4.0 * be_ / Vt_ * (-A_ * sDot - Ct_ * PL + QL);
    }

private:
    double be_, A_, Vt_, Ct_;
};

} // namespace hydrosim
