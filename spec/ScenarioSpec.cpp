#include <hydrosim/spec/ScenarioSpec.h>

#include <cmath>

namespace hydrosim {

double TrajectorySpec::period_s() const {
    switch (type) {
    case TrajectoryType::AtanSine: return 2.0 * M_PI / frequency_rad_per_s;
    case TrajectoryType::Constant: return 1.0;
    }
    return 1.0;
}

const char* toString(ControllerType t) {
    switch (t) {
    case ControllerType::OFALuGre: return "OFALuGre";
    case ControllerType::OFAC: return "OFAC";
    case ControllerType::ESOC: return "ESOC";
    case ControllerType::PI: return "PI";
    }
    return "?";
}

const char* toString(IntegratorType t) {
    switch (t) {
    case IntegratorType::RungeKuttaMerson: return "rk_merson";
    case IntegratorType::RungeKutta3: return "rk3";
    case IntegratorType::RungeKutta2: return "rk2";
    case IntegratorType::CPodes: return "cpodes";
    case IntegratorType::Verlet: return "verlet";
    }
    return "?";
}

const char* toString(TrajectoryType t) {
    switch (t) {
    case TrajectoryType::AtanSine: return "atan_sine";
    case TrajectoryType::Constant: return "constant";
    }
    return "?";
}

} // namespace hydrosim
