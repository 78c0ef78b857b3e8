// SPDX-License-Identifier: Apache-2.0
// The digital loop: zero-order hold at the sample instants, the PI law, the sensor, the
// reference's derivatives, the tracking indexes.
#include <hydrosim/control/PIController.h>
#include <hydrosim/control/Sensor.h>
#include <hydrosim/model/AtanSineTrajectory.h>
#include <hydrosim/run/Metrics.h>
#include <hydrosim/run/BenchMechanism.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Simulation.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace hydrosim;

namespace {

struct Collect : SampleSink {
    std::vector<SampleRecord> samples;
    bool record(const SampleRecord& r, const Controller&) override {
        samples.push_back(r);
        return true;
    }
};

// Records the held command at instants that are not sample instants.
class CommandProbe : public SimTK::PeriodicEventReporter {
public:
    CommandProbe(const SimTK::MultibodySystem& sys, const HydraulicActuator& a, double dt,
                 std::vector<std::pair<double, double>>& out)
        : SimTK::PeriodicEventReporter(dt), sys_(sys), a_(a), out_(out) {}
    void handleEvent(const SimTK::State& s) const override { out_.emplace_back(s.getTime(), a_.getCommand(s)); }

private:
    const SimTK::MultibodySystem& sys_;
    const HydraulicActuator& a_;
    std::vector<std::pair<double, double>>& out_;
};

ScenarioSpec shortPI(double duration) {
    ScenarioSpec s;
    s.name = "test";
    s.simulation.duration_s = duration;
    s.simulation.accuracy = 1e-6;
    return s;
}

} // namespace

TEST(DigitalLoop, CommandChangesOnlyAtSampleInstantsAndHoldsTheControllersValue) {
    ScenarioSpec spec = shortPI(0.05);
    const double Ts = spec.controller.samplePeriod_s;
    const auto sinkPtr = std::make_shared<Collect>();
    Collect& sink = *sinkPtr;
    MechanismSystem sc(benchAsMechanism(spec), {sinkPtr});
    // The probe period Ts/7 puts 6 probes strictly inside every sample interval.
    std::vector<std::pair<double, double>> probes;
    SimTK::MultibodySystem& sys = sc.system();
    // Adding a reporter needs a fresh topology; rebuild it after adding.
    sys.addEventReporter(new CommandProbe(sys, sc.actuator(0), Ts / 7, probes));
    sys.realizeTopology();
    SimTK::State s = sc.makeInitialState();
    SimTK::RungeKuttaMersonIntegrator integ(sys);
    integ.setAccuracy(1e-6);
    SimTK::TimeStepper ts(sys, integ);
    ts.initialize(s);
    ts.stepTo(spec.simulation.duration_s);

    ASSERT_GT(sink.samples.size(), 90u);
    int changes = 0;
    for (std::size_t i = 1; i < probes.size(); ++i) {
        const double t0 = probes[i - 1].first, t1 = probes[i].first;
        if (probes[i].second != probes[i - 1].second) {
            ++changes;
            // A sample instant n*Ts must lie in (t0, t1].
            const double n = std::floor(t1 / Ts + 1e-9);
            EXPECT_GT(n * Ts, t0 - 1e-12) << "command changed between " << t0 << " and " << t1 << " s";
        }
    }
    EXPECT_GT(changes, 50) << "the PI command should change at most samples of a moving reference";
    // Every probe strictly inside (t_k, t_k + Ts) sees the command computed at t_k.
    for (const auto& [t, u] : probes) {
        const double k = std::floor(t / Ts + 1e-9);
        if (std::abs(t - k * Ts) < 1e-9) continue; // at an instant the probe may run before the handler
        ASSERT_LT(std::size_t(k), sink.samples.size());
        EXPECT_DOUBLE_EQ(u, sink.samples[std::size_t(k)].command_V) << "at t = " << t;
    }
}

TEST(DigitalLoop, PICommandIsKpEPlusKiSumOfETs) {
    ScenarioSpec spec = shortPI(0.2);
    spec.controller.composition.law = PIGains{1500.0, 500.0};
    const auto sinkPtr = std::make_shared<Collect>();
    Collect& sink = *sinkPtr;
    MechanismSystem sc(benchAsMechanism(spec), {sinkPtr});
    SimTK::State s = sc.makeInitialState();
    SimTK::RungeKuttaMersonIntegrator integ(sc.system());
    SimTK::TimeStepper ts(sc.system(), integ);
    ts.initialize(s);
    ts.stepTo(spec.simulation.duration_s);
    double sum = 0;
    for (const SampleRecord& r : sink.samples) {
        const double e = r.ref.x_m - r.yMeasured_m;
        sum += e * spec.controller.samplePeriod_s;
        EXPECT_NEAR(r.commandRaw_V, 1500.0 * e + 500.0 * sum, 1e-12) << "t = " << r.t_s;
    }
    // Samples are at n*Ts from t = 0.
    for (std::size_t i = 0; i < sink.samples.size(); ++i)
        EXPECT_NEAR(sink.samples[i].t_s, double(i) * spec.controller.samplePeriod_s, 1e-12);
}

