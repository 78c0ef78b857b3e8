// SPDX-License-Identifier: Apache-2.0
#pragma once
// Physical parameters of the electro-hydraulic actuator (docs/design/plant.md), SI units, its defaults.
// model/ fills these from a plant file; a user embedding the actuator may fill them in code.
#include <hydrosim/physics/LuGreFriction.h>

#include <algorithm>
#include <cmath>

namespace hydrosim {

enum class HydraulicsModel {
    TwoChamber, // states P1, P2; chamber volumes vary with stroke
    LoadPressure, // the paper's reduced plant (Eq. 4-5): one state PL, constant volume Vt/4 per side
};

// The cylinder's geometry (docs/design/mechanisms.md "Single-rod (differential) cylinder").
enum class CylinderType {
    DoubleRod, // equal areas A on both sides, chambers Vt/2 at mid-stroke (docs/design/plant.md, the bench)
    SingleRod, // cap-side area A1, rod-side (annulus) area A2 = A1 - A_rod, dead volumes V01, V02
};

enum class FrictionModel {
    LuGre, // modified continuous LuGre with bristle state z
    Viscous, // sigma2 v only, no state
    None,
};

struct ValveParameters {
    int order = 2; // spool dynamics: 0 ideal, 1 first order, 2 second order
    double ratedFlow_m3_per_s = 19.0e-3 / 60.0; // at full command and ratedDrop
    double ratedDrop_Pa = 70e5; // total drop across both lands at rated flow
    double ratedInput_V = 10.0; // command giving xv = 1
    double naturalFrequency_rad_per_s = 2.0 * M_PI * 120.0; // omega_v (also the order-1 bandwidth)
    double dampingRatio = 0.7; // zeta_v, order 2 only
    double laminarDrop_Pa = 3e4; // half-width of the laminar region of each orifice
    double maxInput_V = 10.0; // the command is saturated at +-maxInput_V

    // kq [m^3/(s sqrt(Pa))] per land for normalised spool: rated flow with half the drop per land.
    double flowGainPerLand() const { return ratedFlow_m3_per_s / std::sqrt(0.5 * ratedDrop_Pa); }
    // The paper's kt [m^3/(s V sqrt(Pa))] = kq / (u_rated sqrt 2).
    double paperFlowGain() const { return flowGainPerLand() / (ratedInput_V * std::sqrt(2.0)); }
};

struct EndStopParameters {
    bool enabled = true;
    double stiffness_N_per_m = 2e8; // contact stiffness beyond +-stroke/2
    double damping_s_per_m = 5.0; // Hunt-Crossley: F = k d (1 + c d'), never pulling
};

// The cylinder, in general (docs/design/mechanisms.md), with chamber 1 on the cap side (extending fills it):
//   V1 = V01 + A1 (S/2 + s) = V1mid + A1 s,   V2 = V02 + A2 (S/2 - s) = V2mid - A2 s
//   P1' = (be/V1)(Q1 - A1 s' - Ci(P1 - P2) - Ce P1),  P2' = (be/V2)(-Q2 + A2 s' + Ci(P1 - P2) - Ce P2)
//   force on the rod end along the line, extending positive: P1 A1 - P2 A2 - Ff - F_stop + Fe
// with the stroke s [m] from mid-stroke (-S/2 <= s <= S/2). The double-rod cylinder (docs/design/plant.md)
// is the case A1 = A2 = A, V1mid = V2mid = Vt/2 (V01 = V02 = Vt/2 - A S/2): it is given by
// area_m2 and totalVolume_m3, the single-rod one by the four single-rod fields; the accessors
// area1_m2() ... chamber2MidVolume_m3() give the general geometry of either.
struct ActuatorParameters {
    HydraulicsModel hydraulics = HydraulicsModel::TwoChamber; // LoadPressure: double rod only
    CylinderType cylinder = CylinderType::DoubleRod;
    double area_m2 = 904.78e-6; // double rod: ram area A = Dm (equal areas)
    double stroke_m = 0.088; // full stroke S; the rod travels +-S/2 about mid-stroke
    double totalVolume_m3 = 1.2e-4; // double rod: Vt, both chambers and lines at mid-stroke
    double capArea_m2 = 0.0; // single rod: A1 = pi bore^2/4
    double annulusArea_m2 = 0.0; // single rod: A2 = A1 - pi rod^2/4, 0 < A2 <= A1
    double capDeadVolume_m3 = 0.0; // single rod: V01 > 0, chamber 1 fully retracted, lines included
    double rodDeadVolume_m3 = 0.0; // single rod: V02 > 0, chamber 2 fully extended, lines included
    double bulkModulus_Pa = 2e8; // beta_e: the liquid's, the fluid's with no air (physics/Fluid.h)
    double airFraction = 0.0; // a0: undissolved air, its volume fraction at atmospheric pressure [-]
    double airPolytropicIndex = 1.4; // n of the air's compression [-]: adiabatic, as in a fast servo cycle
    double supplyPressure_Pa = 10e6; // Ps
    double returnPressure_Pa = 0.0; // Pr
    double internalLeakage_m3_per_s_Pa = 7e-12; // Ci (= the paper's Ct), chamber 1 -> 2
    double externalLeakage_m3_per_s_Pa = 0.0; // Ce, each chamber to drain
    ValveParameters valve;
    FrictionModel friction = FrictionModel::LuGre;
    LuGreParameters lugre;
    // Numerical treatment of the bristle state (LuGreFriction::capped): where N(v) exceeds this
    // rate [1/s], z relaxes to its steady state g_s(v)/sigma0 at this rate instead of N(v), with
    // the bristle damping raised so that the friction on the slow manifold stays LuGre's to first
    // order in 1/N. Above N(0) = sigma0/g_s'(0) (1379 1/s for the paper's curve), pre-sliding and
    // reversals are exact LuGre, and the explicit Runge-Kutta 3 steps over z at 2 kHz sampling
    // without chatter (h cap = 1 at Ts = 0.5 ms). INFINITY = exact LuGre.
    double bristleRateCap_per_s = 2000.0;
    EndStopParameters endStops;

