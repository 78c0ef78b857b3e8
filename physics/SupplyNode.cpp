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

double SupplyNode::pumpFlow_m3_per_s(double Ps, double loadSense) const {
    const PumpParameters& q = p_.pump;
    if (q.kind == PumpParameters::Kind::Fixed)
        return q.flow_m3_per_s - q.leakage_m3_per_s_Pa * (Ps - p_.returnPressure_Pa);
    const double setting = q.kind == PumpParameters::Kind::LoadSensing
                               ? std::min(loadSense + q.margin_Pa, q.compensatorPressure_Pa)
                               : q.compensatorPressure_Pa;
    return q.maxFlow_m3_per_s * ramp((setting - Ps) / q.compensatorBand_Pa);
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

double SupplyNode::pressureRate(double Ps, double draw, double loadSense) const {
    const double capacitance = p_.nodeVolume_m3 / fluid_.bulkModulus_Pa(Ps) + accumulatorCapacitance_m3_per_Pa(Ps);
    return (pumpFlow_m3_per_s(Ps, loadSense) - reliefFlow_m3_per_s(Ps) - draw) / capacitance;
}

SupplyNode::Powers SupplyNode::powers(double Ps, double PsDot, double loadSense) const {
    const double p = Ps - p_.returnPressure_Pa;
    return {p * pumpFlow_m3_per_s(Ps, loadSense), p * reliefFlow_m3_per_s(Ps),
            p * p_.nodeVolume_m3 / fluid_.bulkModulus_Pa(Ps) * PsDot, p * accumulatorCapacitance_m3_per_Pa(Ps) * PsDot};
}

double SupplyNode::nodeStoredEnergy_J(double Ps) const {
    const double Pr = p_.returnPressure_Pa, V = p_.nodeVolume_m3;
    if (!fluid_.hasAir()) return V * (Ps - Pr) * (Ps - Pr) / (2 * p_.bulkModulus_Pa);
    const int n = 4000; // even; the integrand is smooth above zero absolute pressure, steep below a few bar
    const double h = (Ps - Pr) / n;
    const auto f = [&](double p) { return (p - Pr) / fluid_.bulkModulus_Pa(p); };
    double sum = f(Pr) + f(Ps);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(Pr + k * h);
    return V * sum * h / 3;
}

double SupplyNode::accumulatorStoredEnergy_J(double Ps) const {
    const AccumulatorParameters& a = p_.accumulator;
    if (!a.present) return 0;
    const double p0 = a.prechargeAbsolute_Pa, n = a.polytropicIndex, V0 = a.gasVolume_m3;
    const double p = std::max(Ps + kAtmosphere_Pa, p0);
    const auto G = [&](double x) {
        return n == 1 ? V0 * p0 * std::log(x) : V0 * std::pow(p0, 1 / n) * std::pow(x, 1 - 1 / n) / (n - 1);
    };
    return G(p) - G(p0) - (kAtmosphere_Pa + p_.returnPressure_Pa) * accumulatorOil_m3(Ps);
}

double SupplyNode::steadyPressure_Pa(double loadSense) const {
    const auto net = [&](double Ps) { return pumpFlow_m3_per_s(Ps, loadSense) - reliefFlow_m3_per_s(Ps); };
    double lo = p_.returnPressure_Pa,
           hi = std::max(10 * p_.relief.crackingPressure_Pa, 10 * p_.pump.compensatorPressure_Pa) + 1e6;
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (net(mid) > 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace hydrosim
