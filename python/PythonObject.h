// SPDX-License-Identifier: Apache-2.0
#pragma once
// A Python object that C++ code holds for a run (a controller or a block written in Python):
// checked for the methods it must have, copied with copy.deepcopy where the C++ side copies, and
// let go with the GIL taken, since a run ends (and drops what it held) on a thread that has
// released the GIL.
#include <pybind11/pybind11.h>

#include <initializer_list>
#include <string>

namespace hydrosim::python {

namespace py = pybind11;

class PythonObject {
public:
    // With the GIL held. what: how the refusal names it ("a state estimator"); TypeError unless
    // the object has every one of methods.
    PythonObject(py::object object, const char* what, std::initializer_list<const char*> methods)
        : object_(std::move(object)) {
        for (const char* m : methods)
            if (!py::hasattr(object_, m) || !PyCallable_Check(object_.attr(m).ptr()))
                throw py::type_error(std::string(what) + " needs the method " + m + "(); " +
                                     py::repr(object_).cast<std::string>() + " has none");
    }
    PythonObject(const PythonObject&) = delete;
    PythonObject& operator=(const PythonObject&) = delete;
    ~PythonObject() {
        py::gil_scoped_acquire gil;
        object_ = py::object();
    }

    const py::object& get() const { return object_; } // use it with the GIL held
    bool has(const char* name) const { return py::hasattr(object_, name); }
    // copy.deepcopy of the object, with the GIL held.
    py::object deepcopy() const { return py::module_::import("copy").attr("deepcopy")(object_); }

private:
    py::object object_;
};

} // namespace hydrosim::python
