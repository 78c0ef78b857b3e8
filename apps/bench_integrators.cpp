// SPDX-License-Identifier: Apache-2.0
// hydrosim-bench: speed and accuracy of each supported integrator on one scenario (default: the
// 50 s normal-motion PI scenario), so that both are seen together. Not a test: it prints figures.
//
//   hydrosim-bench [--scenario FILE] [--duration S] [--skip-reference] [--default-only]
//   hydrosim-bench --mechanisms [--runs N]
//
// --mechanisms: two rows per reference mechanism, its PI and its OFALuGre file
// (scenarios/mechanisms/<mechanism>_{pi,ofalugre}.xml, run in alternation so that both see the
// same machine), with their default numerics: the median wall time of N runs (default 3) of the
// simulation alone (no output files), OFALuGre's over PI's,
// real-time factor, realizations per controller sample, microseconds per realization and per
// realization and actuator (the cost per actuator), the worst Me, and its difference from a
// reference run (Runge-Kutta-Merson at accuracy 1e-8), the integration error next to the
// tracking error.
//
// Each row runs the scenario with one integrator, accuracy and bristle treatment (the first: the
// scenario's own; --default-only: that one alone), and prints
// wall time, real-time factor, steps, realizations per controller sample and the tracking indexes
// over the last period, with their difference from a reference run (exact LuGre, Runge-Kutta-
// Merson at accuracy 1e-8) so that integration error is read next to tracking error.
#include <hydrosim/physics/ActuatorParameters.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/run/Simulation.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace hydrosim;

