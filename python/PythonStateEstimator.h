// SPDX-License-Identifier: Apache-2.0
#pragma once
// A composed controller's state estimator written in Python (control/estimators/StateEstimator.h),
// so that one block of a C++ OFALuGre, OFAC or ESOC can be swapped for one's own. The object has
// the C++ interface's methods under Python names (docs/python.md):
//   start(y_m, t_s, x3_0)                      the first sample
//   advance(y_next_m, t_s, u_V, observer_friction, alpha2)   across the period that just ended
//   velocity() -> x^2 [m/s]; velocity_rate(y_m, friction) -> x^2' [m/s^2]
//   pressure_acceleration() -> x^3 [m/s^2]; disturbance() -> d [m/s^3] (optional, else 0)
//   reset() (optional); identifier() (optional): a hydrosim PressureChannelIdentifier, e.g. the
//   one of a C++ estimator it wraps, whose estimates the law then takes, or None
// A hydrosim C++ estimator (Module.cpp's StateEstimator) has them too, so a Python one can wrap it.
// Each call takes the GIL; an exception stops the run with its traceback (SimulationFailure).
#include "PythonObject.h"

#include <hydrosim/control/estimators/StateEstimator.h>

#include <pybind11/pybind11.h>

namespace hydrosim::python {

namespace py = pybind11;

class PythonStateEstimator : public StateEstimator {
public:
    explicit PythonStateEstimator(py::object estimator); // with the GIL held

    std::unique_ptr<StateEstimator> clone() const override;
    void reset() override;
    void start(double y_m, double t_s, double x3_0_m_per_s2) override;
    void advance(double yNext_m, double t_s, const HeldSample& held) override;
    double velocity() const override;
    double velocityRate(double y_m, double friction_m_per_s2) const override;
    double pressureAcceleration() const override;
    double disturbance() const override;
    const PressureChannelIdentifier* identifier() const override { return identifier_; }

private:
    // object.method(args...) as a double, with the GIL; t_s for a failure's time.
    template <class... A> double call(const char* method, double t_s, A... args) const;

    PythonObject object_;
    bool hasDisturbance_ = false, hasReset_ = false;
    // The object's identifier(), asked once (the signals it adds are fixed for the controller's
    // life): it lives in the object (a C++ estimator it holds), which this keeps alive.
    const PressureChannelIdentifier* identifier_ = nullptr;
    mutable double t_s_ = 0; // the last sample's time, for a failure's message
};

} // namespace hydrosim::python
