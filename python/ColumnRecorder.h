// SPDX-License-Identifier: Apache-2.0
#pragma once
// A run's output rows kept in memory as columns, for Python's numpy arrays (python/Module.cpp), as
// a RunObserver: the names and values are timeseries.csv's (run/OutputColumns.h), unrounded.
#include <hydrosim/run/RunObserver.h>

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace hydrosim::python {

// Columns of doubles, each rows() values long and contiguous (column-major).
struct ColumnTable {
    std::vector<std::string> names;
    std::vector<double> data; // names.size() * rows
    std::size_t rows = 0;
    const double* column(std::size_t k) const { return data.data() + k * rows; }
};

class ColumnRecorder : public RunObserver {
public:
    // expectedRows: the run's row count, if known, so that the rows are never moved as they come.
    // keepGoing, if set, is asked every kAskEvery rows whether the run goes on (Python's Ctrl-C);
    // false refuses the row, which stops the run, and interrupted() then says so.
    explicit ColumnRecorder(std::size_t expectedRows = 0, std::function<bool()> keepGoing = {})
        : expectedRows_(expectedRows), keepGoing_(std::move(keepGoing)) {}
    static constexpr std::size_t kAskEvery = 250; // 0.25 s of simulated time at 1 ms rows
    void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double firstRow_s,
               double lastRow_s) override;
    bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) override;
    // After the run: the rows as columns (one transposition, not a copy per value from Python).
    ColumnTable take();
    bool interrupted() const { return interrupted_; }

private:
    void reserve() { rowMajor_.reserve(expectedRows_ * names_.size()); }
    bool goOn(); // keepGoing's answer at every kAskEvery-th row

    std::size_t expectedRows_;
    std::function<bool()> keepGoing_;
    std::size_t count_ = 0;
    bool interrupted_ = false;
    std::vector<std::string> names_;
    std::vector<double> rowMajor_;
};

} // namespace hydrosim::python
