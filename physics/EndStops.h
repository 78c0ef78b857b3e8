// SPDX-License-Identifier: Apache-2.0
#pragma once
// The cylinder's end stops (docs/design/plant.md): beyond +-stroke/2 a Hunt-Crossley contact,
// F = k d (1 + c d') with d the penetration [m], never pulling; positive pushes the rod back from
// the extended end. No state.
#include <hydrosim/physics/ActuatorParameters.h>

#include <algorithm>

namespace hydrosim {

class EndStops {
public:
    EndStops(const EndStopParameters& p, double halfStroke_m) : p_(p), h_(halfStroke_m) {}

    // The force [N] at stroke x [m] from mid-stroke and stroke rate v [m/s].
    double force(double x, double v) const {
        double F = 0;
        if (p_.enabled) {
            const double k = p_.stiffness_N_per_m, c = p_.damping_s_per_m;
            if (x > h_) F = std::max(0.0, k * (x - h_) * (1.0 + c * v));
            else if (x < -h_) F = -std::max(0.0, k * (-h_ - x) * (1.0 - c * v));
        }
        return F;
    }

private:
    EndStopParameters p_;
    double h_; // [m]
};

} // namespace hydrosim
