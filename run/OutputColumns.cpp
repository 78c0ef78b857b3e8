// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/run/OutputColumns.h>

#include <hydrosim/run/MechanismSpec.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Simulation.h>

#include <algorithm>
#include <stdexcept>

namespace hydrosim {

void benchRowValues(const SampleRecord& r, double* out) {
    const ActuatorReadout& p = r.plant;
    const double v[kBenchPlantColumns] = {r.t_s,
                                          r.ref.x_m,
                                          r.y_m,
                                          r.yMeasured_m,
                                          r.error_m,
                                          r.command_V,
                                          p.spool,
                                          p.P1_Pa,
                                          p.P2_Pa,
                                          p.bristle_m,
                                          p.frictionForce_N,
                                          r.commandRaw_V,
                                          p.strokeRate_m_per_s,
                                          p.Q1_m3_per_s,
                                          p.Q2_m3_per_s,
                                          p.endStopForce_N};
    std::copy(v, v + kBenchPlantColumns, out);
}

void benchRowValues(const RunResult& r, std::size_t i, double* out) {
    benchRowValues(r.rows[i], out);
    std::copy(r.signalRow(i), r.signalRow(i) + r.signalNames.size(), out + kBenchPlantColumns);
}

std::vector<std::string> benchColumns(const std::vector<std::string>& signalNames) {
    std::vector<std::string> columns(std::begin(kBenchColumns), std::end(kBenchColumns));
    columns.insert(columns.end(), signalNames.begin(), signalNames.end());
    return columns;
}

std::string actuatorColumn(const MechanismSpec& spec, std::size_t i, const std::string& quantity) {
    if (std::find(std::begin(kActuatorColumns), std::end(kActuatorColumns), quantity) == std::end(kActuatorColumns))
        throw std::invalid_argument("actuatorColumn: no actuator column '" + quantity + "'");
    if (!spec.bench) return spec.actuators.at(i).name + "." + quantity;
    return quantity == "s" ? "y" : quantity == "s_ref" ? "x1d" : quantity;
}

std::size_t columnOf(const std::vector<std::string>& columns, const std::string& name) {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::logic_error("the run's rows have no column " + name);
    return std::size_t(it - columns.begin());
}

std::vector<std::string> outputColumns(const MechanismSystem& m) {
    if (m.spec().bench) return benchColumns(m.controller(0).signalNames());
    std::vector<std::string> columns{"t"};
    for (const MechanismActuatorSpec& a : m.spec().actuators)
        for (const char* c : kActuatorColumns) columns.push_back(a.name + "." + c);
    for (const std::string& j : m.jointColumns()) columns.push_back(j);
    for (const std::string& c : m.circuitColumns()) columns.push_back(c);
    return columns;
}

void outputValues(const MechanismSystem& m, const SimTK::State& s, const std::vector<const SampleRecord*>& latest,
                  double* out) {
    if (m.spec().bench) {
        benchRowValues(*latest.front(), out);
        m.controller(0).signalValues(out + kBenchPlantColumns);
        return;
    }
    *out++ = s.getTime();
    for (const SampleRecord* a : latest) {
        const SampleRecord& r = *a;
        for (double x :
             {r.y_m, r.ref.x_m, r.error_m, r.command_V, r.plant.P1_Pa, r.plant.P2_Pa, r.plant.frictionForce_N})
            *out++ = x;
    }
    m.jointValues(s, out);
    m.circuitValues(s, out + m.jointColumns().size());
}

} // namespace hydrosim