namespace {

struct Config {
    IntegratorType integrator;
    double accuracy;
    double cap_per_s; // INFINITY = exact LuGre
};

std::string capText(double cap) { return std::isfinite(cap) ? std::to_string(int(cap)) : "exact"; }

// ref: the reference run to take d* from; none for the reference itself ("ref") or without one ("-").
void printRow(const Config& c, const RunResult& r, const RunResult* ref, bool isReference = false) {
    const double samples = r.simTime_s / r.spec.controller.samplePeriod_s;
    const TrackingIndexes& m = r.indexes;
    std::printf("| %-9s | %-7g | %-6s | %7.2f | %6.1fx | %8lld | %5.2f | %8.3f | %8.3f | %8.3f |",
                toString(c.integrator), c.accuracy, capText(c.cap_per_s).c_str(), r.stats.wallTime_s,
                r.simTime_s / r.stats.wallTime_s, r.stats.steps, r.stats.realizations / samples, m.Me_m * 1e6,
                m.mu_m * 1e6, m.sigma_m * 1e6);
    if (ref) {
        const TrackingIndexes& q = ref->indexes;
        std::printf(" %+8.4f | %+8.4f | %+8.4f |\n", (m.Me_m - q.Me_m) * 1e6, (m.mu_m - q.mu_m) * 1e6,
                    (m.sigma_m - q.sigma_m) * 1e6);
    } else {
        const char* mark = isReference ? "ref" : "-";
        std::printf(" %8s | %8s | %8s |\n", mark, mark, mark);
    }
    std::fflush(stdout);
}

int benchMechanisms(int runs) {
    std::printf(
        "reference mechanisms with their default numerics; wall: median of %d runs of the simulation "
        "alone, the PI and OFALuGre files in alternation; dMe: worst Me less that of Runge-Kutta-Merson at 1e-8\n\n",
        runs);
    std::printf(
        "| scenario | actuators | simulated s | wall s | x real | wall / PI's | real./sample | us/real. "
        "| us/real./actuator | worst Me um | dMe um |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (const char* mechanism : {"boom", "excavator", "hexapod"}) {
        const std::string dir = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/";
        const std::string names[] = {std::string(mechanism) + "_pi", std::string(mechanism) + "_ofalugre"};
        std::vector<MechanismSpec> specs;
        for (const std::string& name : names) specs.push_back(loadMechanismScenario(dir + name + ".xml"));
        std::vector<std::vector<double>> walls(2);
        std::vector<MechanismRunResult> results(2);
        for (int k = 0; k < runs; ++k)
            for (std::size_t f = 0; f < 2; ++f) {
                results[f] = runMechanism(specs[f]);
                walls[f].push_back(results[f].stats.wallTime_s);
            }
        double piWall = 0;
        for (std::size_t f = 0; f < 2; ++f) {
            const MechanismSpec& spec = specs[f];
            const MechanismRunResult& r = results[f];
            std::sort(walls[f].begin(), walls[f].end());
            const double wall = walls[f][walls[f].size() / 2];
            if (f == 0) piWall = wall;
            MechanismSpec precise = spec;
            precise.simulation.integrator = IntegratorType::RungeKuttaMerson;
            precise.simulation.accuracy = 1e-8;
            const MechanismRunResult ref = runMechanism(precise);
            const double samples = r.simTime_s / spec.actuators.front().controller.samplePeriod_s;
            const double n = double(spec.actuators.size()), perRealization = wall / double(r.stats.realizations) * 1e6;
            std::printf("| %s | %zu | %.1f | %.3f | %.1fx | %.2f | %.2f | %.2f | %.2f | %.2f | %+.4f |\n",
                        names[f].c_str(), spec.actuators.size(), r.simTime_s, wall, r.simTime_s / wall, wall / piWall,
                        double(r.stats.realizations) / samples, perRealization, perRealization / n, r.worst.Me_m * 1e6,
                        (r.worst.Me_m - ref.worst.Me_m) * 1e6);
            std::fflush(stdout);
        }
    }
    return 0;
}

// The integrator table: the scenario with each integrator and accuracy against a reference run.
int benchIntegrators(const std::string& file, double duration, bool skipReference, bool defaultOnly) {
    ScenarioSpec base = loadScenario(file);
    if (duration > 0) base.simulation.duration_s = duration;
    const double defaultCap = base.plant.actuator.bristleRateCap_per_s;
    std::printf("scenario %s, %.1f s, Ts = %g ms; default: %s, accuracy %g, bristle rate cap %s 1/s\n", file.c_str(),
                base.simulation.duration_s, base.controller.samplePeriod_s * 1e3, toString(base.simulation.integrator),
                base.simulation.accuracy, capText(defaultCap).c_str());
    std::printf("indexes over the last period in um; d* = difference from the reference run\n\n");
    std::printf(
        "| integrator | accuracy | bristle | wall s | x real | steps | real./sample | Me um | mu um | sigma um | "
        "dMe um | dmu um | dsigma um |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");

    auto run = [&base](const Config& c) {
        ScenarioSpec s = base;
        s.simulation.integrator = c.integrator;
        s.simulation.accuracy = c.accuracy;
        s.plant.actuator.bristleRateCap_per_s = c.cap_per_s;
        return runScenario(s);
    };
    RunResult ref;
    const Config refConfig{IntegratorType::RungeKuttaMerson, 1e-8, INFINITY};
    if (!skipReference) {
        ref = run(refConfig);
        printRow(refConfig, ref, nullptr, /*isReference=*/true);
    }
    // For a scenario with exact LuGre, the other rows take the plant's default cap.
    const double cap = std::isfinite(defaultCap) ? defaultCap : ActuatorParameters().bristleRateCap_per_s;
    // The scenario's own numerics first, then each integrator around it.
    const std::vector<Config> configs = {
        {base.simulation.integrator, base.simulation.accuracy, defaultCap},
        {IntegratorType::RungeKuttaMerson, 1e-3, cap},
        {IntegratorType::RungeKuttaMerson, 1e-4, cap},
        {IntegratorType::RungeKuttaMerson, 1e-5, cap},
        {IntegratorType::RungeKutta3, 1e-3, cap},
        {IntegratorType::RungeKutta3, 1e-4, cap},
        {IntegratorType::RungeKutta2, 1e-3, cap},
        {IntegratorType::Verlet, 1e-3, cap},
        {IntegratorType::CPodes, 1e-4, cap},
        {IntegratorType::RungeKuttaMerson, 1e-4, INFINITY},
        {IntegratorType::CPodes, 1e-4, INFINITY},
    };
    const size_t rows = defaultOnly ? 1 : configs.size();
    for (size_t i = 0; i < rows; ++i) {
        const Config& c = configs[i];
        try {
            const RunResult r = run(c);
            printRow(c, r, skipReference ? nullptr : &ref);
        } catch (const SimulationFailure& e) {
            std::printf("| %-9s | %-7g | %-6s | failed: %s |\n", toString(c.integrator), c.accuracy,
                        capText(c.cap_per_s).c_str(), e.what());
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    std::string file = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/normal_pi.xml";
    double duration = 0;
    bool skipReference = false, mechanisms = false;
    int runs = 3;
    CLI::App app{
        "hydrosim-bench: speed and accuracy of the integrators on one scenario, or of the reference "
        "mechanisms; prints figures, is not a test"};
    auto* scenario = app.add_option("--scenario", file, "scenario XML file (default scenarios/normal_pi.xml)")
                         ->check(CLI::ExistingFile);
    auto* durationOpt = app.add_option("--duration", duration, "simulated seconds instead of the scenario's")
                            ->check(CLI::PositiveNumber);
    bool defaultOnly = false;
    auto* skip = app.add_flag("--skip-reference", skipReference, "no reference run, so no d* columns");
    auto* onlyDefault =
        app.add_flag("--default-only", defaultOnly, "only the scenario's own numerics (and the reference)");
    auto* mech = app.add_flag("--mechanisms", mechanisms, "one row per reference mechanism instead");
    app.add_option("--runs", runs, "with --mechanisms: runs per mechanism, the median is shown")
        ->check(CLI::Range(1, 1000))
        ->needs(mech);
    mech->excludes(scenario)->excludes(durationOpt)->excludes(skip)->excludes(onlyDefault);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : 2; // 2: bad input, as hydrosim's own
    }
    try {
        if (mechanisms) return benchMechanisms(runs);
        return benchIntegrators(file, duration, skipReference, defaultOnly);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hydrosim-bench: %s\n", e.what());
        return 2;
    }
    return 0;
}
