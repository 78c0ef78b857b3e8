// SPDX-License-Identifier: Apache-2.0
#pragma once
// The oil (docs/design/circuits.md "Fluid with entrained air"): a liquid of bulk modulus bl with a
// volume fraction a0 of undissolved air at atmospheric pressure, compressed polytropically (index n):
//   b_eff(p) = bl (1 + a X) / (1 + a X bl/(n p)),   X = (p_atm/p)^(1/n),   a = a0/(1 - a0)
// with p the absolute pressure. For p >> p_atm it is bl; as p -> 0 it goes to n p, so that a
// chamber pulled by an overrunning load expands its air instead of its pressure going negative.
// a0 = 0 is the constant-modulus fluid, bit for bit. Files keep gauge pressures (Pr = 0 Pa is a
// tank at atmosphere): bulkModulus_Pa takes a gauge pressure. No state.
#include <algorithm>
#include <cmath>

namespace hydrosim {

constexpr double kAtmosphere_Pa = 101325.0;

class Fluid {
public:
    Fluid(double liquidBulkModulus_Pa, double airFraction, double polytropicIndex)
        : bl_(liquidBulkModulus_Pa), a_(airFraction / (1.0 - airFraction)), n_(polytropicIndex) {}

    bool hasAir() const { return a_ > 0; }
    // b_eff [Pa] at the gauge pressure P [Pa]. Below zero absolute pressure, which the run
    // refuses (RunRecorder), it is evaluated at 1 Pa absolute so that a trial step stays finite.
    double bulkModulus_Pa(double gauge_Pa) const {
        if (!hasAir()) return bl_;
        const double p = std::max(gauge_Pa + kAtmosphere_Pa, 1.0);
        const double aX = a_ * std::pow(kAtmosphere_Pa / p, 1.0 / n_);
        return bl_ * (1.0 + aX) / (1.0 + aX * bl_ / (n_ * p));
    }

private:
    double bl_, a_, n_;
};

} // namespace hydrosim
