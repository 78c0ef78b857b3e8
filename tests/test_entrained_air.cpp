// SPDX-License-Identifier: Apache-2.0
// A fluid with entrained air (docs/plant.md "Entrained air"; docs/design/circuits.md): each chamber's
// modulus at its own absolute pressure,
//   b_eff(p) = bl (1 + a X) / (1 + a X bl/(n p)),  X = (p_atm/p)^(1/n),  a = a0/(1 - a0),
// checked on a closed chamber that an overrunning rod pulls open: the plant's chamber pressure
// against an integration, in this test, of that chamber's one equation
//   P' = b_eff(P)/V(t) (-A1 v),  V(t) = V1(0) + A1 v t
// by classical Runge-Kutta with its own b_eff. Without air the same chamber goes below vacuum,
// which the run refuses as before; with it, the pressure flattens above zero absolute.
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/input/ScenarioLoader.h>
#include <hydrosim/physics/Fluid.h>

#include "CliHarness.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

using namespace hydrosim;

namespace {

constexpr double kPatm = 101325.0;

// The C50/30 of scenarios/models/c50_30.xml with its valve closed (an ideal spool at 0 V: no
// flow), no leakage, no friction: only the chambers' compressibility acts.
ActuatorParameters closedCylinder(double airFraction) {
    ActuatorParameters p = loadPlant(std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/models/c50_30.xml").actuator;
    p.valve.order = 0;
    p.internalLeakage_m3_per_s_Pa = p.externalLeakage_m3_per_s_Pa = 0;
    p.friction = FrictionModel::None;
    p.airFraction = airFraction;
    p.airPolytropicIndex = 1.4;
    return p;
}

// The test's own b_eff, written from docs/design/circuits.md.
double modulus(double bl, double a0, double n, double pAbs) {
    const double a = a0 / (1 - a0), X = std::pow(kPatm / pAbs, 1 / n);
    return bl * (1 + a * X) / (1 + a * X * bl / (n * pAbs));
}

// The rod pulled out at v [m/s] from mid-stroke (a prescribed motion: Simbody's Motion::Steady), P1 and
// P2 starting at P0 (gauge); P1 [Pa, gauge] at each of times.
std::vector<double> pulled(const ActuatorParameters& p, double v, double P0, const std::vector<double>& times) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SimTK::MobilizedBody::Slider rod(matter.Ground(), SimTK::Transform(),
                                     SimTK::Body::Rigid(SimTK::MassProperties(1, SimTK::Vec3(0), SimTK::Inertia(1))),
                                     SimTK::Transform());
    SimTK::Motion::Steady(rod, v);
    const double lmid = 1.0;
    HydraulicActuator cylinder(forces, matter.Ground(), SimTK::Vec3(-lmid, 0, 0), rod, SimTK::Vec3(0), lmid, p);
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    cylinder.setRestState(s);
    cylinder.setChamberPressures(s, P0, P0);
    cylinder.setCommand(s, 0.0);
    SimTK::RungeKuttaMersonIntegrator integ(system);
    integ.setAccuracy(1e-10);
    SimTK::TimeStepper ts(system, integ);
    ts.initialize(s);
    std::vector<double> out;
    for (double t : times) {
        ts.stepTo(t);
        out.push_back(cylinder.getReadout(integ.getState()).P1_Pa);
    }
    return out;
}

} // namespace

// The modulus itself: the liquid's far above atmospheric pressure, the air's n p near vacuum, and
// exactly the liquid's without air (the constant-modulus plant, bit for bit).
TEST(EntrainedAir, TheModulusIsTheLiquidsAtPressureAndTheAirsNearVacuum) {
    const Fluid none(2e8, 0.0, 1.4), air(2e8, 0.01, 1.4);
    EXPECT_EQ(none.bulkModulus_Pa(-1e5), 2e8);
    EXPECT_EQ(none.bulkModulus_Pa(1e7), 2e8);
    // At 16 MPa the air (1 % at p_atm) is compressed to 0.027 % of the volume: b within 1 % of bl.
    EXPECT_NEAR(air.bulkModulus_Pa(16e6) / 2e8, 1.0, 0.01);
    // 1 Pa absolute: b -> n p (1 + 1/(a X)), a X = 0.0101 (101325)^(1/1.4) = 38.
    const double p = 1.0, aX = 0.01 / 0.99 * std::pow(kPatm / p, 1 / 1.4);
    EXPECT_NEAR(air.bulkModulus_Pa(p - kPatm) / (1.4 * p * (1 + 1 / aX)), 1.0, 1e-6);
    for (double pAbs : {2e3, 5e4, kPatm, 1e6, 1.6e7})
        EXPECT_NEAR(air.bulkModulus_Pa(pAbs - kPatm), modulus(2e8, 0.01, 1.4, pAbs),
                    1e-9 * modulus(2e8, 0.01, 1.4, pAbs));
}

