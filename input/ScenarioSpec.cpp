// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/input/ScenarioSpec.h>

#include <algorithm>
#include <cmath>

namespace hydrosim {

double TrajectorySpec::period_s() const {
    switch (type) {
        case TrajectoryType::AtanSine:
        case TrajectoryType::Sine: return 2.0 * M_PI / frequency_rad_per_s;
        case TrajectoryType::Constant: return 1.0;
        case TrajectoryType::Table: return tableTimes_s.empty() ? 1.0 : tableTimes_s.back() - tableTimes_s.front();
    }
    return 1.0;
}

double TrajectorySpec::peak_m() const {
    if (type != TrajectoryType::Table) return std::abs(amplitude_m);
    double peak = 0;
    for (double x : tableValues_m) peak = std::max(peak, std::abs(x));
    return peak;
}

PlantTimeScales plantTimeScales(const PlantSpec& p) {
    const ActuatorParameters& a = p.actuator;
    const double M = p.mass_kg, s0 = p.initialStroke_m;
    const double V1 = a.chamber1Volume_m3(s0), V2 = a.chamber2Volume_m3(s0);
    PlantTimeScales t;
    t.hydraulic_rad_per_s = a.hydraulicNaturalFrequency(M, s0);
    t.valve_rad_per_s = a.valve.order > 0 ? a.valve.naturalFrequency_rad_per_s : 0.0;
    t.endStop_rad_per_s = a.endStops.enabled ? std::sqrt(a.endStops.stiffness_N_per_m / M) : 0.0;
    if (a.friction == FrictionModel::LuGre) {
        const LuGreParameters& f = a.lugre;
        const double v = a.noLoadSpeed_m_per_s();
        t.bristleUncapped_per_s = f.sigma0_N_per_m * v / (f.fc_N * std::tanh(f.b3_s_per_m * v));
        t.bristle_per_s = std::min(a.bristleRateCap_per_s, t.bristleUncapped_per_s);
        t.preSliding_rad_per_s = std::sqrt(f.sigma0_N_per_m / M);
    }
    if (a.friction != FrictionModel::None) t.viscous_per_s = a.lugre.sigma2_Ns_per_m / M;
    t.leakage_per_s = a.bulkModulus_Pa * (a.internalLeakage_m3_per_s_Pa * (1.0 / V1 + 1.0 / V2) +
                                          a.externalLeakage_m3_per_s_Pa / std::min(V1, V2));
    if (p.externalLoad.type == ExternalLoadType::Sine) t.load_rad_per_s = p.externalLoad.frequency_rad_per_s;
    return t;
}

const char* toString(IntegratorType t) {
    switch (t) {
        case IntegratorType::RungeKuttaMerson: return "rk_merson";
        case IntegratorType::RungeKutta3: return "rk3";
        case IntegratorType::RungeKutta2: return "rk2";
        case IntegratorType::CPodes: return "cpodes";
        case IntegratorType::Verlet: return "verlet";
    }
    return "?";
}

const char* toString(TrajectoryType t) {
    switch (t) {
        case TrajectoryType::AtanSine: return "atan_sine";
        case TrajectoryType::Constant: return "constant";
        case TrajectoryType::Sine: return "sine";
        case TrajectoryType::Table: return "table";
    }
    return "?";
}

} // namespace hydrosim
