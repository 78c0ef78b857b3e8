// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/control/Sensor.h>

#include <cmath>
#include <stdexcept>

namespace hydrosim {

Sensor::Sensor(const SensorParameters& p, std::uint64_t seed) : p_(p), seed_(seed), noise_(0.0, 1.0) {
    if (p.quantization_m < 0 || p.noiseStd_m < 0 || p.delaySamples < 0)
        throw std::invalid_argument("Sensor: quantization, noise and delay must be >= 0");
    reset();
}

void Sensor::reset() {
    rng_.seed(seed_);
    noise_.reset();
    pipeline_.clear();
}

double Sensor::sample(double y_m) {
    double r = y_m;
    if (p_.noiseStd_m > 0) r += p_.noiseStd_m * noise_(rng_);
    if (p_.quantization_m > 0) r = p_.quantization_m * std::round(r / p_.quantization_m);
    if (p_.delaySamples == 0) return r;
    // Until the pipeline fills, the sensor reports the first reading (the rig at rest before t = 0).
    if (pipeline_.empty()) pipeline_.assign(p_.delaySamples, r);
    pipeline_.push_back(r);
    const double out = pipeline_.front();
    pipeline_.pop_front();
    return out;
}

} // namespace hydrosim
