// SPDX-License-Identifier: Apache-2.0
#include "WallClockWatchdog.h"

#include <hydrosim/report/OutputSet.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace hydrosim {

WallClockWatchdog::WallClockWatchdog(double maxWall_s, std::chrono::steady_clock::time_point start, double grace_s) {
    if (!std::isfinite(maxWall_s)) return;
    const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(maxWall_s + grace_s));
    thread_ = std::thread([this, deadline, start, maxWall_s] {
        std::unique_lock<std::mutex> lock(m_);
        if (cv_.wait_until(lock, deadline, [this] { return done_; })) return;
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        // First, so that a set being committed is either in place or removed when the line says which.
        const AbandonedOutputs left = abandonOutputSets();
        std::fprintf(stderr,
                     "hydrosim: stopped after %.3g s of wall time (--max-wall %g s), before the run reached a "
                     "sample at which to stop; %s\n",
                     wall, maxWall_s, abandonedOutputsInWords(left).c_str());
        std::_Exit(3);
    });
}

WallClockWatchdog::~WallClockWatchdog() {
    if (!thread_.joinable()) return;
    {
        const std::lock_guard<std::mutex> lock(m_);
        done_ = true;
    }
    cv_.notify_one();
    thread_.join();
}

} // namespace hydrosim
