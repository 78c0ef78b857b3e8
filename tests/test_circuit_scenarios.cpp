// SPDX-License-Identifier: Apache-2.0
// The shipped circuit scenarios (scenarios/mechanisms/*.xml with a <circuit>; docs/design/circuits.md
// "Checks"), against what this test computes from their states and the equations alone:
//   - the energy balance of summary.json closes on every one: the pump's work is the rods' work,
//     the valves', the relief's and the leakage's losses and the change of stored energy, to 0.1 %;
//   - on excavator_pump.xml, while the pump gives all it has, its flow goes where the valves'
//     openings send it: each valve passes kq |xv| sqrt(Ps - P_fed) (the orifice equation, kq from
//     the valve's rating), the three add up to the pump's flow, and each cylinder moves as what its
//     valve passes, less its leakage and its oil's compression, fills its chamber.
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/report/MechanismFrameRecorder.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>

#include "CliHarness.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace hydrosim;

namespace {

namespace fs = std::filesystem;
const fs::path kMechanisms = HYDROSIM_SOURCE_DIR "/scenarios/mechanisms";

std::vector<fs::path> circuitScenarios() {
    std::vector<fs::path> out;
    for (const fs::directory_entry& e : fs::directory_iterator(kMechanisms)) {
        if (e.path().extension() != ".xml") continue;
        std::ifstream in(e.path());
        std::stringstream text;
        text << in.rdbuf();
        if (text.str().find("<circuit") != std::string::npos) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// Each row's state as the test needs it: per actuator its readout, and the pump's flow.
class Rows : public RunObserver {
public:
    void begin(const MechanismSystem&, const std::vector<std::string>&, double, double) override {}
    bool row(const MechanismSystem& m, const SimTK::State& s, const double*) override {
        m.system().realize(s, SimTK::Stage::Velocity);
        Row r;
        r.t_s = s.getTime();
        for (std::size_t i = 0; i < m.actuatorCount(); ++i) r.actuators.push_back(m.actuator(i).getReadout(s));
        r.pumpFlow_m3_per_s = m.supply().getPumpFlow(s);
        rows.push_back(r);
        return true;
    }
    struct Row {
        double t_s = 0, pumpFlow_m3_per_s = 0;
        std::vector<ActuatorReadout> actuators;
    };
    std::vector<Row> rows;
};

} // namespace

// Every shipped circuit: the balance's residual below 0.1 % of the pump's work (they are at most
// 3e-5 of it), each loss >= 0, and summary.json's totals the sums of its per-actuator entries.
// boom_relief's relief passes a quarter of the pump's work (the rod in its end stops); the
// excavator's pumps never reach their reliefs.
TEST(CircuitScenarios, EveryShippedCircuitsEnergyBalanceCloses) {
    const std::vector<fs::path> files = circuitScenarios();
    ASSERT_GE(files.size(), 3u);
    for (const fs::path& f : files) {
        SCOPED_TRACE(f.filename().string());
        const MechanismRunResult r = runMechanism(loadMechanismScenario(f.string()));
        ASSERT_TRUE(r.energy);
        const nlohmann::ordered_json e = summaryJson(r)["energy"];
        const double pump = e["pump_work_J"].get<double>();
        EXPECT_GT(pump, 1e3);
        EXPECT_LT(std::abs(e["residual_J"].get<double>()), 1e-3 * pump);
        double rods = 0, valves = 0, leakage = 0, chambers = 0;
        for (const auto& [name, a] : e["actuators"].items()) {
            EXPECT_GE(a["valve_loss_J"].get<double>(), 0) << name;
            EXPECT_GE(a["leakage_loss_J"].get<double>(), 0) << name;
            rods += a["rod_work_J"].get<double>();
            valves += a["valve_loss_J"].get<double>();
            leakage += a["leakage_loss_J"].get<double>();
            chambers += a["stored_change_J"].get<double>();
        }
        EXPECT_DOUBLE_EQ(e["rod_work_J"].get<double>(), rods);
        EXPECT_DOUBLE_EQ(e["valve_loss_J"].get<double>(), valves);
        EXPECT_DOUBLE_EQ(e["leakage_loss_J"].get<double>(), leakage);
        EXPECT_NEAR(e["stored_change_J"].get<double>(),
                    chambers + e["node_stored_change_J"].get<double>() + e["accumulator_stored_change_J"].get<double>(),
                    1e-9 * pump);
        const double relief = e["relief_loss_J"].get<double>();
        if (f.filename() == "boom_relief.xml") EXPECT_GT(relief, 0.2 * pump);
        else EXPECT_EQ(relief, 0);
    }
}

// excavator_pump.xml while its pump is flow-limited (delivering 99.9 % of its 20 L/min or more;
// 6 % of the run), step by step between output rows where both are flow-limited and a valve keeps
// its spool's sign: the orifice flows this test computes add up to the pump's flow less what the
// node's oil takes in compression, V_s/b dPs; and for each cylinder the oil its valve passed into
// the chamber it feeds, less the piston's leakage, is the chamber's swept volume A ds plus its
// oil's compression (V/b) dP; each to 1e-3 (they agree to 2e-5: trapezoids over 1 ms rows).
TEST(CircuitScenarios, OnAFlowLimitedPumpEachCylinderMovesAsItsValvesShareOfTheFlow) {
    const MechanismSpec spec = loadMechanismScenario((kMechanisms / "excavator_pump.xml").string());
    ASSERT_TRUE(spec.circuit);
    Rows rows;
    runMechanism(spec, {}, {&rows});
    const double Qmax = spec.circuit->supply.pump.maxFlow_m3_per_s, Vs = spec.circuit->supply.nodeVolume_m3;
    const std::size_t n = spec.actuators.size();
    ASSERT_EQ(n, 3u);
    // The valve's flow from the supply into the chamber it opens: the orifice equation, xv at 1 at
    // the rated input passing the rated flow at the rated drop, half of it across each land.
    const auto orifice = [&](std::size_t i, const ActuatorReadout& r) {
        const ValveParameters& v = spec.actuators[i].plant.actuator.valve;
        const double kq = v.ratedFlow_m3_per_s / std::sqrt(0.5 * v.ratedDrop_Pa);
        const double fed = r.spool > 0 ? r.P1_Pa : r.P2_Pa, drop = r.supplyPressure_Pa - fed;
        return drop > 0 ? kq * std::abs(r.spool) * std::sqrt(drop) : 0.0;
    };
    double pumped = 0, drawn = 0, steps = 0;
    std::vector<double> passed(n, 0), filled(n, 0), moved(n, 0);
    for (std::size_t k = 0; k + 1 < rows.rows.size(); ++k) {
        const Rows::Row &a = rows.rows[k], &b = rows.rows[k + 1];
        if (a.pumpFlow_m3_per_s < 0.999 * Qmax || b.pumpFlow_m3_per_s < 0.999 * Qmax) continue;
        const double dt = b.t_s - a.t_s;
        steps += 1;
        const double be = spec.circuit->supply.bulkModulus_Pa;
        pumped += Qmax * dt - Vs / be * (b.actuators[0].supplyPressure_Pa - a.actuators[0].supplyPressure_Pa);
        for (std::size_t i = 0; i < n; ++i) {
            const ActuatorReadout &x = a.actuators[i], &y = b.actuators[i];
            drawn += 0.5 * dt * (orifice(i, x) + orifice(i, y));
            if (x.spool * y.spool <= 0) continue;
            const ActuatorParameters& p = spec.actuators[i].plant.actuator;
            const double Ci = p.internalLeakage_m3_per_s_Pa, ds = y.stroke_m - x.stroke_m;
            const auto leak = [&](const ActuatorReadout& r) { return Ci * (r.P1_Pa - r.P2_Pa); };
            const double sMid = 0.5 * (x.stroke_m + y.stroke_m);
            double in, swept, compressed;
            if (x.spool > 0) {
                in = 0.5 * dt * (orifice(i, x) - leak(x) + orifice(i, y) - leak(y));
                swept = p.area1_m2() * ds;
                compressed = (p.chamber1MidVolume_m3() + p.area1_m2() * sMid) / p.bulkModulus_Pa * (y.P1_Pa - x.P1_Pa);
            } else {
                in = 0.5 * dt * (orifice(i, x) + leak(x) + orifice(i, y) + leak(y));
                swept = -p.area2_m2() * ds;
                compressed = (p.chamber2MidVolume_m3() - p.area2_m2() * sMid) / p.bulkModulus_Pa * (y.P2_Pa - x.P2_Pa);
            }
            passed[i] += in;
            filled[i] += swept + compressed;
            moved[i] += std::abs(swept);
        }
    }
    ASSERT_GT(steps, 200) << "the pump hardly limits the flow";
    EXPECT_NEAR(drawn, pumped, 1e-3 * pumped);
    for (std::size_t i = 0; i < n; ++i) {
        SCOPED_TRACE(spec.actuators[i].name);
        EXPECT_GT(moved[i], 0.05 * pumped) << "this cylinder hardly moves while the pump is limited";
        EXPECT_NEAR(passed[i], filled[i], 1e-3 * std::abs(passed[i]));
    }
}

// boom_relief.xml's stroke reference leaves the stroke on purpose; without into_end_stop the
// loader refuses it, saying where and how far; without the 0.5 % of air its plant carries, the
// rod's rebound from the end stop takes the drained chamber below vacuum (exit 3), as the file says.
TEST(CircuitScenarios, TheReliefScenarioDrivesIntoItsEndStopOnlyWhenItSaysSo) {
    const fs::path d = hydrosim::testing::scratch("CircuitScenarios", "relief");
    const std::string run = "run " + (kMechanisms / "boom_relief.xml").string() + " --out " + (d / "out").string();
    const auto refused = hydrosim::testing::runHydrosim(run + " --set reference.stroke[boom].into_end_stop=false", d);
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_NE(refused.err.find("boom_relief.xml:46: <stroke>: expected a stroke reference within the stroke +-100 mm "
                               "of actuator 'boom', got s = "),
              std::string::npos)
        << refused.err;
    const auto dry = hydrosim::testing::runHydrosim(run + " --set actuator[boom].plant.fluid.air_fraction=0", d);
    EXPECT_EQ(dry.exitCode, 3);
    EXPECT_NE(dry.err.find("actuator 'boom': P2 = "), std::string::npos) << dry.err;
    EXPECT_FALSE(fs::exists(d / "out" / "summary.json"));
}
