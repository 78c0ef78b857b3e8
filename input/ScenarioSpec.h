// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a scenario file says, in SI units, after validation (input/ScenarioLoader). Defaults are
// docs/design/plant.md's and the paper's; the file format is described in docs/scenario-files.md.
#include <hydrosim/control/ControllerComposition.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/input/ExpectSpec.h>
#include <hydrosim/physics/ActuatorParameters.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hydrosim {

enum class ExternalLoadType { None, Constant, Sine };

struct ExternalLoadSpec {
    ExternalLoadType type = ExternalLoadType::None;
    double force_N = 0; // constant: Fe; sine: amplitude
    double frequency_rad_per_s = 0; // sine only
};

// The bench's one actuator as summary.json and compare.json name it ("actuators": {"cylinder": ...}),
// so that a bench's files have a mechanism's shape, and as <expect> may qualify an index.
inline constexpr const char* kBenchActuatorName = "cylinder";

struct PlantSpec {
    std::string sourceFile; // file the plant came from (scenario or referenced model file)
    double mass_kg = 30.0; // load mass M with the rod
    double initialStroke_m = 0.0; // s at t = 0 (at rest)
    ActuatorParameters actuator;
    ExternalLoadSpec externalLoad;
};

enum class TrajectoryType {
    AtanSine, // x1d = A atan(sin(w t)) (1 - exp(-t/tau)) / (pi/4)   (paper Sect. 4)
    Constant, // x1d = A
    Sine, // x1d = A sin(w t + phase)
    Table, // x1d from a CSV table (t, x), interpolated by a quintic spline; held beyond its ends
};

struct TrajectorySpec {
    TrajectoryType type = TrajectoryType::AtanSine;
    double amplitude_m = 0.01;
    double frequency_rad_per_s = 3.14;
    double rampTimeConstant_s = 1.0;
    double phase_rad = 0.0; // Sine
    std::string tableFile; // Table: the CSV file as resolved
    std::vector<double> tableTimes_s, tableValues_m; // Table: strictly increasing times
    // Period over which the tracking indexes are taken [s]: 2 pi / w (AtanSine, Sine), the
    // table's span (Table), the whole last second (Constant).
    double period_s() const;
    // The largest |x1d| the reference reaches [m] (for a table, of its points).
    double peak_m() const;
};

struct ControllerSpec {
    double samplePeriod_s = 0.5e-3; // Ts
    ControllerComposition composition; // its name is the controller's label in outputs
    // <design_model bulk_modulus=>: the beta_e the design model takes instead of the plant's [Pa]
    // (0: the plant's). The stiff end of beta_e's range is the safe choice: a pressure gain the
    // model underestimates only slows the loop, one it overestimates can make it ring.
    double designBulkModulus_Pa = 0;
    const std::string& name() const { return composition.name; }
};

enum class IntegratorType { RungeKuttaMerson, RungeKutta3, RungeKutta2, CPodes, Verlet };

struct SimulationSpec {
    double duration_s = 50.0;
    // Runge-Kutta 3 at 1e-3: integration error 1e-4 of the tracking error at 4 realizations a
    // sample (docs/accuracy-and-performance.md, hydrosim-bench).
    IntegratorType integrator = IntegratorType::RungeKutta3;
    double accuracy = 3e-3; // Simbody relative accuracy on the scaled states
    double outputInterval_s = 1e-3; // one row of timeseries.csv per interval; a multiple of Ts
    std::uint64_t seed = 1; // sensor noise
};

// The integrator's work budget: a run stops (run/RunRecorder) when its integrator attempts more
// steps than this per sample, on average over a window of samples, and loading refuses a plant
// whose fastest time scale would need more (plantTimeScales, stepsPerSample).
constexpr long kMaxStepsPerSample = 1000;

// The plant's fast time scales, as rates [1/s or rad/s] at its initial state; 0 where the plant
// has no such dynamics. An implicit integrator steps over the decaying ones and is held back only
// by the oscillations, marked (osc.).
struct PlantTimeScales {
    double hydraulic_rad_per_s = 0; // osc.: sqrt(be (A1^2/V1 + A2^2/V2) / M) at the initial stroke
    double valve_rad_per_s = 0; // the spool: omega_v (order 1: 1/tau); osc. for order 2 with zeta < 1
    double endStop_rad_per_s = 0; // osc.: sqrt(k/M) in contact; 0 without end stops
    // LuGre: N(v) = sigma0 v / g_s(v), at most sigma0 v / (fc tanh(b3 v)) (g_s >= fc tanh(b3 v)),
    // taken at the no-load speed, the fastest the rod moves; at most the bristle rate cap.
    double bristle_per_s = 0;
    double bristleUncapped_per_s = 0; // that bound without the cap
    double preSliding_rad_per_s = 0; // osc., LuGre: sqrt(sigma0/M), the bristles as a spring at rest
    double viscous_per_s = 0; // sigma2/M, which acts at every speed (LuGre and viscous)
    double leakage_per_s = 0; // the pressures' decay: be (Ci (1/V1 + 1/V2) + Ce / min(V1, V2))
    double load_rad_per_s = 0; // osc. (forced): a sine load's frequency
};
PlantTimeScales plantTimeScales(const PlantSpec& p);

// Explicit Runge-Kutta schemes are stable for |rate h| up to about 2.5 (on the negative real axis;
// less for oscillations), so a sample of Ts needs at least about rate Ts / 2.5 steps.
constexpr double kExplicitStabilityLimit = 2.5;
inline double stepsPerSample(double rate, double samplePeriod_s) {
    return rate * samplePeriod_s / kExplicitStabilityLimit;
}
inline bool isImplicit(IntegratorType t) { return t == IntegratorType::CPodes; }

struct ScenarioSpec {
    std::string name; // from the file name unless the file gives one
    std::string sourceFile;
    PlantSpec plant;
    // The plant as the file gives it, without --set plant.* values (plant.file= excepted): what
    // the controller's design model takes. Overrides and sweeps vary the plant, not what the
    // controller was designed for.
    PlantSpec designPlant;
    TrajectorySpec trajectory;
    ControllerSpec controller;
    SensorParameters sensor;
    SimulationSpec simulation;
    ExpectSpec expect; // what `hydrosim test` checks; absent = nothing
};

const char* toString(IntegratorType);
const char* toString(TrajectoryType);

} // namespace hydrosim
