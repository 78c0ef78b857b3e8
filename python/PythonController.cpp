// SPDX-License-Identifier: Apache-2.0
#include "PythonController.h"

#include <hydrosim/run/Simulation.h>

namespace hydrosim::python {

std::string formatPythonError(py::error_already_set& e) {
    try {
        const py::object lines =
            py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
        return py::str("").attr("join")(lines).cast<std::string>();
    } catch (const py::error_already_set&) {
        return e.what();
    }
}

std::string PythonController::nameOf(const py::handle& controller) {
    if (py::hasattr(controller, "name")) return py::str(controller.attr("name")).cast<std::string>();
    return py::type::handle_of(controller).attr("__name__").cast<std::string>();
}

PythonController::PythonController(py::object controller)
    : object_(std::move(controller), "a controller (update(t, measurements) -> command [V])", {"update"}) {
    name_ = nameOf(object_.get());
    if (object_.has("signal_names"))
        for (const py::handle n : object_.get().attr("signal_names"))
            signalNames_.push_back(py::str(n).cast<std::string>());
}

std::unique_ptr<Controller> PythonController::clone() const {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonController>(object_.deepcopy());
}

void PythonController::reset() {
    py::gil_scoped_acquire gil;
    try {
        if (object_.has("reset")) object_.get().attr("reset")();
    } catch (py::error_already_set& e) {
        throw SimulationFailure(0.0,
                                "the Python controller '" + name_ + "' raised in reset():\n" + formatPythonError(e));
    }
}

double PythonController::update(const ControllerInput& in) {
    py::gil_scoped_acquire gil;
    try {
        const py::object u = object_.get().attr("update")(in.t_s, in);
        return u.cast<double>();
    } catch (py::error_already_set& e) {
        if (e.matches(PyExc_KeyboardInterrupt)) { // Ctrl-C while its Python ran: raised again after the run
            e.restore();
            throw SimulationFailure(in.t_s, "interrupted (KeyboardInterrupt in the Python controller '" + name_ + "')");
        }
        throw SimulationFailure(in.t_s,
                                "the Python controller '" + name_ + "' raised in update():\n" + formatPythonError(e));
    } catch (const py::cast_error&) {
        throw SimulationFailure(
            in.t_s, "the Python controller '" + name_ + "': update() returned no number (expected the command in V)");
    }
}

void PythonController::signalValues(double* out) const {
    if (signalNames_.empty()) return;
    py::gil_scoped_acquire gil;
    try {
        const py::object values = object_.get().attr("signal_values")();
        std::size_t k = 0;
        for (const py::handle v : values) {
            if (k == signalNames_.size()) break;
            out[k++] = v.cast<double>();
        }
        if (k != signalNames_.size())
            throw SimulationFailure(0.0, "the Python controller '" + name_ + "': signal_values() gave " +
                                             std::to_string(k) + " values for " + std::to_string(signalNames_.size()) +
                                             " signal_names");
    } catch (py::error_already_set& e) {
        throw SimulationFailure(
            0.0, "the Python controller '" + name_ + "' raised in signal_values():\n" + formatPythonError(e));
    }
}

} // namespace hydrosim::python
