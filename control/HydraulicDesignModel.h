#pragma once
// The controllers' design model of the actuator (paper Eq. 6-8, CONTROLLERS.md "Notation"),
// with x3 = PL A / M, the load pressure as an acceleration [m/s^2]:
//   x3' = g(u, x3) u - c1 x2 - c2 x3 + d2
//   c1 = 4 A^2 be / (M Vt)  [1/s^2],  c2 = 4 be Ct / Vt  [1/s]
//   g(u, x3) = (4 A be kt / (M Vt)) sqrt(Ps - sign(u) x3 M / A)   [m/(s^3 V)]
// The paper's cylinder is double-rod (equal areas A): so is this model, and it refuses an actuator
// with a single-rod cylinder (std::invalid_argument). These are the parameters the paper calls
// known; a controller gets its own copy (nominal values), so a plant that differs from them
// exercises the controller's robustness.
#include <hydrosim/physics/ActuatorParameters.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrosim {

struct HydraulicDesignModel {
    HydraulicDesignModel() = default;
    // The design model of an actuator with these parameters moving a load of mass_kg (for a
    // mechanism: the mass the cylinder sees, its effective mass at the operating pose).
    HydraulicDesignModel(const ActuatorParameters& a, double mass_kg)
        : mass_kg(mass_kg), area_m2(a.area_m2), bulkModulus_Pa(a.bulkModulus_Pa), totalVolume_m3(a.totalVolume_m3),
          // The reduced model's Ct of a two-chamber plant with external leakage (PLANT.md).
          leakage_m3_per_s_Pa(a.internalLeakage_m3_per_s_Pa + 0.5 * a.externalLeakage_m3_per_s_Pa),
          flowGain_m3_per_s_V_sqrtPa(a.valve.paperFlowGain()),
          supplyPressure_Pa(a.supplyPressure_Pa - a.returnPressure_Pa) {
        if (!a.doubleRod())
            throw std::invalid_argument("HydraulicDesignModel: the design model is the double-rod (equal-area) "
                                        "cylinder's; a single-rod cylinder has none yet");
    }

    double mass_kg = 30.0;
    double area_m2 = 904.78e-6;
    double bulkModulus_Pa = 2e8;
    double totalVolume_m3 = 1.2e-4;
    double leakage_m3_per_s_Pa = 7e-12;        // Ct
    double flowGain_m3_per_s_V_sqrtPa = 1.1969e-8;  // kt
    double supplyPressure_Pa = 10e6;            // Ps (return at 0)

    double c1() const { return 4.0 * area_m2 * area_m2 * bulkModulus_Pa / (mass_kg * totalVolume_m3); }
    double c2() const { return 4.0 * bulkModulus_Pa * leakage_m3_per_s_Pa / totalVolume_m3; }
    // g for a command of sign(u) at x3. The root's argument is kept above 1 % of Ps: the design
    // model has no meaning beyond, and g must stay > 0 so that the control law can divide by it.
    double g(double uSign, double x3_m_per_s2) const {
        const double PL = x3_m_per_s2 * mass_kg / area_m2;
        const double drop = std::max(supplyPressure_Pa - (uSign >= 0 ? PL : -PL), 0.01 * supplyPressure_Pa);
        return 4.0 * area_m2 * bulkModulus_Pa * flowGain_m3_per_s_V_sqrtPa / (mass_kg * totalVolume_m3) * std::sqrt(drop);
    }
};

} // namespace hydrosim
