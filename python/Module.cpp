// SPDX-License-Identifier: Apache-2.0
// The Python module hydrosim._hydrosim (docs/python.md): scenarios loaded and run as the hydrosim
// command runs them, their columns as numpy arrays over the run's own memory, controllers and
// blocks written in Python, the C++ controllers and blocks as Python objects, compare and sweep.
// The pure-Python package hydrosim (python/hydrosim/__init__.py) is the interface users call; this
// is the part it stands on. The GIL is released while C++ integrates.
#include "LoadedScenario.h"
#include "PythonAdaptation.h"
#include "PythonController.h"
#include "PythonStateEstimator.h"

#include <hydrosim/config.h>
#include <hydrosim/control/ControllerFactory.h>
#include <hydrosim/input/InputError.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/mechanism/MechanismComparison.h>
#include <hydrosim/report/Comparison.h>
#include <hydrosim/report/Gnuplot.h>
#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/report/OutputSet.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/sweep/Sweep.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>

namespace py = pybind11;
using namespace hydrosim;
using hydrosim::python::LoadedScenario;
using hydrosim::python::RunOutput;

namespace {

// What replaces an actuator's blocks in the scenario's composition: each None (the composition's),
// a Python object, or a hydrosim C++ block (then a copy of it runs, with no Python per sample).
struct Blocks {
    py::object estimator = py::none(), adaptation = py::none();
};

std::vector<Override> overridesOf(const std::vector<std::string>& sets) {
    std::vector<Override> overrides;
    for (const auto& s : sets) overrides.push_back(parseOverride(s));
    return overrides;
}

std::unique_ptr<StateEstimator> estimatorOf(const py::object& o) {
    if (o.is_none()) return nullptr;
    if (py::isinstance<StateEstimator>(o)) return o.cast<const StateEstimator&>().clone();
    return std::make_unique<python::PythonStateEstimator>(o);
}

std::unique_ptr<Adaptation> adaptationOf(const py::object& o) {
    if (o.is_none()) return nullptr;
    if (py::isinstance<Adaptation>(o)) return o.cast<const Adaptation&>().clone();
    return std::make_unique<python::PythonAdaptation>(o);
}

// One actuator's controller for a run, made with the GIL held (the run has released it).
std::unique_ptr<Controller> controllerOf(const py::handle& given, const ControllerSpec& spec,
                                         const HydraulicDesignModel& model) {
    if (given.is_none()) return nullptr;
    if (py::isinstance<Controller>(given)) return given.cast<const Controller&>().clone();
    if (py::isinstance<Blocks>(given)) {
        const Blocks& b = given.cast<const Blocks&>();
        BlockOverrides o;
        o.estimator = estimatorOf(b.estimator);
        o.adaptation = adaptationOf(b.adaptation);
        return makeController(spec.composition, model, spec.samplePeriod_s, std::move(o));
    }
    return std::make_unique<python::PythonController>(py::reinterpret_borrow<py::object>(given));
}

std::string labelOf(const py::handle& given, const ControllerSpec& spec) {
    if (given.is_none()) return "";
    if (py::isinstance<Controller>(given)) return given.cast<const Controller&>().name();
    if (py::isinstance<Blocks>(given)) return spec.name() + "+blocks";
    return python::PythonController::nameOf(given);
}

// controllers: one entry per actuator (None: the file's). The objects stay alive in the caller's
// list for the whole call, so the run holds plain handles to them.
std::shared_ptr<RunOutput> runLoaded(const LoadedScenario& scenario, const std::vector<py::object>& controllers) {
    const std::size_t n = scenario.actuatorNames().size();
    if (!controllers.empty() && controllers.size() != n)
        throw py::value_error("expected one controller (or None) per actuator: " + std::to_string(n) + ", got " +
                              std::to_string(controllers.size()));
    std::vector<py::handle> given(controllers.begin(), controllers.end());
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < given.size(); ++i) {
        labels.push_back(labelOf(given[i], scenario.controller(i)));
        // A Python controller's methods are checked now, before the run, where its errors are clear.
        if (!given[i].is_none() && !py::isinstance<Controller>(given[i]) && !py::isinstance<Blocks>(given[i]))
            python::PythonController check{py::reinterpret_borrow<py::object>(given[i])};
    }
    ControllerMaker maker;
    if (!given.empty())
        maker = [given](std::size_t i, const std::string& actuator, const ControllerSpec& spec,
                        const HydraulicDesignModel& model) -> std::unique_ptr<Controller> {
            py::gil_scoped_acquire gil;
            try {
                return controllerOf(given[i], spec, model);
            } catch (py::error_already_set& e) {
                throw std::invalid_argument("actuator '" + actuator + "': its controller's Python blocks raised:\n" +
                                            python::formatPythonError(e));
            }
        };
    // Ctrl-C stops a run as it stops Python code: asked every few hundred rows (with the GIL, which
    // only the main thread's signals need), the KeyboardInterrupt then raised here.
    const auto keepGoing = [] {
        py::gil_scoped_acquire gil;
        return PyErr_CheckSignals() == 0;
    };
    try {
        py::gil_scoped_release release;
        return std::make_shared<RunOutput>(scenario.run(maker, labels, keepGoing));
    } catch (const python::RunInterrupted&) {
        if (PyErr_Occurred()) throw py::error_already_set();
        throw;
    } catch (const SimulationFailure&) {
        // A KeyboardInterrupt a Python controller met is still pending (PythonController::update).
        if (PyErr_Occurred()) throw py::error_already_set();
        throw;
    }
}

