// SPDX-License-Identifier: Apache-2.0
#pragma once
// --max-wall as a bound on the whole process, whatever it is doing: loading, building the
// system, the static start, the integration or the outputs. A run stops itself at its next sample
// once the limit has passed (run/RunRecorder, the message saying how far it got); one that does not
// within the grace period (stuck in a long set-up or one long integrator call) is ended by this
// watchdog's thread: one line on stderr, the staging folders removed (report/OutputSet.h), exit 3.
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

namespace hydrosim {

class WallClockWatchdog {
public:
    // Ends the process at start + maxWall_s + grace_s [s] unless destroyed before; maxWall_s
    // infinite: no thread, no limit.
    WallClockWatchdog(double maxWall_s, std::chrono::steady_clock::time_point start, double grace_s = 0.5);
    ~WallClockWatchdog();
    WallClockWatchdog(const WallClockWatchdog&) = delete;
    WallClockWatchdog& operator=(const WallClockWatchdog&) = delete;

private:
    std::mutex m_;
    std::condition_variable cv_;
    bool done_ = false;
    std::thread thread_;
};

} // namespace hydrosim
