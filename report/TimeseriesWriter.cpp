// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/TimeseriesWriter.h>

#include <hydrosim/report/OutputFiles.h>

namespace hydrosim {

void TimeseriesWriter::begin(const MechanismSystem&, const std::vector<std::string>& columns, double, double) {
    begun_ = csv_.begin(csvHeader(columns), columns.size());
}

bool TimeseriesWriter::row(const MechanismSystem&, const SimTK::State&, const double* values) {
    return begun_ && csv_.row(values);
}

} // namespace hydrosim
