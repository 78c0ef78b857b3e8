// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/MemoryLimit.h>

#include <hydrosim/input/InputError.h>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

namespace hydrosim {

namespace {

double softLimit(int resource) {
    rlimit r{};
    if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY) return INFINITY;
    return double(r.rlim_cur);
}

double memAvailable() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    double kB = 0;
    std::string unit;
    while (in >> key >> kB >> unit)
        if (key == "MemAvailable:") return kB * 1024.0;
    return INFINITY;
}

// "5.12 GB", "256 kB": in the largest unit that leaves a number of at least 1.
std::string sized(double bytes) {
    const char* units[] = {"B", "kB", "MB", "GB", "TB"};
    int u = 0;
    while (u < 4 && bytes >= 1000) {
        bytes /= 1000;
        ++u;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g %s", bytes, units[u]);
    return buf;
}

} // namespace

double processMemoryLimit_bytes() { return std::min({softLimit(RLIMIT_AS), softLimit(RLIMIT_DATA), memAvailable()}); }

void checkMemoryFits(const char* what, std::size_t count, double bytesEach, const std::string& where) {
    const double need = double(count) * bytesEach, limit = processMemoryLimit_bytes();
    if (!(need > 0.5 * limit)) return;
    throw InputError(where + ": the run would reserve " + sized(need) + " for " + what + " (" + std::to_string(count) +
                     " of " + sized(bytesEach) + " each), more than half of what this process may use, " +
                     sized(limit) + " (the smallest of ulimit -v, ulimit -d and the machine's available memory)");
}

} // namespace hydrosim