// A column of a run as a read-only numpy array over the run's memory, which it keeps alive.
py::array columnArray(const std::shared_ptr<RunOutput>& run, std::size_t k) {
    const python::ColumnTable& t = run->columns;
    py::array a(py::dtype::of<double>(), {t.rows}, {sizeof(double)}, t.column(k), py::cast(run));
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

// A comparison's runs and data files in outDir, without its pictures; compare.json's text.
template <class Compared> std::string compareDataInto(Compared& comparison, const std::string& outDir, unsigned jobs) {
    OutputSet out(outDir, comparison.outputNames());
    {
        py::gil_scoped_release release;
        comparison.run(std::max(1u, jobs), out.staging());
        comparison.writeData(out.staging());
    }
    out.commit();
    return jsonFileText(comparison.json());
}

// compare's data files (compare.json, each run's timeseries.csv and summary.json) in outDir, as
// `hydrosim compare NAME --out DIR` writes them, without its pictures; compare.json's text.
std::string compareInto(const std::string& name, const std::string& outDir, const std::vector<std::string>& sets,
                        const std::string& scenariosDir, unsigned jobs) {
    auto run = [&](auto& comparison) { return compareDataInto(comparison, outDir, jobs); };
    if (name == "normal" || name == "slow") {
        Comparison c(name, scenariosDir, overridesOf(sets));
        return run(c);
    }
    MechanismComparison c(name, MechanismComparison::folderOf(name, scenariosDir), overridesOf(sets));
    return run(c);
}

// As `hydrosim compare A.xml B.xml ... --out DIR`, without its pictures; compare.json's text.
std::string compareFilesInto(const std::vector<std::string>& files, const std::string& outDir,
                             const std::vector<std::string>& sets, unsigned jobs) {
    MechanismComparison c(files, overridesOf(sets));
    return compareDataInto(c, outDir, jobs);
}

// The sweep's samples run into outDir (the command's out/sweep_NAME if empty), resuming what is
// there, then sweep.csv and sweep.json (and the plots where gnuplot draws them: a PlotError is
// not the data's); the folder.
std::string sweepInto(const std::string& file, std::string outDir, unsigned jobs) {
    Sweep sweep(file);
    if (outDir.empty()) outDir = "out/sweep_" + sweep.spec().name;
    py::gil_scoped_release release;
    sweep.run(outDir, std::max(1u, jobs), 1, 1);
    try {
        writeSweepOutputs(outDir);
    } catch (const PlotError&) {}
    return outDir;
}

} // namespace

