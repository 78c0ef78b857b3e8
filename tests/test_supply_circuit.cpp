// SPDX-License-Identifier: Apache-2.0
// A supply shared by several valves (forces/HydraulicSupply over physics/SupplyNode;
// docs/design/circuits.md "Checks"), against numbers this test computes from the characteristics
// alone:
//   - a fixed pump against a closed circuit settles where its relief valve passes its whole flow;
//   - an accumulator drained through a leak gives up the oil its polytropic law says;
//   - three valves opened to 1, 1/2 and 1/4 on a flow-limited pump share its flow as their openings,
//     at the node pressure the orifice equations give.
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/forces/HydraulicSupply.h>
#include <hydrosim/physics/Fluid.h>

#include "CliHarness.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>

using namespace hydrosim;

namespace {

constexpr double kLpm = 1e-3 / 60; // m^3/s per L/min

struct Circuit {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    HydraulicSupply supply;
    std::vector<std::unique_ptr<HydraulicActuator>> cylinders;
    std::vector<SimTK::MobilizedBody::Slider> rods;
    SimTK::State state;

    explicit Circuit(const SupplyParameters& p) : supply(forces, p) {}
    // A bench cylinder (docs/design/plant.md) on a 10 kg slider, frictionless and without leakage,
    // its spool ideal, fed by the supply.
    void addCylinder() {
        rods.emplace_back(matter.Ground(), SimTK::Transform(),
                          SimTK::Body::Rigid(SimTK::MassProperties(10, SimTK::Vec3(0), SimTK::Inertia(1))),
                          SimTK::Transform());
        ActuatorParameters a;
        a.friction = FrictionModel::None;
        a.internalLeakage_m3_per_s_Pa = 0;
        a.valve.order = 0;
        cylinders.push_back(std::make_unique<HydraulicActuator>(forces, matter.Ground(), SimTK::Vec3(-1, 0, 0),
                                                                rods.back(), SimTK::Vec3(0), 1.0, a));
        supply.feed(*cylinders.back());
    }
    void start(double Ps) {
        system.realizeTopology();
        state = system.getDefaultState();
        supply.setPressure(state, Ps);
        for (auto& c : cylinders) c->setRestState(state);
    }
    void integrate(double T, const std::function<void(const SimTK::State&)>& each = {}) {
        SimTK::RungeKuttaMersonIntegrator integ(system);
        integ.setAccuracy(1e-9);
        SimTK::TimeStepper ts(system, integ);
        ts.initialize(state);
        for (int k = 1; k <= int(std::lround(T * 1e3)); ++k) {
            ts.stepTo(k * 1e-3);
            if (each) each(integ.getState());
        }
        state = integ.getState();
    }
};

// The root of f on [lo, hi] by bisection, f(lo) < 0 < f(hi).
double root(const std::function<double(double)>& f, double lo, double hi) {
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

} // namespace

// 20 L/min into a 1 L node against a relief cracking at 16 MPa with 30 L/min at 18 MPa: the pressure
// rises and settles where Q_rated (Ps - p_crack)/dp_ov sqrt(Ps/(p_crack + dp_ov)) = 20 L/min (the
// opening there is 0.68, inside the ramp's straight part), 17.36 MPa; the node's own steady
// pressure says the same; the relief then passes the pump's flow.
TEST(SupplyCircuit, AFixedPumpAgainstAClosedCircuitSettlesWhereTheReliefPassesItsFlow) {
    SupplyParameters p;
    p.nodeVolume_m3 = 1e-3;
    p.pump.kind = PumpParameters::Kind::Fixed;
    p.pump.flow_m3_per_s = 20 * kLpm;
    p.relief = {true, 16e6, 30 * kLpm, 2e6};
    Circuit c(p);
    c.start(10e6);
    c.integrate(1.0);
    const double expected =
        root([](double Ps) { return 30 * kLpm * (Ps - 16e6) / 2e6 * std::sqrt(Ps / 18e6) - 20 * kLpm; }, 16e6, 18e6);
    EXPECT_NEAR(c.supply.getPressure(c.state), expected, 1e-6 * expected);
    EXPECT_NEAR(c.supply.getSteadyPressure(), expected, 1e-6 * expected);
    c.system.realize(c.state, SimTK::Stage::Velocity);
    EXPECT_NEAR(c.supply.getReliefFlow(c.state), 20 * kLpm, 1e-6 * 20 * kLpm);
}

// A 1 L accumulator precharged to 8 MPa absolute on a 0.1 L node at 15 MPa, drained through a leak
// of 1e-11 m^3/(s Pa) (a stopped fixed pump's): the oil that has left, the integral of the leak's
// flow over the run (trapezoids every millisecond), is what the gas's polytropic law gives
// up between the start and the end, V0 ((p0/p_end)^(1/n) - (p0/p_start)^(1/n)), plus the node's
// liquid, V_s (P_start - P_end)/b, to 1e-5.
TEST(SupplyCircuit, AnAccumulatorGivesUpTheOilItsPolytropicLawSays) {
    SupplyParameters p;
    p.nodeVolume_m3 = 1e-4;
    p.pump.kind = PumpParameters::Kind::Fixed;
    p.pump.leakage_m3_per_s_Pa = 1e-11;
    p.accumulator = {true, 8e6, 1e-3, 1.4};
    Circuit c(p);
    const double P0 = 15e6;
    c.start(P0);
    double drained = 0, previous = P0;
    c.integrate(1.0, [&](const SimTK::State& s) {
        const double P = c.supply.getPressure(s);
        drained += 1e-3 * 1e-11 * 0.5 * (P + previous);
        previous = P;
    });
    const double P1 = c.supply.getPressure(c.state);
    EXPECT_LT(P1, 12e6) << "hardly drained"; // 11.55 MPa
    EXPECT_GT(P1 + kAtmosphere_Pa, 8e6) << "emptied: the law no longer applies";
    const auto gas = [](double P) { return 1e-3 * std::pow(8e6 / (P + kAtmosphere_Pa), 1 / 1.4); };
    const double expected = gas(P1) - gas(P0) + 1e-4 * (P0 - P1) / 2e8;
    EXPECT_NEAR(drained, expected, 1e-5 * expected);
}

// Three bench valves opened to xv = 1, 0.5, 0.25 (10, 5, 2.5 V) on a pump compensated at 10 MPa that
// gives at most 10 L/min, far less than the 40 L/min they would pass at 10 MPa: the node falls to
// where they pass the pump's flow. Unloaded and frictionless, each cylinder's chambers sit at
// (Ps + Pr)/2, so each valve passes kq xv sqrt(Ps/2) and the node settles at
// Ps = 2 (Q_max/(kq sum xv))^2 = 0.633 MPa; the cylinders move at kq xv_i sqrt(Ps/2)/A, in the
// ratio of their openings, and their flows add up to the pump's.
TEST(SupplyCircuit, AFlowLimitedPumpIsSharedAsTheValvesOpenings) {
    SupplyParameters p;
    p.nodeVolume_m3 = 1e-4;
    p.pump.kind = PumpParameters::Kind::PressureCompensated;
    p.pump.maxFlow_m3_per_s = 10 * kLpm;
    p.pump.compensatorPressure_Pa = 10e6;
    p.pump.compensatorBand_Pa = 5e5;
    Circuit c(p);
    for (int i = 0; i < 3; ++i) c.addCylinder();
    c.start(10e6);
    const double volts[3] = {10, 5, 2.5};
    for (int i = 0; i < 3; ++i) c.cylinders[std::size_t(i)]->setCommand(c.state, volts[i]);
    c.integrate(0.2);
    c.system.realize(c.state, SimTK::Stage::Velocity);
    const ValveParameters v;
    const double kq = v.flowGainPerLand(), A = ActuatorParameters().area_m2;
    const double Ps = 2 * std::pow(10 * kLpm / (kq * 1.75), 2);
    EXPECT_NEAR(c.supply.getPressure(c.state), Ps, 1e-4 * Ps);
    double flows = 0;
    for (int i = 0; i < 3; ++i) {
        const double speed = kq * volts[i] / 10 * std::sqrt(Ps / 2) / A;
        const ActuatorReadout r = c.cylinders[std::size_t(i)]->getReadout(c.state);
        EXPECT_NEAR(r.strokeRate_m_per_s, speed, 1e-4 * speed) << "cylinder " << i;
        flows += r.supplyFlow_m3_per_s;
    }
    EXPECT_NEAR(flows, 10 * kLpm, 1e-6 * 10 * kLpm);
    EXPECT_NEAR(c.supply.getDrawnFlow(c.state), flows, 1e-15);
}

TEST(SupplyCircuit, BadParametersAreRefused) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    SupplyParameters p;
    p.nodeVolume_m3 = 0;
    EXPECT_THROW(HydraulicSupply(forces, p), std::invalid_argument);
    p.nodeVolume_m3 = 1e-3;
    p.pump.compensatorPressure_Pa = 10e6;
    p.relief = {true, 16e6, 0, 2e6};
    EXPECT_THROW(HydraulicSupply(forces, p), std::invalid_argument);
}

