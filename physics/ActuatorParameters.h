#pragma once
// Physical parameters of the electro-hydraulic actuator (PLANT.md), SI units, PLANT.md defaults.
// model/ fills these from a plant file; a user embedding the actuator may fill them in code.
#include <hydrosim/physics/LuGreFriction.h>

#include <cmath>

namespace hydrosim {

enum class HydraulicsModel {
    TwoChamber,    // states P1, P2; chamber volumes vary with stroke
    LoadPressure,  // the paper's reduced plant (Eq. 4-5): one state PL, constant volume Vt/4 per side
};

enum class FrictionModel {
    LuGre,    // modified continuous LuGre with bristle state z
    Viscous,  // sigma2 v only, no state
    None,
};

struct ValveParameters {
    int order = 2;                          // spool dynamics: 0 ideal, 1 first order, 2 second order
    double ratedFlow_m3_per_s = 19.0e-3 / 60.0;  // at full command and ratedDrop
    double ratedDrop_Pa = 70e5;             // total drop across both lands at rated flow
    double ratedInput_V = 10.0;             // command giving xv = 1
    double naturalFrequency_rad_per_s = 2.0 * M_PI * 120.0;  // omega_v (also the order-1 bandwidth)
    double dampingRatio = 0.7;              // zeta_v, order 2 only
    double laminarDrop_Pa = 3e4;            // half-width of the laminar region of each orifice
    double maxInput_V = 10.0;               // the command is saturated at +-maxInput_V

    // kq [m^3/(s sqrt(Pa))] per land for normalised spool: rated flow with half the drop per land.
    double flowGainPerLand() const { return ratedFlow_m3_per_s / std::sqrt(0.5 * ratedDrop_Pa); }
    // The paper's kt [m^3/(s V sqrt(Pa))] = kq / (u_rated sqrt 2).
    double paperFlowGain() const { return flowGainPerLand() / (ratedInput_V * std::sqrt(2.0)); }
};

struct EndStopParameters {
    bool enabled = true;
    double stiffness_N_per_m = 2e8;         // contact stiffness beyond +-stroke/2
    double damping_s_per_m = 5.0;           // Hunt-Crossley: F = k d (1 + c d'), never pulling
};

struct ActuatorParameters {
    HydraulicsModel hydraulics = HydraulicsModel::TwoChamber;
    double area_m2 = 904.78e-6;             // ram area A = Dm (double rod, equal areas)
    double stroke_m = 0.088;                // full stroke; the rod travels +-stroke/2 about mid-stroke
    double totalVolume_m3 = 1.2e-4;         // Vt: both chambers and lines at mid-stroke
    double bulkModulus_Pa = 2e8;            // beta_e
    double supplyPressure_Pa = 10e6;        // Ps
    double returnPressure_Pa = 0.0;         // Pr
    double internalLeakage_m3_per_s_Pa = 7e-12;  // Ci (= the paper's Ct), chamber 1 -> 2
    double externalLeakage_m3_per_s_Pa = 0.0;    // Ce, each chamber to drain
    ValveParameters valve;
    FrictionModel friction = FrictionModel::LuGre;
    LuGreParameters lugre;
    // Numerical treatment of the bristle state: where N(v) exceeds this rate [1/s], z relaxes to
    // its steady state g_s(v)/sigma0 at this rate instead of N(v). The steady-state curve and all
    // dynamics with N(v) <= cap (pre-sliding, reversals, the Stribeck peak up to ~4.7 mm/s) are
    // unchanged, while an explicit integrator can step over z at 2 kHz sampling. INFINITY = exact.
    double bristleRateCap_per_s = 5000.0;
    EndStopParameters endStops;

    double halfStroke_m() const { return 0.5 * stroke_m; }
    double midVolume_m3() const { return 0.5 * totalVolume_m3; }
    // Chamber volumes at stroke s [m^3]: V1 = Vt/2 + A s, V2 = Vt/2 - A s; the reduced plant keeps
    // Vt/2 on each side at every stroke.
    double chamber1Volume_m3(double s_m) const {
        return hydraulics == HydraulicsModel::TwoChamber ? midVolume_m3() + area_m2 * s_m : midVolume_m3();
    }
    double chamber2Volume_m3(double s_m) const {
        return hydraulics == HydraulicsModel::TwoChamber ? midVolume_m3() - area_m2 * s_m : midVolume_m3();
    }
    // Small-signal hydraulic natural frequency at mid-stroke [rad/s] for a load of massKg.
    double hydraulicNaturalFrequency(double mass_kg) const {
        return std::sqrt(4.0 * bulkModulus_Pa * area_m2 * area_m2 / (totalVolume_m3 * mass_kg));
    }
    // The same at stroke s: sqrt(be A^2 (1/V1 + 1/V2) / M) [rad/s].
    double hydraulicNaturalFrequency(double mass_kg, double s_m) const {
        const double inverseVolumes = 1.0 / chamber1Volume_m3(s_m) + 1.0 / chamber2Volume_m3(s_m);
        return std::sqrt(bulkModulus_Pa * area_m2 * area_m2 * inverseVolumes / mass_kg);
    }
    // Rod speed at the saturated command with no load [m/s]: both chambers at (Ps + Pr)/2, so each
    // land drops (Ps - Pr)/2 (PLANT.md "Derived figures": about 0.42 m/s).
    double noLoadSpeed_m_per_s() const {
        return valve.flowGainPerLand() * (valve.maxInput_V / valve.ratedInput_V) *
               std::sqrt(0.5 * (supplyPressure_Pa - returnPressure_Pa)) / area_m2;
    }
};

} // namespace hydrosim