TEST(Sensor, QuantisesToTheStep) {
    Sensor q({1e-6, 0.0, 0}, 1);
    EXPECT_DOUBLE_EQ(q.sample(2.4e-6), 2e-6);
    EXPECT_DOUBLE_EQ(q.sample(2.6e-6), 3e-6);
    EXPECT_DOUBLE_EQ(q.sample(-2.6e-6), -3e-6);
}

TEST(Sensor, DelaysByWholeSamples) {
    Sensor d({0.0, 0.0, 2}, 1);
    EXPECT_DOUBLE_EQ(d.sample(1.0), 1.0); // the pipeline starts full of the first reading
    EXPECT_DOUBLE_EQ(d.sample(2.0), 1.0);
    EXPECT_DOUBLE_EQ(d.sample(3.0), 1.0);
    EXPECT_DOUBLE_EQ(d.sample(4.0), 2.0);
    EXPECT_DOUBLE_EQ(d.sample(5.0), 3.0);
}

TEST(Sensor, NoiseHasItsStandardDeviationAndRepeatsWithTheSeed) {
    Sensor a({0.0, 1e-6, 0}, 42), b({0.0, 1e-6, 0}, 42), c({0.0, 1e-6, 0}, 43);
    const int n = 20000;
    double sum = 0, sum2 = 0;
    bool allSame = true, anyDifferent = false;
    for (int i = 0; i < n; ++i) {
        const double x = a.sample(0.0), y = b.sample(0.0), z = c.sample(0.0);
        allSame = allSame && x == y;
        anyDifferent = anyDifferent || x != z;
        sum += x;
        sum2 += x * x;
    }
    EXPECT_TRUE(allSame);
    EXPECT_TRUE(anyDifferent);
    // Standard error of the sample standard deviation is sigma/sqrt(2n) = 0.5 %; allow 3 %.
    EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 1e-6, 3e-8);
    a.reset();
    Sensor fresh({0.0, 1e-6, 0}, 42);
    EXPECT_EQ(a.sample(0.0), fresh.sample(0.0));
}

TEST(Reference, DerivativesMatchCentralDifferences) {
    const AtanSineTrajectory f(0.01, 3.14, 1.0);
    const double h = 1e-4;
    for (double t : {0.0, 0.37, 1.2, 7.77, 49.9}) {
        const ReferenceSample r = f.sample(t), p = f.sample(t + h), m = f.sample(t - h);
        // Central differences err by f''' h^2/6 ~ 1e-9 relative to the derivative scale here.
        EXPECT_NEAR(r.v_m_per_s, (p.x_m - m.x_m) / (2 * h), 1e-8);
        EXPECT_NEAR(r.a_m_per_s2, (p.v_m_per_s - m.v_m_per_s) / (2 * h), 1e-6);
        EXPECT_NEAR(r.j_m_per_s3, (p.a_m_per_s2 - m.a_m_per_s2) / (2 * h), 1e-5);
    }
    // Closed form after the ramp has died out: x1d = A atan(sin wt)/(pi/4), peak velocity A w/(pi/4).
    const double t = 40.0 * 2.0 * M_PI / 3.14; // sin = 0, rising
    EXPECT_NEAR(f.sample(t).v_m_per_s, 0.01 * 3.14 / (M_PI / 4) * (1 - std::exp(-t)), 1e-12);
    EXPECT_NEAR(f.calcValue(SimTK::Vector(1, 0.9)),
                0.01 * std::atan(std::sin(3.14 * 0.9)) * (1 - std::exp(-0.9)) / (M_PI / 4), 1e-15);
}

TEST(Metrics, IndexesOfASineOverOnePeriod) {
    // e = a sin(w t): Me = a, mu = 2a/pi, sigma = a sqrt(1/2 - 4/pi^2).
    const double a = 1e-4, w = 3.0, T = 2 * M_PI / w, dt = T / 20000;
    std::vector<ErrorSample> s;
    for (int i = 0; i <= 60000; ++i)
        s.push_back({i * dt, a * std::sin(w * i * dt), 0.5 * std::sin(w * i * dt), i % 4 == 0});
    const TrackingIndexes m = computeIndexes(s, T);
    EXPECT_NEAR(m.Me_m, a, 1e-12);
    EXPECT_NEAR(m.mu_m, 2 * a / M_PI, 1e-9 * a / 1e-4);
    EXPECT_NEAR(m.sigma_m, a * std::sqrt(0.5 - 4 / (M_PI * M_PI)), 1e-8);
    EXPECT_NEAR(m.uMax_V, 0.5, 1e-9);
    EXPECT_NEAR(m.saturatedFraction, 0.25, 1e-3);
    EXPECT_NEAR(m.windowEnd_s - m.windowStart_s, T, dt);
}
