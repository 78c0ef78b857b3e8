// SPDX-License-Identifier: Apache-2.0
#pragma once
// A composed controller's adaptation written in Python (control/adaptation/Adaptation.h): theta =
// [sigma0, sigma1, sigma2, m_p]/M learnt from the regressor phi and the law's velocity error e^2
// (paper Eq. 11-14, 29). The object's methods (docs/python.md):
//   theta() -> 4 floats; rates(phi, e2) -> 4 floats (theta' at this sample)
//   advance(rates, dt_s) across the sample period; carries_payload() -> bool (optional, else False)
//   reset() (optional)
// A hydrosim C++ adaptation (Module.cpp's Adaptation) has them too, so a Python one can wrap it.
// Each call takes the GIL; an exception stops the run with its traceback (SimulationFailure).
#include "PythonObject.h"

#include <hydrosim/control/adaptation/Adaptation.h>

#include <pybind11/pybind11.h>

namespace hydrosim::python {

namespace py = pybind11;

class PythonAdaptation : public Adaptation {
public:
    explicit PythonAdaptation(py::object adaptation); // with the GIL held

    std::unique_ptr<Adaptation> clone() const override;
    void reset() override;
    const Theta& theta() const override;
    Theta rates(const Regressor& phi, double e2_m_per_s) const override;
    void advance(const Theta& rates, double dt_s) override;
    bool carriesPayload() const override { return carriesPayload_; }

private:
    PythonObject object_;
    bool hasReset_ = false, carriesPayload_ = false;
    mutable Theta theta_{}; // the last theta() the object gave (the interface returns a reference)
};

} // namespace hydrosim::python
