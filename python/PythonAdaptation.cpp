// SPDX-License-Identifier: Apache-2.0
#include "PythonAdaptation.h"

#include "PythonController.h"

#include <hydrosim/run/Simulation.h>

#include <pybind11/stl.h>

namespace hydrosim::python {

namespace {

[[noreturn]] void fail(const char* method, py::error_already_set& e) {
    throw SimulationFailure(0.0,
                            std::string("the Python adaptation raised in ") + method + "():\n" + formatPythonError(e));
}

Theta fourValues(const py::object& r, const char* method) {
    try {
        return r.cast<Theta>();
    } catch (const py::cast_error&) {
        throw SimulationFailure(0.0, std::string("the Python adaptation's ") + method +
                                         "() returned no 4 numbers (theta's [sigma0, sigma1, sigma2, m_p]/M)");
    }
}

} // namespace

PythonAdaptation::PythonAdaptation(py::object adaptation)
    : object_(std::move(adaptation), "an adaptation", {"theta", "rates", "advance"}) {
    hasReset_ = object_.has("reset");
    if (object_.has("carries_payload")) carriesPayload_ = object_.get().attr("carries_payload")().cast<bool>();
}

std::unique_ptr<Adaptation> PythonAdaptation::clone() const {
    py::gil_scoped_acquire gil;
    return std::make_unique<PythonAdaptation>(object_.deepcopy());
}

void PythonAdaptation::reset() {
    if (!hasReset_) return;
    py::gil_scoped_acquire gil;
    try {
        object_.get().attr("reset")();
    } catch (py::error_already_set& e) {
        fail("reset", e);
    }
}

const Theta& PythonAdaptation::theta() const {
    py::gil_scoped_acquire gil;
    try {
        theta_ = fourValues(object_.get().attr("theta")(), "theta");
    } catch (py::error_already_set& e) {
        fail("theta", e);
    }
    return theta_;
}

Theta PythonAdaptation::rates(const Regressor& phi, double e2) const {
    py::gil_scoped_acquire gil;
    try {
        return fourValues(object_.get().attr("rates")(phi, e2), "rates");
    } catch (py::error_already_set& e) {
        fail("rates", e);
    }
}

void PythonAdaptation::advance(const Theta& rates, double dt_s) {
    py::gil_scoped_acquire gil;
    try {
        object_.get().attr("advance")(rates, dt_s);
    } catch (py::error_already_set& e) {
        fail("advance", e);
    }
}

} // namespace hydrosim::python
