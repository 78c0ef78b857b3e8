// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/physics/SupplyNode.h>

#include <algorithm>
#include <cmath>

namespace hydrosim {

namespace {
constexpr double kBlend = 0.05; // half-width of the ramp's rounded ends
} // namespace

SupplyNode::SupplyNode(const SupplyParameters& p)
    : p_(p), fluid_(p.bulkModulus_Pa, p.airFraction, p.airPolytropicIndex) {}

double SupplyNode::ramp(double x) {
    if (x <= -kBlend) return 0;
    if (x < kBlend) return (x + kBlend) * (x + kBlend) / (4 * kBlend);
    if (x <= 1 - kBlend) return x;
    if (x < 1 + kBlend) return 1 - (1 + kBlend - x) * (1 + kBlend - x) / (4 * kBlend);
    return 1;
}

double SupplyNode::pumpFlow_m3_per_s(double Ps) const {
    const PumpParameters& q = p_.pump;
    if (q.kind == PumpParameters::Kind::Fixed)
        return q.flow_m3_per_s - q.leakage_m3_per_s_Pa * (Ps - p_.returnPressure_Pa);
    return q.maxFlow_m3_per_s * ramp((q.compensatorPressure_Pa - Ps) / q.compensatorBand_Pa);
}

double SupplyNode::reliefFlow_m3_per_s(double Ps) const {
    const ReliefParameters& r = p_.relief;
    if (!r.present) return 0;
    const double Pr = p_.returnPressure_Pa, open = ramp((Ps - r.crackingPressure_Pa) / r.override_Pa);
    if (open == 0) return 0;
    return r.ratedFlow_m3_per_s * open *
           std::sqrt(std::max(Ps - Pr, 0.0) / (r.crackingPressure_Pa + r.override_Pa - Pr));
}

double SupplyNode::accumulatorOil_m3(double Ps) const {
    const AccumulatorParameters& a = p_.accumulator;
    const double p = Ps + kAtmosphere_Pa;
    if (!a.present || p <= a.prechargeAbsolute_Pa) return 0;
    return a.gasVolume_m3 * (1 - std::pow(a.prechargeAbsolute_Pa / p, 1 / a.polytropicIndex));
}

double SupplyNode::accumulatorCapacitance_m3_per_Pa(double Ps) const {
    const AccumulatorParameters& a = p_.accumulator;
    const double p = Ps + kAtmosphere_Pa, n = a.polytropicIndex;
    if (!a.present || p <= a.prechargeAbsolute_Pa) return 0;
    return a.gasVolume_m3 * std::pow(a.prechargeAbsolute_Pa, 1 / n) / (n * std::pow(p, 1 + 1 / n));
}

double SupplyNode::pressureRate(double Ps, double draw) const {
    const double capacitance = p_.nodeVolume_m3 / fluid_.bulkModulus_Pa(Ps) + accumulatorCapacitance_m3_per_Pa(Ps);
    return (pumpFlow_m3_per_s(Ps) - reliefFlow_m3_per_s(Ps) - draw) / capacitance;
}

double SupplyNode::steadyPressure_Pa() const {
    const auto net = [&](double Ps) { return pumpFlow_m3_per_s(Ps) - reliefFlow_m3_per_s(Ps); };
    double lo = p_.returnPressure_Pa,
           hi = std::max(10 * p_.relief.crackingPressure_Pa, 10 * p_.pump.compensatorPressure_Pa) + 1e6;
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace hydrosim
