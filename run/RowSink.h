// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a run's output rows (one controller sample per output interval: the sample's record and
// the controller's logged signals) go as the run goes, so that a long run's memory does not grow
// with its duration: report/TimeseriesWriter streams them into timeseries.csv, report/RunEnvelopes
// keeps what the plots draw. Without a sink, runScenario keeps every row in RunResult::rows.
#include <hydrosim/model/ControllerEventHandler.h>

#include <string>
#include <vector>

namespace hydrosim {

class RowSink {
public:
    virtual ~RowSink() = default;
    // Before the first row: the controller's signal names (the columns after the plant's), and
    // the times [s] the first and the last row of a complete run will have.
    virtual void begin(const std::vector<std::string>& signalNames, double firstRow_s, double lastRow_s) = 0;
    // One row; signals holds signalNames.size() values. Return false to stop the run (a sink
    // that cannot take more, e.g. a full disk); it keeps the reason for its owner to report.
    virtual bool row(const SampleRecord& r, const double* signals) = 0;
};

} // namespace hydrosim
