// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/model/ControllerEventHandler.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydrosim {

ControllerEventHandler::ControllerEventHandler(const SimTK::MultibodySystem& system, const HydraulicActuator& actuator,
                                               std::shared_ptr<const ReferenceTrajectory> reference,
                                               std::shared_ptr<Controller> controller, std::shared_ptr<Sensor> sensor,
                                               double Ts, std::shared_ptr<SampleSink> sink)
    : SimTK::PeriodicEventHandler(Ts), system_(system), actuator_(actuator), reference_(std::move(reference)),
      controller_(std::move(controller)), sensor_(std::move(sensor)), sink_(std::move(sink)),
      uMax_V_(actuator.getParameters().valve.maxInput_V) {
    if (!reference_ || !controller_ || !sensor_)
        throw std::invalid_argument("ControllerEventHandler: needs a reference, a controller and a sensor");
}

void ControllerEventHandler::handleEvent(SimTK::State& s, SimTK::Real, bool& shouldTerminate) const {
    SampleRecord r = sample(s);
    if (!command(s, r, LoadSample{})) shouldTerminate = true;
}

SampleRecord ControllerEventHandler::sample(SimTK::State& s) const {
    system_.realize(s, SimTK::Stage::Velocity);
    SampleRecord r;
    r.t_s = s.getTime();
    r.plant = actuator_.getReadout(s);
    r.ref = reference_->sample(r.t_s);
    r.y_m = r.plant.stroke_m;
    r.yMeasured_m = sensor_->sample(r.y_m);
    r.error_m = r.y_m - r.ref.x_m;
    return r;
}

bool ControllerEventHandler::command(SimTK::State& s, SampleRecord& r, const LoadSample& load) const {
    ControllerInput in;
    in.t_s = r.t_s;
    in.y_m = r.yMeasured_m;
    in.ref = r.ref;
    in.uApplied_V = r.plant.command_V;
    in.load = load;
    r.commandRaw_V = controller_->update(in);
    // A NaN command would hold NaN on the valve: give the sink a NaN to report and stop instead.
    r.command_V = std::isfinite(r.commandRaw_V) ? std::clamp(r.commandRaw_V, -uMax_V_, uMax_V_) : r.commandRaw_V;
    r.saturated = !(std::abs(r.commandRaw_V) <= uMax_V_);
    bool go = true;
    if (std::isfinite(r.command_V)) actuator_.setCommand(s, r.command_V);
    else go = false;
    if (sink_ && !sink_->record(r, *controller_)) go = false;
    return go;
}

} // namespace hydrosim
