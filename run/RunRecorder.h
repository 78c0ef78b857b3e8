// SPDX-License-Identifier: Apache-2.0
#pragma once
// The sink of a scenario run's controller samples: keeps the error and command of the samples the
// indexes are taken over (the last reference period); keeps one full record (plant readout and
// the controller's signals) per output interval if asked, for a run whose rows stay in memory
// (else the output rows go to observers, run/RunObserver.h, and it keeps only the last one's
// sample); checks each sample against the model's range of validity (finite values, pressures in
// [Pr - 1 bar, 3 Ps], chambers with positive volume) and the integrator's work against a budget;
// stops the run at the first violation; and shows progress on stderr. Storage is reserved for the
// whole run up front, so recording allocates nothing per sample.
#include <hydrosim/model/ControllerEventHandler.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/input/ScenarioSpec.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace hydrosim {

class RunRecorder : public SampleSink {
public:
    // keepRows: keep a row per output interval in rows() and signalValues().
    RunRecorder(const ScenarioSpec& spec, bool showProgress, bool keepRows = true);

    // indexPeriod_s: the window the indexes are taken over; by default the trajectory's period.
    RunRecorder(const ScenarioSpec& spec, double indexPeriod_s, bool showProgress, bool keepRows);

    const ScenarioSpec& spec() const { return spec_; }
    bool record(const SampleRecord& r, const Controller& c) override;
    // Stop the run when the integrator takes more than kMaxStepsPerSample (input/ScenarioSpec.h,
    // whose bound loading checks the plant's time scales against) attempted steps a sample over a
    // window of kStepWindow samples: a plant too stiff for it that loading cannot foresee (stiff
    // only at times, or through the error control) would otherwise run for hours. Counted, not
    // timed, so a run stops at the same sample on every machine.
    void watch(const SimTK::Integrator& integrator) { integrator_ = &integrator; }
    // Stop the run once maxWall_s of wall time have passed since start (checked every 200 samples).
    void limitWallTime(double maxWall_s, std::chrono::steady_clock::time_point start);
    static constexpr long kStepWindow = 200;
    // The budget between two samples, which runScenario gives the integrator as its internal step
    // limit (a plant far too stiff never reaches the next sample for record() to see it).
    static constexpr int kMaxStepsBetweenSamples = 100000;
    // "the plant is too stiff for <integrator> at this accuracy (check ...)": how a budget failure ends.
    static std::string tooStiff(const ScenarioSpec& spec);
    // What a recorder reserves up front for the index window of period [s] [bytes] (and its rows,
    // without row sinks), for a run to check it fits before it starts (run/MemoryLimit.h).
    static double reservedBytes(const ScenarioSpec& spec, double period_s, bool keepsRows);
    void endProgress() const;

    // The first sample outside the model's range: why, and when [s]; empty if none.
    const std::string& failure() const { return failure_; }
    double failureTime_s() const { return failureTime_; }

    // The last sample at an output interval (what the output row at its instant shows).
    const SampleRecord& lastRowSample() const { return last_; }
    // The time [s] of the last output row of a complete run (a row every output interval from t = 0).
    double lastRow_s() const { return lastRow_s_; }

    std::vector<ErrorSample>& errors() { return errors_; }
    std::vector<SampleRecord>& rows() { return rows_; }
    std::vector<std::string>& signalNames() { return signalNames_; }
    // Row-major, signalNames().size() values per row of rows().
    std::vector<double>& signalValues() { return signalValues_; }
    double uMax_V() const { return uMax_; }
    // The lowest chamber pressure of any sample, min(P1, P2) over the run [Pa, gauge].
    double minChamberPressure_Pa() const { return pMin_; }

private:
    bool fail(double t, const std::string& why);
    bool check(const SampleRecord& r);

    const ScenarioSpec& spec_;
    bool progress_;
    long outputEvery_;
    bool keepRows_;
    SampleRecord last_;
    double keepErrorsFrom_s_, lastRow_s_;
    long count_ = 0;
    double uMax_ = 0;
    double pMin_ = INFINITY;
    std::vector<ErrorSample> errors_;
    std::vector<SampleRecord> rows_;
    std::vector<std::string> signalNames_;
    std::vector<double> signalValues_;
    std::string failure_;
    double failureTime_ = 0;
    const SimTK::Integrator* integrator_ = nullptr;
    double maxWall_s_ = INFINITY;
    std::chrono::steady_clock::time_point wallStart_;
    long long attemptsAtWindowStart_ = 0;
    double windowStart_s_ = 0;
};

} // namespace hydrosim