    // Area of a circle of diameter d [m^2]: A1 = circleArea(bore), A2 = A1 - circleArea(rod).
    static double circleArea_m2(double diameter_m) { return 0.25 * M_PI * diameter_m * diameter_m; }

    bool doubleRod() const { return cylinder == CylinderType::DoubleRod; }
    double halfStroke_m() const { return 0.5 * stroke_m; }
    // Double rod: Vt/2, each chamber's volume at mid-stroke [m^3] (and the reduced plant's at every stroke).
    double midVolume_m3() const { return 0.5 * totalVolume_m3; }

    // The general geometry [m^2, m^3]; for the double rod A1 = A2 = A and V1mid = V2mid = Vt/2 exactly.
    double area1_m2() const { return doubleRod() ? area_m2 : capArea_m2; }
    double area2_m2() const { return doubleRod() ? area_m2 : annulusArea_m2; }
    double chamber1MidVolume_m3() const {
        return doubleRod() ? midVolume_m3() : capDeadVolume_m3 + capArea_m2 * halfStroke_m();
    }
    double chamber2MidVolume_m3() const {
        return doubleRod() ? midVolume_m3() : rodDeadVolume_m3 + annulusArea_m2 * halfStroke_m();
    }
    double deadVolume1_m3() const { return doubleRod() ? midVolume_m3() - area_m2 * halfStroke_m() : capDeadVolume_m3; }
    double deadVolume2_m3() const { return doubleRod() ? midVolume_m3() - area_m2 * halfStroke_m() : rodDeadVolume_m3; }

