// SPDX-License-Identifier: Apache-2.0
#pragma once
// The servo valve of docs/design/plant.md "Servo valve": the amplifier's saturation, the spool's
// dynamics and the four lands' turbulent orifice flows (physics/OrificeFlow.h), critically centred.
//   spool      xv -> u/u_rated: ideal (order 0), xv' = wv (u/u_rated - xv) (order 1), or
//              xv'' = wv^2 (u/u_rated - xv) - 2 zeta wv xv' (order 2)
//   two lands  xv >= 0: Q1 = kq xv sroot(Ps - P1), Q2 = kq xv sroot(P2 - Pr);
//              xv < 0:  Q1 = kq xv sroot(P1 - Pr), Q2 = kq xv sroot(Ps - P2)
//   reduced    QL = kq xv sroot((Ps - Pr -+ PL)/2), the paper's Eq. 5
// State, where the spool has dynamics: xv [-] (1 at the rated input) and, at order 2, w = xv'/wv [-].
// Q1 flows into chamber 1, Q2 out of chamber 2 [m^3/s]; pressures in Pa, gauge. A valve fed by a
// shared supply has a load-holding check valve in its P port, as mobile valves do: its supply land
// passes no flow back from a chamber into the supply, sroot(max(Ps - P, 0)).
#include <hydrosim/physics/ActuatorParameters.h>

#include <algorithm>
#include <cmath>

namespace hydrosim {

class ServoValve {
public:
    explicit ServoValve(const ValveParameters& p) : p_(p), kq_(p.flowGainPerLand()) {}

    const ValveParameters& parameters() const { return p_; }
    // The amplifier's output [V]: the command saturated at +-maxInput_V.
    double saturated(double u_V) const;
    // The spool position the command asks for, u/u_rated [-].
    double spoolTarget(double uSaturated_V) const { return uSaturated_V / p_.ratedInput_V; }

    struct Flows {
        double Q1_m3_per_s, Q2_m3_per_s;
    };
    Flows chamberFlows(double xv, double P1_Pa, double P2_Pa, double Ps_Pa, double Pr_Pa, bool loadCheck = false) const;
    // The throttling in the lands that pass flow, sum of Q dp [W] (>= 0).
    static double throttlingLoss_W(double xv, const Flows& q, double P1_Pa, double P2_Pa, double Ps_Pa, double Pr_Pa);
    // The load signal a load-sensing pump reads from this valve [Pa]: the pressure of the chamber the
    // supply land opens to (P1 for xv > 0, P2 for xv < 0), reached over the first 2 % of the spool's
    // travel (the signal port's overlap), Pr when centred, so that it is continuous in xv.
    static double fedPressure_Pa(double xv, double P1_Pa, double P2_Pa, double Pr_Pa) {
        const double open = std::min(std::abs(xv) / kSignalOpening, 1.0);
        return Pr_Pa + open * ((xv > 0 ? P1_Pa : P2_Pa) - Pr_Pa);
    }
    static constexpr double kSignalOpening = 0.02; // [-] of the spool's rated travel
    // The reduced plant's load flow QL [m^3/s] at the load pressure PL = P1 - P2.
    double loadFlow(double xv, double PL_Pa, double Ps_Pa, double Pr_Pa) const;

    // The spool state's rates toward target: order 1 sets xvDot; order 2 both, w its scaled rate.
    void spoolRates(double target, double xv, double w, double& xvDot, double& wDot) const;

private:
    ValveParameters p_;
    double kq_; // per-land flow gain [m^3/(s sqrt(Pa))]
};

} // namespace hydrosim
