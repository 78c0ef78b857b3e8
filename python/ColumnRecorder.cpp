// SPDX-License-Identifier: Apache-2.0
#include "ColumnRecorder.h"

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>

namespace hydrosim::python {

void ColumnRecorder::begin(const std::vector<std::string>& signalNames, double, double) {
    // timeseries.csv's header is the one list of the bench's column names.
    std::string header = timeseriesHeader(signalNames);
    header.pop_back(); // its newline
    names_.clear();
    for (std::size_t start = 0;;) {
        const std::size_t comma = header.find(',', start);
        names_.push_back(header.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    scratch_.resize(kTimeseriesPlantColumns);
    reserve();
}

bool ColumnRecorder::goOn() {
    if (keepGoing_ && ++count_ % kAskEvery == 0 && !keepGoing_()) interrupted_ = true;
    return !interrupted_;
}

bool ColumnRecorder::row(const SampleRecord& r, const double* signals) {
    if (!goOn()) return false;
    timeseriesValues(r, scratch_.data());
    rowMajor_.insert(rowMajor_.end(), scratch_.begin(), scratch_.end());
    rowMajor_.insert(rowMajor_.end(), signals, signals + (names_.size() - kTimeseriesPlantColumns));
    return true;
}

void ColumnRecorder::begin(const MechanismSystem&, const std::vector<std::string>& columns) {
    names_ = columns;
    reserve();
}

bool ColumnRecorder::row(const MechanismSystem&, const SimTK::State&, const double* values) {
    if (!goOn()) return false;
    rowMajor_.insert(rowMajor_.end(), values, values + names_.size());
    return true;
}

ColumnTable ColumnRecorder::take() {
    ColumnTable t;
    t.names = std::move(names_);
    const std::size_t n = t.names.size();
    t.rows = n ? rowMajor_.size() / n : 0;
    t.data.resize(rowMajor_.size());
    for (std::size_t i = 0; i < t.rows; ++i)
        for (std::size_t k = 0; k < n; ++k) t.data[k * t.rows + i] = rowMajor_[i * n + k];
    rowMajor_.clear();
    rowMajor_.shrink_to_fit();
    return t;
}

} // namespace hydrosim::python