    // The cylinder's chamber volumes at stroke s [m^3]: V1 = V1mid + A1 s, V2 = V2mid - A2 s
    // (<= 0 beyond where the rod would empty a chamber).
    double geometricVolume1_m3(double s_m) const { return chamber1MidVolume_m3() + area1_m2() * s_m; }
    double geometricVolume2_m3(double s_m) const { return chamber2MidVolume_m3() - area2_m2() * s_m; }
    // The volumes the hydraulics model uses at stroke s [m^3]: the geometric ones for the
    // two-chamber plant; the reduced plant keeps Vt/2 on each side at every stroke.
    double chamber1Volume_m3(double s_m) const {
        return hydraulics == HydraulicsModel::TwoChamber ? geometricVolume1_m3(s_m) : midVolume_m3();
    }
    double chamber2Volume_m3(double s_m) const {
        return hydraulics == HydraulicsModel::TwoChamber ? geometricVolume2_m3(s_m) : midVolume_m3();
    }

    // Small-signal hydraulic natural frequency at mid-stroke [rad/s] for a load of massKg
    // (double rod: sqrt(4 be A^2 / (Vt M)), docs/design/plant.md "Derived figures").
    double hydraulicNaturalFrequency(double mass_kg) const {
        if (doubleRod()) return std::sqrt(4.0 * bulkModulus_Pa * area_m2 * area_m2 / (totalVolume_m3 * mass_kg));
        return hydraulicNaturalFrequency(mass_kg, 0.0);
    }
    // The same at stroke s: sqrt(be (A1^2/V1 + A2^2/V2) / M) [rad/s], the two chambers as springs
    // be A^2/V in parallel (double rod: sqrt(be A^2 (1/V1 + 1/V2) / M)).
    double hydraulicNaturalFrequency(double mass_kg, double s_m) const {
        const double V1 = chamber1Volume_m3(s_m), V2 = chamber2Volume_m3(s_m);
        if (doubleRod()) return std::sqrt(bulkModulus_Pa * area_m2 * area_m2 * (1.0 / V1 + 1.0 / V2) / mass_kg);
        const double A1 = capArea_m2, A2 = annulusArea_m2;
        return std::sqrt(bulkModulus_Pa * (A1 * A1 / V1 + A2 * A2 / V2) / mass_kg);
    }
    // Steady rod speed [m/s] at the saturated command with no load, no friction and no leakage,
    // extending (Q1 = A1 v into chamber 1 from supply, Q2 = A2 v out of chamber 2 to return) and
    // retracting: the orifice equations with P1 A1 = P2 A2 give
    //   v_extend = kq xv sqrt((Ps A1 - Pr A2) / (A1^3 + A2^3)),  v_retract = kq xv sqrt((Ps A2 - Pr A1) / (A1^3 + A2^3)).
    // Double rod: both chambers at (Ps + Pr)/2, each land drops (Ps - Pr)/2 (docs/design/plant.md "Derived
    // figures": about 0.42 m/s).
    double noLoadExtendSpeed_m_per_s() const {
        if (doubleRod()) return noLoadSpeed_m_per_s();
        const double A1 = capArea_m2, A2 = annulusArea_m2;
        return maxSpool() * valve.flowGainPerLand() *
               std::sqrt((supplyPressure_Pa * A1 - returnPressure_Pa * A2) / (A1 * A1 * A1 + A2 * A2 * A2));
    }
    double noLoadRetractSpeed_m_per_s() const {
        if (doubleRod()) return noLoadSpeed_m_per_s();
        const double A1 = capArea_m2, A2 = annulusArea_m2;
        return maxSpool() * valve.flowGainPerLand() *
               std::sqrt(std::max(0.0, supplyPressure_Pa * A2 - returnPressure_Pa * A1) /
                         (A1 * A1 * A1 + A2 * A2 * A2));
    }
    // The faster of the two (the double rod's one speed).
    double noLoadSpeed_m_per_s() const {
        if (!doubleRod()) return std::max(noLoadExtendSpeed_m_per_s(), noLoadRetractSpeed_m_per_s());
        return valve.flowGainPerLand() * maxSpool() * std::sqrt(0.5 * (supplyPressure_Pa - returnPressure_Pa)) /
               area_m2;
    }
    // The spool opening at the saturated command, xv = u_max / u_rated.
    double maxSpool() const { return valve.maxInput_V / valve.ratedInput_V; }
};

} // namespace hydrosim
