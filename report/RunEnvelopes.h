// SPDX-License-Identifier: Apache-2.0
#pragma once
// What the plots draw of one run: the M4 envelope (report/M4Envelope.h) of every timeseries.csv
// column against t at the plots' pixel width, built row by row as the run goes (a RunObserver, so
// the rows need not be kept) or from the rows of a bench's RunResult held in memory. Either way
// the same samples give the same points.
#include <hydrosim/report/M4Envelope.h>
#include <hydrosim/run/RunObserver.h>
#include <hydrosim/run/Simulation.h>

#include <cstddef>
#include <string>
#include <vector>

namespace hydrosim {

class RunEnvelopes : public RunObserver {
public:
    explicit RunEnvelopes(std::size_t bins);
    // From the rows of a bench's run recorded in memory (runScenario without observers).
    static RunEnvelopes of(const RunResult& r, std::size_t bins);

    void begin(const MechanismSystem& m, const std::vector<std::string>& columns, double firstRow_s,
               double lastRow_s) override;
    bool row(const MechanismSystem& m, const SimTK::State& s, const double* values) override;

    std::size_t rows() const { return rows_; }
    // The envelope of the column named as in timeseries.csv (against t); null if the run has none.
    const M4Envelope* column(const std::string& name) const;

private:
    void start(const std::vector<std::string>& columns, double firstRow_s, double lastRow_s);
    void add(const double* values);

    std::size_t bins_, rows_ = 0;
    std::vector<std::string> names_; // the columns after t
    std::vector<M4Envelope> envelopes_;
};

} // namespace hydrosim
