// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/RunEnvelopes.h>

#include <hydrosim/run/OutputColumns.h>

#include <algorithm>

namespace hydrosim {

RunEnvelopes::RunEnvelopes(std::size_t bins) : bins_(bins) {}

RunEnvelopes RunEnvelopes::of(const RunResult& r, std::size_t bins) {
    RunEnvelopes e(bins);
    if (r.rows.empty()) return e;
    e.start(benchColumns(r.signalNames), r.rows.front().t_s, r.rows.back().t_s);
    std::vector<double> row(kBenchPlantColumns + r.signalNames.size());
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        benchRowValues(r, i, row.data());
        e.add(row.data());
    }
    return e;
}

void RunEnvelopes::begin(const MechanismSystem&, const std::vector<std::string>& columns, double firstRow_s,
                         double lastRow_s) {
    start(columns, firstRow_s, lastRow_s);
}

bool RunEnvelopes::row(const MechanismSystem&, const SimTK::State&, const double* values) {
    add(values);
    return true;
}

void RunEnvelopes::start(const std::vector<std::string>& columns, double firstRow_s, double lastRow_s) {
    names_.assign(columns.begin() + 1, columns.end()); // column 0 is t
    envelopes_.assign(names_.size(), M4Envelope(firstRow_s, lastRow_s, bins_));
    rows_ = 0;
}

void RunEnvelopes::add(const double* values) {
    for (std::size_t k = 0; k < envelopes_.size(); ++k) envelopes_[k].add(values[0], values[k + 1]);
    ++rows_;
}

const M4Envelope* RunEnvelopes::column(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    return it == names_.end() ? nullptr : &envelopes_[std::size_t(it - names_.begin())];
}

} // namespace hydrosim
