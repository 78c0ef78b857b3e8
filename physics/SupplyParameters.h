// SPDX-License-Identifier: Apache-2.0
#pragma once
// A supply circuit's parameters (docs/design/circuits.md "Supply node, pump, relief valve,
// accumulator"), SI units; pressures gauge unless a name says absolute.
namespace hydrosim {

struct PumpParameters {
    enum class Kind {
        Fixed, // Q = D w - C_lp (Ps - Pr)
        PressureCompensated, // Q = Q_max ramp((p_comp - Ps)/dp_comp)
        LoadSensing, // as compensated at min(p_LS + margin, p_comp), p_LS the highest fed chamber's pressure
    };
    Kind kind = Kind::PressureCompensated;
    double flow_m3_per_s = 0; // fixed: D w, its displacement times its shaft speed
    double leakage_m3_per_s_Pa = 0; // fixed: C_lp, its volumetric loss
    double maxFlow_m3_per_s = 0; // compensated and load sensing: Q_max
    double compensatorPressure_Pa = 0; // compensated: p_comp, where the flow has fallen to 0; load sensing: its cut-off
    double compensatorBand_Pa = 5e5; // compensated and load sensing: dp_comp, the band over which it falls
    double margin_Pa = 0; // load sensing: how far above the load signal it holds the node
};

struct ReliefParameters {
    bool present = false;
    double crackingPressure_Pa = 0; // p_crack
    double ratedFlow_m3_per_s = 0; // at p_crack + override
    double override_Pa = 0; // dp_override
};

struct AccumulatorParameters {
    bool present = false;
    double prechargeAbsolute_Pa = 0; // p0, the gas's pressure with no oil in it
    double gasVolume_m3 = 0; // V0, the gas's volume at p0
    double polytropicIndex = 1.4; // n_g
};

struct SupplyParameters {
    double nodeVolume_m3 = 1e-3; // V_s: hoses and the pump's outlet
    double returnPressure_Pa = 0; // Pr, the tank the pump draws from and the relief returns to
    double bulkModulus_Pa = 2e8, airFraction = 0, airPolytropicIndex = 1.4; // the oil (physics/Fluid.h)
    PumpParameters pump;
    ReliefParameters relief;
    AccumulatorParameters accumulator;
};

} // namespace hydrosim
