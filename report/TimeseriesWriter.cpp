// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/TimeseriesWriter.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>

namespace hydrosim {

void TimeseriesWriter::begin(const std::vector<std::string>& signalNames, double, double) {
    values_.assign(kTimeseriesPlantColumns + signalNames.size(), 0.0);
    begun_ = csv_.begin(timeseriesHeader(signalNames), values_.size());
}

bool TimeseriesWriter::row(const SampleRecord& r, const double* signals) {
    if (!begun_) return false;
    timeseriesValues(r, values_.data());
    std::copy(signals, signals + (values_.size() - kTimeseriesPlantColumns), values_.begin() + kTimeseriesPlantColumns);
    return csv_.row(values_.data());
}

} // namespace hydrosim