// The shipped excavator on one 16 L/min compensated pump (scenarios/mechanisms/excavator_pump_compensated.xml): its dig cycle
// asks for more than the pump gives for part of the time, so the pump delivers its maximum there
// and the node falls; over the run the node's oil balances, the volume the pump delivered less
// what the relief passed and the valves drew (trapezoids over timeseries.csv's rows) being what
// the node stored, V_s (Ps_end - Ps_start)/b, to 1e-5 of the pump's delivery (they agree to 7e-7).
TEST(SupplyCircuit, TheExcavatorOnOnePumpIsFlowLimitedAndItsNodeBalances) {
    namespace fs = std::filesystem;
    const fs::path d = hydrosim::testing::scratch("SupplyCircuit", "excavator");
    const auto r =
        hydrosim::testing::runHydrosim("run " + std::string(HYDROSIM_SOURCE_DIR) +
                                           "/scenarios/mechanisms/excavator_pump_compensated.xml --out " +
                                           (d / "out").string(),
                                       d);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream csv(d / "out" / "timeseries.csv");
    std::string line;
    std::getline(csv, line);
    std::vector<std::string> names;
    {
        std::stringstream header(line);
        for (std::string n; std::getline(header, n, ',');) names.push_back(n);
    }
    const auto column = [&](const std::string& n) {
        const auto at = std::find(names.begin(), names.end(), n);
        EXPECT_NE(at, names.end()) << "no column " << n;
        return std::size_t(at - names.begin());
    };
    const std::size_t t = column("t"), ps = column("circuit.Ps"), pump = column("circuit.Q_pump"),
                      relief = column("circuit.Q_relief"), valves = column("circuit.Q_valves");
    std::vector<std::vector<double>> rows;
    while (std::getline(csv, line)) {
        std::stringstream row(line);
        std::vector<double> v;
        for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
        rows.push_back(v);
    }
    ASSERT_GT(rows.size(), 1000u);
    const double Qmax = 16 * kLpm;
    double limited = 0, lowest = INFINITY, net = 0, delivered = 0;
    for (std::size_t k = 0; k < rows.size(); ++k) {
        limited += rows[k][pump] > 0.999 * Qmax;
        lowest = std::min(lowest, rows[k][ps]);
        if (k == 0) continue;
        const std::vector<double>&a = rows[k - 1], &b = rows[k];
        const double dt = b[t] - a[t];
        net += dt * 0.5 * ((a[pump] - a[relief] - a[valves]) + (b[pump] - b[relief] - b[valves]));
        delivered += dt * 0.5 * (a[pump] + b[pump]);
    }
    limited /= double(rows.size());
    EXPECT_GT(limited, 0.1);
    EXPECT_LT(limited, 0.5);
    EXPECT_LT(lowest, 14e6);
    const double stored = 0.5e-3 / 2e8 * (rows.back()[ps] - rows.front()[ps]);
    EXPECT_NEAR(net, stored, 1e-5 * delivered);
}

TEST(SupplyCircuit, ACircuitThatFeedsNoActuatorOfTheScenarioIsRefused) {
    namespace fs = std::filesystem;
    const fs::path d = hydrosim::testing::scratch("SupplyCircuit", "feeds");
    const auto r = hydrosim::testing::runHydrosim("run " + std::string(HYDROSIM_SOURCE_DIR) +
                                                      "/scenarios/mechanisms/excavator_pump.xml --out " +
                                                      (d / "out").string() + " --set \"circuit.feeds=boom arm\"",
                                                  d);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--set circuit.feeds=boom arm: expected the names of the scenario's actuators 'boom', "
                         "'stick', 'bucket', got 'boom arm'"),
              std::string::npos)
        << r.err;
}
