// SPDX-License-Identifier: Apache-2.0
#pragma once
// A controller written in Python, run by the same periodic event handler as the C++ ones
// (model/ControllerEventHandler): at each sample it calls the object's update(t, measurements)
// with the GIL held and returns its float as the unsaturated command [V]. Optional: reset(), called
// at the run's start; signal_names (a list of str) with signal_values() (as many floats), logged
// as the C++ controllers' signals are; name (else the class's name). A Python exception stops the
// run: SimulationFailure at the sample's time, its reason the Python traceback. The slow path:
// one Python call per sample (docs/python.md).
#include "PythonObject.h"

#include <hydrosim/control/Controller.h>

#include <pybind11/pybind11.h>

namespace hydrosim::python {

namespace py = pybind11;

class PythonController : public Controller {
public:
    explicit PythonController(py::object controller); // with the GIL held

    std::string name() const override { return name_; }
    std::unique_ptr<Controller> clone() const override; // copy.deepcopy of the object
    void reset() override;
    double update(const ControllerInput& in) override;
    std::vector<std::string> signalNames() const override { return signalNames_; }
    void signalValues(double* out) const override;

    // The name a Python object gives itself as a controller.
    static std::string nameOf(const py::handle& controller);

private:
    PythonObject object_;
    std::string name_;
    std::vector<std::string> signalNames_;
};

// The text of the Python exception being handled, as Python prints it: the traceback, then the
// exception's type and message. Call it with the GIL held, from the catch of an error_already_set.
std::string formatPythonError(py::error_already_set& e);

} // namespace hydrosim::python
