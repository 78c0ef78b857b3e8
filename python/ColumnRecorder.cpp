// SPDX-License-Identifier: Apache-2.0
#include "ColumnRecorder.h"

namespace hydrosim::python {

bool ColumnRecorder::goOn() {
    if (keepGoing_ && ++count_ % kAskEvery == 0 && !keepGoing_()) interrupted_ = true;
    return !interrupted_;
}

void ColumnRecorder::begin(const MechanismSystem&, const std::vector<std::string>& columns, double, double) {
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
