// SPDX-License-Identifier: Apache-2.0
#include "PythonStateEstimator.h"

#include "PythonController.h"

#include <hydrosim/control/estimators/PressureChannelIdentifier.h>
#include <hydrosim/run/Simulation.h>

namespace hydrosim::python {

PythonStateEstimator::PythonStateEstimator(py::object estimator)
    : object_(std::move(estimator), "a state estimator",
              {"start", "advance", "velocity", "velocity_rate", "pressure_acceleration"}) {
    hasDisturbance_ = object_.has("disturbance");
    hasReset_ = object_.has("reset");
    if (!object_.has("identifier")) return;
    const py::object id = object_.get().attr("identifier")();
    if (id.is_none()) return;
    if (!py::isinstance<PressureChannelIdentifier>(id))
        throw py::type_error("a state estimator's identifier() returns None or a hydrosim PressureChannelIdentifier; " +
                             py::repr(object_.get()).cast<std::string>() + "'s returned " +
                             py::repr(id).cast<std::string>());
    identifier_ = &id.cast<const PressureChannelIdentifier&>();
}

template <class... A> double PythonStateEstimator::call(const char* method, double t_s, A... args) const {
    py::gil_scoped_acquire gil;
    try {
        const py::object r = object_.get().attr(method)(args...);
        return r.is_none() ? 0.0 : r.cast<double>();
    } catch (py::error_already_set& e) {
        throw SimulationFailure(
            t_s, std::string("the Python state estimator raised in ") + method + "():\n" + formatPythonError(e));
    } catch (const py::cast_error&) {
        throw SimulationFailure(t_s, std::string("the Python state estimator's ") + method + "() returned no number");
    }
}

std::unique_ptr<StateEstimator> PythonStateEstimator::clone() const {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonStateEstimator>(object_.deepcopy());
}

void PythonStateEstimator::reset() {
    if (hasReset_) call("reset", 0.0);
}
void PythonStateEstimator::start(double y_m, double t_s, double x3_0) {
    t_s_ = t_s;
    call("start", t_s, y_m, t_s, x3_0);
}
void PythonStateEstimator::advance(double yNext_m, double t_s, const HeldSample& held) {
    t_s_ = t_s;
    call("advance", t_s, yNext_m, t_s, held.u_V, held.observerFriction_m_per_s2, held.alpha2_m_per_s2);
}
double PythonStateEstimator::velocity() const { return call("velocity", t_s_); }
double PythonStateEstimator::velocityRate(double y_m, double friction) const {
    return call("velocity_rate", t_s_, y_m, friction);
}
double PythonStateEstimator::pressureAcceleration() const { return call("pressure_acceleration", t_s_); }
double PythonStateEstimator::disturbance() const { return hasDisturbance_ ? call("disturbance", t_s_) : 0.0; }

} // namespace hydrosim::python
