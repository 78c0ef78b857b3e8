// SPDX-License-Identifier: Apache-2.0
#pragma once
// The digital controller interface: one update per sample period maps the sampled position (and
// the reference with its derivatives) to a valve command. No Simbody here, so the same object can
// run on a real rig; model/ControllerEventHandler adapts it to a Simbody PeriodicEventHandler.
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hydrosim {

// The reference x1d and its time derivatives at one sample.
struct ReferenceSample {
    double x_m = 0; // x1d
    double v_m_per_s = 0; // x1d'
    double a_m_per_s2 = 0; // x1d''
    double j_m_per_s3 = 0; // x1d'''
};

// What the model of the mechanism predicts along this actuator at the pose its sensors give
// (docs/design/mechanism-control.md): m s'' = F - Ff - p(q) - m_p gamma(q) - d. On the bench both are 0.
struct LoadSample {
    double force_N = 0; // p(q): the force that holds the pose at rest, extending positive
    double rate_N_per_s = 0; // dp/dt
    double payloadRegressor_N_per_kg = 0; // gamma(q) = dp/dm_p for a payload of unknown mass m_p
    double payloadRegressorRate_N_per_kg_s = 0; // dgamma/dt
    // Where the payload is weighed (control/estimators/PayloadWeigher): its estimate m^_p [kg], and
    // the actuator's effective mass without the payload over that with m^_p at this pose (1: none).
    bool payloadWeighed = false;
    double payloadEstimate_kg = 0;
    double payloadInertiaRatio = 1;
};

struct ControllerInput {
    double t_s = 0; // sample instant
    double y_m = 0; // sampled (measured) position
    ReferenceSample ref;
    double uApplied_V = 0; // command actually held over the previous period (after saturation)
    LoadSample load; // the mechanism's known load at the sampled pose
};

class Controller {
public:
    virtual ~Controller() = default;
    virtual std::string name() const = 0;
    // A copy with its state as it is now: to checkpoint a run, or to try a branch from here.
    virtual std::unique_ptr<Controller> clone() const = 0;
    // Back to the state at t = 0 (integrators, observers, estimates).
    virtual void reset() = 0;
    // One sample: returns the unsaturated command [V]; the caller saturates and holds it.
    virtual double update(const ControllerInput& in) = 0;
    // Names of the internal signals worth logging (estimates, observer states), SI units in the
    // names; the same list for the controller's whole life.
    virtual std::vector<std::string> signalNames() const { return {}; }
    // Their current values in the order of signalNames(), into out[0 .. signalNames().size()).
    // Called once per logged sample, so it allocates nothing.
    virtual void signalValues(double* out) const {}
    // Names and values together, for reading by hand.
    std::vector<std::pair<std::string, double>> signals() const {
        const std::vector<std::string> names = signalNames();
        std::vector<double> values(names.size());
        signalValues(values.data());
        std::vector<std::pair<std::string, double>> out;
        for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], values[i]);
        return out;
    }
};

} // namespace hydrosim
