// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/IntegratorFailure.h>

#include <algorithm>
#include <cstdio>

namespace hydrosim {

std::string integratorFailureInWords(const std::string& what, const SimulationSpec& simulation) {
    char accuracy[32];
    std::snprintf(accuracy, sizeof accuracy, "%g", simulation.accuracy);
    const std::string integrator = toString(simulation.integrator);
    if (what.find("Unable to advance time") != std::string::npos)
        return integrator + "'s step shrank to nothing: accuracy " + accuracy +
               " cannot be met (finer than double precision holds, or a state changes faster than any step follows)";
    if (what.find("CPodes") != std::string::npos)
        return std::string("CPodes could not take a step at accuracy ") + accuracy +
               " (its error test or Newton iteration failed repeatedly)";
    if (what.find("NaN") != std::string::npos || what.find("nan") != std::string::npos)
        return integrator + " met a state or derivative that is not a number";
    // Anything else: its first line of substance, cut.
    std::string line;
    for (std::size_t begin = 0; begin < what.size();) {
        const std::size_t end = std::min(what.find('\n', begin), what.size());
        line = what.substr(begin, end - begin);
        begin = end + 1;
        const std::size_t b = line.find_first_not_of(" \t");
        if (b != std::string::npos && line.compare(b, 25, "SimTK Exception thrown at") != 0) {
            line.erase(0, b);
            break;
        }
        line.clear();
    }
    return integrator + " failed: " + (line.size() > 160 ? line.substr(0, 160) + "..." : line);
}

} // namespace hydrosim
