// hydrosim: runs scenario files.
//   hydrosim run SCENARIO.xml [--out DIR] [--set PATH=VALUE ...]
// Exit codes: 0 success, 2 bad input, 3 simulation failure.
#include "model/OutputFiles.h"
#include "model/ScenarioLoader.h"
#include "model/Simulation.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitSimulationFailure = 3;

int runCommand(const std::string& scenarioFile, std::string outDir, const std::vector<std::string>& sets) {
    using namespace hydrosim;
    std::vector<Override> overrides;
    for (const auto& s : sets) overrides.push_back(parseOverride(s));
    const ScenarioSpec spec = loadScenario(scenarioFile, overrides);
    if (outDir.empty()) outDir = "out/" + spec.name;

    RunOptions options;
    options.showProgress = ::isatty(STDERR_FILENO);
    std::printf("hydrosim: running %s (%s, %.1f s)\n", spec.name.c_str(), scenarioFile.c_str(), spec.simulation.duration_s);
    std::fflush(stdout);
    RunResult result;
    try {
        result = runScenario(spec, options);
    } catch (const SimulationFailure&) {
        // Nothing in DIR may look like this run's result.
        std::error_code ec;
        for (const char* f : {"timeseries.csv", "summary.json"}) std::filesystem::remove(std::filesystem::path(outDir) / f, ec);
        throw;
    }
    writeRunOutputs(outDir, result);
    std::printf("%s  outputs       %s/{timeseries.csv,summary.json}\n", summaryTable(result).c_str(), outDir.c_str());
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"hydrosim: electro-hydraulic servo actuator simulations on Simbody"};
    app.require_subcommand(1);

    std::string scenarioFile, outDir;
    std::vector<std::string> sets;
    CLI::App* run = app.add_subcommand("run", "run one scenario file; writes DIR/timeseries.csv and DIR/summary.json");
    run->add_option("scenario", scenarioFile, "scenario XML file")->required();
    run->add_option("--out", outDir, "output directory (default out/<scenario name>)");
    run->add_option("--set", sets, "override a scenario field by its XML path, e.g. controller.Ts=2e-4")
        ->type_name("PATH=VALUE");

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : kExitBadInput;
    }

    try {
        if (*run) return runCommand(scenarioFile, outDir, sets);
    } catch (const hydrosim::InputError& e) {
        std::fprintf(stderr, "hydrosim: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const hydrosim::SimulationFailure& e) {
        std::fprintf(stderr, "hydrosim: %s\n", e.what());
        return kExitSimulationFailure;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "hydrosim: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
