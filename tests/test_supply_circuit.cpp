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
#include <hydrosim/physics/ServoValve.h>
#include <hydrosim/physics/SupplyNode.h>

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
        ActuatorParameters a;
        a.friction = FrictionModel::None;
        a.internalLeakage_m3_per_s_Pa = 0;
        a.valve.order = 0;
        addCylinder(a);
    }
    void addCylinder(const ActuatorParameters& a) {
        rods.emplace_back(matter.Ground(), SimTK::Transform(),
                          SimTK::Body::Rigid(SimTK::MassProperties(10, SimTK::Vec3(0), SimTK::Inertia(1))),
                          SimTK::Transform());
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

// The energy balance at one instant (physics/CircuitEnergy.h), at a state far from any rest: a
// load-sensing pump on a node with air and an accumulator, its relief open, feeding a single-rod
// C50/30 with both leakages extending (xv = 0.3) and a bench cylinder retracting (xv = -0.6)
// whose rod side, which its valve feeds, stands above the node, so that its check valve holds. The pump's power is the sum of
// the others to rounding, each loss is >= 0, the rods' powers are (p~1 A1 - p~2 A2) s' as this
// test computes them, and the load signal is the highest fed chamber's pressure.
TEST(SupplyCircuit, ThePumpsPowerIsWhereItGoesAtAnyState) {
    SupplyParameters p;
    p.nodeVolume_m3 = 0.5e-3;
    p.airFraction = 0.01;
    p.pump.kind = PumpParameters::Kind::LoadSensing;
    p.pump.maxFlow_m3_per_s = 20 * kLpm;
    p.pump.compensatorPressure_Pa = 25e6;
    p.pump.margin_Pa = 2e6;
    p.relief = {true, 11e6, 20 * kLpm, 1e6};
    p.accumulator = {true, 5e6, 0.5e-3, 1.3};
    Circuit c(p);
    ActuatorParameters a; // C50/30 (docs/design/mechanisms.md)
    a.cylinder = CylinderType::SingleRod;
    a.capArea_m2 = M_PI / 4 * 0.05 * 0.05;
    a.annulusArea_m2 = a.capArea_m2 - M_PI / 4 * 0.03 * 0.03;
    a.capDeadVolume_m3 = a.rodDeadVolume_m3 = 5e-5;
    a.stroke_m = 0.2;
    a.externalLeakage_m3_per_s_Pa = 1e-13;
    a.valve.order = 0;
    c.addCylinder(a);
    ActuatorParameters b;
    b.valve.order = 0;
    c.addCylinder(b);
    c.start(11.5e6);
    c.cylinders[0]->setChamberPressures(c.state, 9e6, 3e6);
    c.cylinders[1]->setChamberPressures(c.state, 4e6, 13e6);
    c.cylinders[0]->setCommand(c.state, 3);
    c.cylinders[1]->setCommand(c.state, -6);
    c.rods[0].setOneU(c.state, 0, 0.05);
    c.rods[1].setOneU(c.state, 0, -0.02);
    c.rods[1].setOneQ(c.state, 0, 0.03);
    c.system.realize(c.state, SimTK::Stage::Dynamics);
    const CircuitPowers w = c.supply.getPowers(c.state);
    ASSERT_EQ(w.actuators.size(), 2u);
    EXPECT_GT(w.relief_W, 0);
    EXPECT_GT(w.accumulatorStorage_W * w.nodeStorage_W, 0) << "the node and the gas charge together";
    double sum = w.relief_W + w.nodeStorage_W + w.accumulatorStorage_W, scale = std::abs(w.pump_W);
    const double areas[2][2] = {{a.area1_m2(), a.area2_m2()}, {b.area1_m2(), b.area2_m2()}};
    for (std::size_t i = 0; i < 2; ++i) {
        const ActuatorPowers& x = w.actuators[i];
        const ActuatorReadout r = c.cylinders[i]->getReadout(c.state);
        EXPECT_GE(x.valveLoss_W, 0) << i;
        EXPECT_GT(x.leakageLoss_W, 0) << i;
        EXPECT_NEAR(x.rod_W, (r.P1_Pa * areas[i][0] - r.P2_Pa * areas[i][1]) * r.strokeRate_m_per_s,
                    1e-12 * std::abs(x.rod_W))
            << i;
        for (double v : {x.valveLoss_W, x.leakageLoss_W, x.rod_W, x.chamberStorage_W}) {
            sum += v;
            scale = std::max(scale, std::abs(v));
        }
    }
    EXPECT_NEAR(w.pump_W, sum, 1e-12 * scale);
    EXPECT_EQ(c.cylinders[1]->getReadout(c.state).supplyFlow_m3_per_s, 0) << "its P2 is above the node";
    EXPECT_GT(c.cylinders[0]->getReadout(c.state).supplyFlow_m3_per_s, 0);
    EXPECT_EQ(c.cylinders[1]->getReadout(c.state).fedPressure_Pa, 13e6) << "the load signal";
    EXPECT_NEAR(c.supply.getPumpFlow(c.state), 20 * kLpm, 1e-15) << "13 MPa + 2 MPa of margin is far above the node";
}

// A check valve holds what the node cannot: a bench cylinder whose cap side is at 13 MPa, opened
// towards it from a node at 10 MPa, draws nothing and its P1 does not fall; the same valve
// without a supply of its own circuit (its own ideal 10 MPa source) would pass oil back.
TEST(SupplyCircuit, AFedValvesCheckValveHoldsTheLoadAboveTheNode) {
    SupplyParameters p;
    p.nodeVolume_m3 = 1e-3;
    p.pump.kind = PumpParameters::Kind::Fixed;
    Circuit c(p);
    c.addCylinder();
    c.start(10e6);
    c.cylinders[0]->setChamberPressures(c.state, 13e6, 3e6);
    c.cylinders[0]->setCommand(c.state, 5);
    c.system.realize(c.state, SimTK::Stage::Velocity);
    const ActuatorReadout r = c.cylinders[0]->getReadout(c.state);
    EXPECT_EQ(r.Q1_m3_per_s, 0);
    EXPECT_GT(r.Q2_m3_per_s, 0) << "the rod side still drains to tank";
    const ServoValve valve{ValveParameters()};
    EXPECT_LT(valve.chamberFlows(0.5, 13e6, 3e6, 10e6, 0).Q1_m3_per_s, 0) << "without the check valve";
}

// A load-sensing pump (physics/SupplyNode.h): with every valve centred it stands by at its margin
// above the tank, within its band; it holds the node at the load signal plus the margin; its
// cut-off is the highest it holds; below the signal plus the margin less the band it gives all it has.
TEST(SupplyCircuit, ALoadSensingPumpHoldsItsMarginAboveTheHighestLoad) {
    SupplyParameters p;
    p.pump.kind = PumpParameters::Kind::LoadSensing;
    p.pump.maxFlow_m3_per_s = 20 * kLpm;
    p.pump.compensatorPressure_Pa = 16e6;
    p.pump.compensatorBand_Pa = 5e5;
    p.pump.margin_Pa = 3e6;
    const SupplyNode node(p);
    EXPECT_NEAR(node.steadyPressure_Pa(0), 3e6, 5e5);
    EXPECT_NEAR(node.steadyPressure_Pa(8e6), 11e6, 5e5);
    EXPECT_NEAR(node.steadyPressure_Pa(INFINITY), 16e6, 5e5);
    EXPECT_EQ(node.pumpFlow_m3_per_s(8e6 + 3e6 - 1.06 * 5e5, 8e6), 20 * kLpm);
    EXPECT_EQ(node.pumpFlow_m3_per_s(8e6 + 3e6 + 0.06 * 5e5, 8e6), 0);
    EXPECT_NEAR(node.pumpFlow_m3_per_s(15.8e6, 14e6), 0.4 * 20 * kLpm, 1e-15) << "the cut-off's, not 14 + 3 MPa's";
}

// The node's and the accumulator's stored energies as functions of Ps (physics/SupplyNode.h)
// against this test's own Simpson quadrature of p~ dV from the tank up, dV = (V_s/b(p) + C_acc(p)) dp
// with b(p) of docs/design/circuits.md and C_acc = V0 p0^(1/n)/(n p^(1+1/n)), for the adiabatic and
// the isothermal gas, with and without air in the node; and, without air, the closed form
// V_s Ps^2/(2 bl).
TEST(SupplyCircuit, TheStoredEnergyIsTheIntegralOfPressureOverTheVolumeTaken) {
    for (double n : {1.4, 1.0})
        for (double air : {0.0, 0.02}) {
            SupplyParameters p;
            p.nodeVolume_m3 = 0.5e-3;
            p.airFraction = air;
            p.accumulator = {true, 4e6, 1e-3, n};
            const SupplyNode node(p);
            const double Ps = 14e6, bl = p.bulkModulus_Pa, a = air / (1 - air);
            const auto dVdp = [&](double P) {
                const double pa = P + kAtmosphere_Pa;
                const double X = a * std::pow(kAtmosphere_Pa / pa, 1 / 1.4);
                const double b = air > 0 ? bl * (1 + X) / (1 + X * bl / (1.4 * pa)) : bl;
                const double C = pa > 4e6 ? 1e-3 * std::pow(4e6, 1 / n) / (n * std::pow(pa, 1 + 1 / n)) : 0;
                return std::pair<double, double>{p.nodeVolume_m3 / b, C};
            };
            double node_J = 0, gas_J = 0;
            const int N = 20000;
            const double h = Ps / N;
            for (int k = 0; k <= N; ++k) {
                const double P = k * h, wgt = (k == 0 || k == N) ? 1 : (k % 2 ? 4 : 2);
                const auto [v, c] = dVdp(P);
                node_J += wgt * P * v * h / 3;
                gas_J += wgt * P * c * h / 3;
            }
            EXPECT_NEAR(node.nodeStoredEnergy_J(Ps), node_J, 1e-6 * node_J) << "n " << n << " air " << air;
            // The gas's integrand has a kink at the precharge: Simpson's rule is first order there.
            EXPECT_NEAR(node.accumulatorStoredEnergy_J(Ps), gas_J, 1e-4 * gas_J) << "n " << n << " air " << air;
            if (air == 0) EXPECT_NEAR(node.nodeStoredEnergy_J(Ps), 0.5e-3 * Ps * Ps / (2 * bl), 1e-12);
        }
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
    const auto r = hydrosim::testing::runHydrosim("run " + std::string(HYDROSIM_SOURCE_DIR) +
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
