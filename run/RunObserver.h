// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a run's output rows go as the run goes (one per output interval, after every controller
// has sampled), for the bench and for any mechanism alike: report/TimeseriesWriter streams them
// into timeseries.csv, report/RunEnvelopes keeps what the bench's plots draw,
// mechanism/MechanismOutputs' frame recorder what a mechanism's pictures draw. The columns are
// run/OutputColumns.h's: the bench's for a bench scenario, a mechanism's otherwise. An observer
// sees the system and the state too, for what the columns do not hold.
#include <string>
#include <vector>

namespace SimTK {
class State;
}

namespace hydrosim {

class MechanismSystem;

class RunObserver {
public:
    virtual ~RunObserver() = default;
    // Before the first row: the columns (outputColumns), and the times [s] the first and the last
    // row of a complete run have.
    virtual void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double firstRow_s,
                       double lastRow_s) = 0;
    // One row: values[0 .. columns.size()), the state realized to Stage::Position. Return false
    // to stop the run (an output that cannot take more, e.g. a full disk); keep the reason to
    // report it.
    virtual bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) = 0;
};

} // namespace hydrosim