PYBIND11_MODULE(_hydrosim, m) {
    m.doc() = "hydrosim's C++ core (use the package hydrosim)";
    m.attr("scenarios_dir") = HYDROSIM_SOURCE_DIR "/scenarios";
    m.attr("version") = HYDROSIM_VERSION;

    static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
    static py::exception<SimulationFailure> simulationError(m, "SimulationError", PyExc_RuntimeError);
    static py::exception<OutputError> outputError(m, "OutputError", PyExc_OSError);
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const SimulationFailure& e) {
            py::object error = py::handle(simulationError.ptr())(e.what());
            error.attr("time_s") = e.time_s();
            error.attr("reason") = e.reason();
            error.attr("details") = e.details();
            PyErr_SetObject(simulationError.ptr(), error.ptr());
        } catch (const InputError& e) {
            PyErr_SetString(inputError.ptr(), e.what());
        } catch (const OutputError& e) {
            PyErr_SetString(outputError.ptr(), e.what());
        }
    });

    py::class_<ReferenceSample>(m, "ReferenceSample", "x1d and its rates at a sample [m, m/s, m/s^2, m/s^3]")
        .def(py::init<>())
        .def_readwrite("x_m", &ReferenceSample::x_m)
        .def_readwrite("v_m_per_s", &ReferenceSample::v_m_per_s)
        .def_readwrite("a_m_per_s2", &ReferenceSample::a_m_per_s2)
        .def_readwrite("j_m_per_s3", &ReferenceSample::j_m_per_s3);
    py::class_<LoadSample>(m, "LoadSample", "the mechanism's known load p(q) along the actuator at the sampled pose")
        .def(py::init<>())
        .def_readwrite("force_N", &LoadSample::force_N)
        .def_readwrite("rate_N_per_s", &LoadSample::rate_N_per_s)
        .def_readwrite("payload_regressor_N_per_kg", &LoadSample::payloadRegressor_N_per_kg)
        .def_readwrite("payload_regressor_rate_N_per_kg_s", &LoadSample::payloadRegressorRate_N_per_kg_s)
        .def_readwrite("payload_weighed", &LoadSample::payloadWeighed)
        .def_readwrite("payload_estimate_kg", &LoadSample::payloadEstimate_kg)
        .def_readwrite("payload_inertia_ratio", &LoadSample::payloadInertiaRatio);
    py::class_<ControllerInput>(m, "Measurements", "what a controller is given at a sample")
        .def(py::init<>())
        .def_readwrite("t_s", &ControllerInput::t_s)
        .def_readwrite("y_m", &ControllerInput::y_m, "the sampled (measured) stroke [m]")
        .def_readwrite("ref", &ControllerInput::ref)
        .def_readwrite("u_applied_V", &ControllerInput::uApplied_V,
                       "the command held over the last period, after saturation [V]")
        .def_readwrite("load", &ControllerInput::load);

    py::class_<Controller>(m, "Controller", "a hydrosim C++ controller (a copy of it runs where it is given)")
        .def_property_readonly("name", &Controller::name)
        .def("reset", &Controller::reset)
        .def(
            "update",
            [](Controller& c, double t, ControllerInput in) {
                in.t_s = t;
                return c.update(in);
            },
            py::arg("t"), py::arg("measurements"), "one sample: the unsaturated command [V]")
        .def_property_readonly("signal_names", &Controller::signalNames)
        .def("signal_values",
             [](const Controller& c) {
                 std::vector<double> v(c.signalNames().size());
                 c.signalValues(v.data());
                 return v;
             })
        .def("__copy__", [](const Controller& c) { return c.clone(); })
        .def("__deepcopy__", [](const Controller& c, py::dict) { return c.clone(); });

    py::class_<PressureChannelIdentifier>(m, "PressureChannelIdentifier",
                                          "an ESO's estimates of the leakage and the valve's flow gain (C++)")
        .def("leakage", &PressureChannelIdentifier::leakage, "Ct^ [m^3/(s Pa)]")
        .def("flow_gain", &PressureChannelIdentifier::flowGain, "1 + rho^ [-]");

    py::class_<StateEstimator>(m, "StateEstimator", "a hydrosim C++ state estimator block")
        .def("reset", &StateEstimator::reset)
        .def("start", &StateEstimator::start, py::arg("y_m"), py::arg("t_s"), py::arg("x3_0"))
        .def(
            "advance",
            [](StateEstimator& e, double y, double t, double u, double friction, double alpha2) {
                e.advance(y, t, HeldSample{u, friction, alpha2});
            },
            py::arg("y_next_m"), py::arg("t_s"), py::arg("u_V"), py::arg("observer_friction"), py::arg("alpha2"))
        .def("velocity", &StateEstimator::velocity)
        .def("velocity_rate", &StateEstimator::velocityRate, py::arg("y_m"), py::arg("friction"))
        .def("pressure_acceleration", &StateEstimator::pressureAcceleration)
        .def("disturbance", &StateEstimator::disturbance)
        .def("identifier", &StateEstimator::identifier, py::return_value_policy::reference_internal,
             "its pressure-channel identifier, if it has one (the law then takes the corrected design model)")
        .def("__copy__", [](const StateEstimator& e) { return e.clone(); })
        .def("__deepcopy__", [](const StateEstimator& e, py::dict) { return e.clone(); });

    py::class_<Adaptation>(m, "Adaptation", "a hydrosim C++ adaptation block")
        .def("reset", &Adaptation::reset)
        .def("theta", &Adaptation::theta)
        .def("rates", &Adaptation::rates, py::arg("phi"), py::arg("e2"))
        .def("advance", &Adaptation::advance, py::arg("rates"), py::arg("dt_s"))
        .def("carries_payload", &Adaptation::carriesPayload)
        .def("__copy__", [](const Adaptation& a) { return a.clone(); })
        .def("__deepcopy__", [](const Adaptation& a, py::dict) { return a.clone(); });

    py::class_<Blocks>(m, "Blocks", "the scenario's controller with some of its blocks replaced")
        .def(py::init([](py::object estimator, py::object adaptation) {
                 return Blocks{std::move(estimator), std::move(adaptation)};
             }),
             py::arg("estimator") = py::none(), py::arg("adaptation") = py::none())
        .def_readonly("estimator", &Blocks::estimator)
        .def_readonly("adaptation", &Blocks::adaptation);

    py::class_<RunOutput, std::shared_ptr<RunOutput>>(m, "RunOutput")
        .def_readonly("mechanism", &RunOutput::mechanism)
        .def_property_readonly("columns", [](const RunOutput& r) { return r.columns.names; })
        .def_property_readonly("rows", [](const RunOutput& r) { return r.columns.rows; })
        .def_readonly("summary_json", &RunOutput::summaryJson)
        .def_readonly("table", &RunOutput::table)
        .def("column", &columnArray);

    py::class_<LoadedScenario>(m, "LoadedScenario")
        .def(py::init<const std::string&, const std::vector<std::string>&>(), py::arg("file"), py::arg("sets"))
        .def_property_readonly("mechanism", &LoadedScenario::isMechanism)
        .def_property_readonly("name", &LoadedScenario::name)
        .def_property_readonly("source_file", &LoadedScenario::sourceFile)
        .def_property_readonly("duration_s", &LoadedScenario::duration_s)
        .def_property_readonly("actuators", &LoadedScenario::actuatorNames)
        .def("controller_name", [](const LoadedScenario& s, std::size_t i) { return s.controller(i).name(); })
        .def("sample_period_s", [](const LoadedScenario& s, std::size_t i) { return s.controller(i).samplePeriod_s; })
        .def("design_mass_kg", [](const LoadedScenario& s, std::size_t i) { return s.designModel(i).mass_kg; })
        .def("make_controller",
             [](const LoadedScenario& s, std::size_t i) {
                 const ControllerSpec& c = s.controller(i);
                 return makeController(c.composition, s.designModel(i), c.samplePeriod_s);
             })
        .def("make_estimator",
             [](const LoadedScenario& s, std::size_t i) {
                 const ControllerSpec& c = s.controller(i);
                 return makeStateEstimator(c.composition, s.designModel(i), c.samplePeriod_s);
             })
        .def("make_adaptation",
             [](const LoadedScenario& s, std::size_t i) {
                 return makeAdaptation(s.controller(i).composition, s.designModel(i));
             })
        .def("run", &runLoaded, py::arg("controllers"));

    m.def("compare_files_into", &compareFilesInto, py::arg("files"), py::arg("out_dir"), py::arg("sets"),
          py::arg("jobs"));
    m.def("compare_into", &compareInto, py::arg("name"), py::arg("out_dir"), py::arg("sets"), py::arg("scenarios_dir"),
          py::arg("jobs"));
    m.def("sweep_into", &sweepInto, py::arg("file"), py::arg("out_dir"), py::arg("jobs"));
}
