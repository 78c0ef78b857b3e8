#pragma once
// The thin adapter from a Simbody-free Controller to the Simbody event machinery: every Ts it
// samples the stroke through the Sensor, gives the controller the sample and the reference with
// its derivatives, saturates the command at the valve's +-maxInput and writes it to the
// actuator's command variable, where it is held until the next sample (zero-order hold).
// Each sample goes to a SampleSink, which may stop the run (e.g. on divergence).
#include <hydrosim/control/Controller.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/forces/HydraulicActuator.h>

#include <hydrosim/forces/SimbodyAbi.h>

namespace hydrosim {

// One controller sample: the state at the sample instant t and the command held from t on.
struct SampleRecord {
    double t_s = 0;
    ReferenceSample ref;
    double y_m = 0, yMeasured_m = 0;
    double error_m = 0;                 // y - x1d (the paper's e1)
    double commandRaw_V = 0;            // what the controller asked for
    double command_V = 0;               // after saturation: what the valve gets
    bool saturated = false;
    ActuatorReadout plant;              // the actuator at t (before the new command acts)
};

class SampleSink {
public:
    virtual ~SampleSink() = default;
    // Return false to stop the simulation after this sample.
    virtual bool record(const SampleRecord& r, const Controller& c) = 0;
};

class ControllerEventHandler : public SimTK::PeriodicEventHandler {
public:
    // All references must outlive the system that owns this handler.
    ControllerEventHandler(const SimTK::MultibodySystem& system, const HydraulicActuator& actuator,
                           const SimTK::Function& reference, Controller& controller, Sensor& sensor,
                           double samplePeriod_s, SampleSink* sink);

    void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& shouldTerminate) const override;

private:
    const SimTK::MultibodySystem& system_;
    const HydraulicActuator& actuator_;
    const SimTK::Function& reference_;
    Controller& controller_;
    Sensor& sensor_;
    SampleSink* sink_;
    double uMax_V_;
};

} // namespace hydrosim