// 2 % of air, the rod pulled out 10 mm at 0.1 m/s from 0.5 MPa with the valve closed: chamber 1
// grows by 8 % and its pressure falls from 601 to 14.3 kPa absolute, flattening as the air takes
// the volume; the plant's P1 is the single-chamber equation's to 1e-7 of the absolute pressure
// (they agree to 2e-8: both integrations are far tighter). Without air the same motion would take
// it 15 MPa below vacuum.
TEST(EntrainedAir, AnOverrunChamberFollowsItsOneEquation) {
    const double a0 = 0.02, v = 0.1, P0 = 5e5;
    const ActuatorParameters p = closedCylinder(a0);
    std::vector<double> times;
    for (int k = 1; k <= 10; ++k) times.push_back(0.01 * k);
    const std::vector<double> plant = pulled(p, v, P0, times);

    const double A1 = p.area1_m2(), V0 = p.chamber1MidVolume_m3(), bl = p.bulkModulus_Pa;
    const auto rate = [&](double t, double P) {
        return modulus(bl, a0, 1.4, P + kPatm) / (V0 + A1 * v * t) * (-A1 * v);
    };
    double P = P0, t = 0;
    const double h = 1e-6;
    std::size_t next = 0;
    double lowest = P0;
    while (next < times.size()) {
        const double k1 = rate(t, P), k2 = rate(t + h / 2, P + h / 2 * k1), k3 = rate(t + h / 2, P + h / 2 * k2),
                     k4 = rate(t + h, P + h * k3);
        P += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        t += h;
        if (std::abs(t - times[next]) < h / 2) {
            EXPECT_NEAR(plant[next], P, 1e-7 * (P + kPatm)) << "t = " << t;
            lowest = std::min(lowest, P);
            ++next;
        }
    }
    EXPECT_LT(lowest + kPatm, 0.05 * (P0 + kPatm)) << "the chamber hardly expanded";
    EXPECT_GT(lowest + kPatm, 1e3) << "below the vapour floor";
    // The pure liquid's closed form for the same expansion: P0 - bl ln(V/V0).
    EXPECT_LT(P0 - bl * std::log((V0 + A1 * v * times.back()) / V0) + kPatm, -1e7);
}

TEST(EntrainedAir, ThePlantsAirIsCheckedWhereItIsRead) {
    EXPECT_THROW(
        {
            ActuatorParameters p = closedCylinder(1.0);
            SimTK::MultibodySystem system;
            SimTK::SimbodyMatterSubsystem matter(system);
            SimTK::GeneralForceSubsystem forces(system);
            HydraulicActuator(forces, matter.Ground(), SimTK::Vec3(0), matter.Ground(), SimTK::Vec3(1, 0, 0), 1.0, p);
        },
        std::invalid_argument);
}

// The shipped overrun (scenarios/mechanisms/boom_overrun.xml): with its 0.5 % of air the run
// completes and reports the lowest absolute chamber pressure, which is the lowest of its
// timeseries.csv's (sampled every output interval, so at or above the recorder's every-sample
// minimum, and within the 2 kPa the pressure moves in a millisecond there); with air_fraction 0
// the same run stops with exit 3 as before, the chamber below vacuum.
TEST(EntrainedAir, TheShippedOverrunCompletesWithAirAndStopsWithout) {
    namespace fs = std::filesystem;
    const fs::path d = hydrosim::testing::scratch("EntrainedAir", "overrun");
    const std::string file = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/boom_overrun.xml";
    const auto with = hydrosim::testing::runHydrosim("run " + file + " --out " + (d / "air").string(), d);
    ASSERT_EQ(with.exitCode, 0) << with.err;
    const auto summary = nlohmann::json::parse(hydrosim::testing::slurp(d / "air" / "summary.json"));
    const double reported = summary["actuators"]["boom"]["chamber_pressure_min_absolute_Pa"].get<double>();
    EXPECT_GT(reported, 1e3);
    EXPECT_LT(reported, 5e4);
    std::ifstream csv(d / "air" / "timeseries.csv");
    std::string line;
    std::getline(csv, line); // t, boom.s, boom.s_ref, boom.e, boom.u, boom.P1, boom.P2, ...
    double lowest = INFINITY;
    while (std::getline(csv, line)) {
        std::stringstream row(line);
        std::string cell;
        for (int c = 0; c < 7 && std::getline(row, cell, ','); ++c)
            if (c == 5 || c == 6) lowest = std::min(lowest, std::stod(cell) + kPatm);
    }
    EXPECT_GE(lowest, reported);
    EXPECT_LT(lowest - reported, 2e3);
    EXPECT_NE(with.out.find("lowest chamber pressure"), std::string::npos) << with.out;

    const auto without = hydrosim::testing::runHydrosim(
        "run " + file + " --out " + (d / "none").string() + " --set \"actuator[boom].plant.fluid.air_fraction=0\"", d);
    EXPECT_EQ(without.exitCode, 3);
    EXPECT_NE(without.err.find("is below Pr - 1 bar"), std::string::npos) << without.err;
    EXPECT_NE(without.err.find("the oil would cavitate"), std::string::npos) << without.err;
}

TEST(EntrainedAir, AirWithTheReducedPlantIsRefused) {
    namespace fs = std::filesystem;
    const fs::path d = hydrosim::testing::scratch("EntrainedAir", "reduced");
    const auto r = hydrosim::testing::runHydrosim(
        "run " + std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/normal_pi.xml --out " + (d / "out").string() +
            " --set plant.cylinder.model=load_pressure --set plant.fluid.air_fraction=0.01",
        d);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--set plant.fluid.air_fraction=0.01: expected 0 with the reduced load_pressure plant"),
              std::string::npos)
        << r.err;
}
