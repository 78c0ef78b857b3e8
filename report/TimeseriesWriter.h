// SPDX-License-Identifier: Apache-2.0
#pragma once
// timeseries.csv written as the run goes (a RunObserver): the header of the run's columns
// (run/OutputColumns.h; the bench's or a mechanism's) at the start, then a row per output
// interval, every number as appendCsvNumber writes it, through a CsvWriter (its writer thread
// formats and writes, memory stays two batches).
#include <hydrosim/report/CsvWriter.h>
#include <hydrosim/run/RunObserver.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

class TimeseriesWriter : public RunObserver {
public:
    // Creates (or truncates) file; throws OutputError if it cannot.
    explicit TimeseriesWriter(std::filesystem::path file) : csv_(std::move(file)) {}

    void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double firstRow_s,
               double lastRow_s) override;
    // False once a write has failed (error() says why); the run then stops.
    bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) override;
    // Writes what is left and closes the file; throws OutputError if any write failed.
    void close() { csv_.close(); }
    // Why a write failed; empty if none did. Valid after close() or once row() has returned false.
    std::string error() const { return csv_.error(); }

private:
    CsvWriter csv_;
    bool begun_ = false;
};

} // namespace hydrosim
