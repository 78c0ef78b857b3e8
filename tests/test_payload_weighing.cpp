// SPDX-License-Identifier: Apache-2.0
// The payload weighed from the pressure transducers (control/estimators/PayloadWeigher) and what
// the controllers do with it, against numbers computed without the weigher's code:
//   - rows made from a known payload, friction and inertia give that payload back: at rest from
//     one sample, moving from the rows alone, and pooled past one actuator's biased rows;
//   - the payload's share of an actuator's inertia against the boom's pivot inertia (parallel
//     axes) and against the effective masses of an excavator whose bucket carries the mass;
//   - the shipped excavator weighs 20 kg in its bucket and tracks with it, where the same file
//     with the weighing frozen cavitates its stick; its bucket's design mass is the geometric mean
//     of its effective masses with and without the payload.
#include <hydrosim/control/estimators/PayloadWeigher.h>
#include <hydrosim/mechanism/MechanismLoader.h>
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/report/RunSummary.h>
#include <hydrosim/run/ActuatorJacobian.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/run/MechanismLoadModel.h>
#include <hydrosim/run/MechanismSimulation.h>
#include <hydrosim/run/MechanismSystem.h>
#include <hydrosim/run/Simulation.h>
#include <hydrosim/input/InputError.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

constexpr double kTs = 5e-4, kDeg = M_PI / 180.0, g = 9.81;
const std::string kMechanisms = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/";

// One actuator's rows: y = m_p gamma + c tanh(v/v_s) + b v + m a (+ bias), with gamma and the
// reference moving as on an arm.
struct SyntheticActuator {
    double gamma0_N_per_kg, coulomb_N, viscous_Ns_per_m, mass_kg, bias_N_per_m2_s2 = 0;
    double amplitude_m = 0.02, omega_rad_per_s = 1.57;
    LoadSample load(double t) const {
        LoadSample l;
        l.force_N = 1000; // p(q): what the weigher takes off the force, whatever it is
        l.payloadRegressor_N_per_kg = gamma0_N_per_kg * (1 + 0.2 * std::sin(omega_rad_per_s * t));
        return l;
    }
    ReferenceSample ref(double t) const {
        ReferenceSample r;
        r.v_m_per_s = amplitude_m * omega_rad_per_s * std::cos(omega_rad_per_s * t);
        r.a_m_per_s2 = -amplitude_m * omega_rad_per_s * omega_rad_per_s * std::sin(omega_rad_per_s * t);
        return r;
    }
    double force(double t, double payload_kg, double vs) const {
        const ReferenceSample r = ref(t);
        return load(t).force_N + payload_kg * load(t).payloadRegressor_N_per_kg +
               coulomb_N * std::tanh(r.v_m_per_s / vs) + viscous_Ns_per_m * r.v_m_per_s + mass_kg * r.a_m_per_s2 +
               bias_N_per_m2_s2 * r.v_m_per_s * r.v_m_per_s * 1e4;
    }
};

// The weigher over `seconds` of the actuators' rows; the first sample is at rest (F = p + m_p gamma).
double weigh(const std::vector<SyntheticActuator>& acts, double payload_kg, const PayloadWeigherParameters& p,
             double seconds) {
    PayloadWeigher w(p, int(acts.size()), kTs);
    std::vector<double> F(acts.size());
    std::vector<LoadSample> L(acts.size());
    std::vector<ReferenceSample> R(acts.size());
    for (long k = 0; k * kTs <= seconds + 1e-12; ++k) {
        const double t = k * kTs;
        for (std::size_t i = 0; i < acts.size(); ++i) {
            L[i] = acts[i].load(t);
            R[i] = k == 0 ? ReferenceSample{} : acts[i].ref(t);
            F[i] = k == 0 ? L[i].force_N + payload_kg * L[i].payloadRegressor_N_per_kg
                          : acts[i].force(t, payload_kg, p.frictionVelocity_m_per_s);
        }
        w.update(F, L, R);
    }
    return w.estimate_kg();
}

PayloadWeigherParameters bounds(double max_kg) {
    PayloadWeigherParameters p;
    p.max_kg = max_kg;
    p.resolution_kg = 0; // continuous, to see the least squares' own accuracy
    return p;
}

// The excavator's boom, stick and bucket, roughly as gamma and their friction and inertia are.
const std::vector<SyntheticActuator> kArm = {{31.6, 100, 4000, 431}, {-5.7, 120, 3000, 389}, {20.1, 80, 5000, 30}};

} // namespace

// At rest friction and inertia are zero: one sample's rows weigh the payload exactly.
TEST(PayloadWeigher, TheRestWeighingAloneIsExact) {
    EXPECT_NEAR(weigh(kArm, 13.73, bounds(25), 0.0), 13.73, 1e-9);
    EXPECT_NEAR(weigh(kArm, 0.0, bounds(25), 0.0), 0.0, 1e-9);
}

// In steps of the resolution: 13.73 kg reads 13.7; an arm without a payload reads 0 exactly
// (its rest weighing's rounding, 1e-12 kg here, is not reported); the reading moves only when
// the solution leaves it by more than a step.
TEST(PayloadWeigher, TheEstimateIsReportedInStepsOfTheResolution) {
    PayloadWeigherParameters p = bounds(25);
    p.resolution_kg = 0.1;
    EXPECT_NEAR(weigh(kArm, 13.73, p, 0.0), 13.7, 1e-12);
    EXPECT_EQ(weigh(kArm, 1e-12, p, 0.0), 0.0);
    p.restWeight_s = 0;
    EXPECT_NEAR(weigh(kArm, 9.0, p, 6.0), 9.0, 1e-12) << "moving rows, on a step";
    p.resolution_kg = 0.5;
    EXPECT_NEAR(weigh(kArm, 9.3, p, 6.0), 9.5, 1e-12) << "the nearest step";
}

// Without the rest weighing, the moving rows find the payload under each actuator's unknown
// Coulomb and viscous friction and inertia (the nuisance columns take them exactly).
TEST(PayloadWeigher, MovingRowsFindThePayloadUnderFrictionAndInertia) {
    PayloadWeigherParameters p = bounds(25);
    p.restWeight_s = 0;
    for (double m : {4.0, 17.5}) EXPECT_NEAR(weigh(kArm, m, p, 6.0), m, 1e-6) << m << " kg";
    p.forgetTime_s = 0; // every row kept
    EXPECT_NEAR(weigh(kArm, 9.0, p, 6.0), 9.0, 1e-6);
}

// A force the nuisance columns cannot take (a v^2 term, like the linkage's coupling) on the
// actuator with the smallest gamma: weighed alone it is far off; pooled, the others' information
// outweighs it.
TEST(PayloadWeigher, PoolingOutweighsABiasedActuator) {
    PayloadWeigherParameters p = bounds(100);
    p.restWeight_s = 0;
    SyntheticActuator stick = kArm[1];
    stick.bias_N_per_m2_s2 = 2; // 20 N at the reference's peak speed, 31 mm/s
    const double alone = weigh({stick}, 10.0, p, 6.0);
    const double pooled = weigh({kArm[0], stick, kArm[2]}, 10.0, p, 6.0);
    EXPECT_GT(std::abs(alone - 10.0), 1.0) << "the biased actuator alone: " << alone;
    EXPECT_LT(std::abs(pooled - 10.0), 0.05 * std::abs(alone - 10.0)) << "pooled: " << pooled << ", alone " << alone;
}

TEST(PayloadWeigher, FrozenHoldsItsInitialValueAndTheBoundsHold) {
    PayloadWeigherParameters p = bounds(25);
    p.initial_kg = 3;
    p.frozen = true;
    EXPECT_EQ(weigh(kArm, 13.7, p, 1.0), 3.0);
    EXPECT_EQ(weigh(kArm, 40.0, bounds(25), 0.0), 25.0) << "clamped at max";
    PayloadWeigherParameters low = bounds(25);
    low.min_kg = low.initial_kg = 2;
    EXPECT_EQ(weigh(kArm, 0.0, low, 0.0), 2.0) << "clamped at min";
    PayloadWeigherParameters bad = bounds(25);
    bad.initial_kg = 30;
    EXPECT_THROW(PayloadWeigher(bad, 3, kTs), std::invalid_argument);
    EXPECT_THROW(PayloadWeigher(bounds(25), 3, 0.0), std::invalid_argument);
}

// One revolute joint: the effective mass along any line is I_O / (dl/dq)^2, so the ratio is
// I_O / (I_O + m r^2) whatever the cylinder; I_O of the boom's URDF (40 kg, its centre 0.5 m out,
// I_zz 3.3333 kg m^2 about it) by the parallel axes, the payload 1 m out on its axis.
TEST(LoadModel, PayloadInertiaRatioIsTheBoomsPivotInertiaOverItsPlusThePayloads) {
    const std::vector<std::pair<Station, Station>> cyl = {
        {{"world", Vec3(0.15, -0.30, 0)}, {"boom", Vec3(0.50, -0.08, 0)}}};
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "boom.urdf");
    const KinematicMap map(urdf);
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), cyl, {map.length(cyl[0].first, cyl[0].second, {30 * kDeg})},
                             Station{"boom", Vec3(1.0, 0, 0)});
    model.reset(SimTK::Vector(1, 30 * kDeg));
    model.update({0.0}, 0.0);
    const double I_O = 3.3333 + 40 * 0.5 * 0.5;
    for (double m : {0.0, 5.0, 20.0})
        EXPECT_NEAR(model.payloadInertiaRatios(m)[0], I_O / (I_O + m * 1.0 * 1.0), 1e-12) << m << " kg";
}

// The excavator: the ratio against the effective masses of a model whose bucket link carries the
// point mass in its own mass properties (another path than M + m Jp^T Jp).
TEST(LoadModel, PayloadInertiaRatioIsThatOfTheExcavatorCarryingThePayload) {
    const std::vector<std::pair<Station, Station>> arm = {
        {{"world", Vec3(0.15, -0.30, 0)}, {"boom", Vec3(0.50, -0.08, 0)}},
        {{"boom", Vec3(0.45, 0.10, 0)}, {"stick", Vec3(-0.15, 0.10, 0)}},
        {{"stick", Vec3(0.15, 0.07, 0)}, {"bucket", Vec3(-0.06, 0.06, 0)}},
    };
    const std::vector<double> q = {30 * kDeg, -100 * kDeg, -60 * kDeg};
    const Station point{"bucket", Vec3(0.2, -0.05, 0)};
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "excavator.urdf");
    const KinematicMap map(urdf);
    std::vector<double> mids;
    for (const auto& [b, r] : arm) mids.push_back(map.length(b, r, q));
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), arm, mids, point);
    SimTK::Vector Q(3);
    for (int i = 0; i < 3; ++i) Q[i] = q[std::size_t(i)];
    model.reset(Q);
    model.update({0.0, 0.0, 0.0}, 0.0);
    const std::vector<double> bare = model.effectiveMasses_kg(Q);

    const double m = 20;
    UrdfMechanism loaded = loadUrdf(kMechanisms + "excavator.urdf");
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    loaded.addTo(matter);
    SimTK::MobilizedBody& bucket = loaded.updBody("bucket");
    const SimTK::MassProperties mp = bucket.getDefaultMassProperties();
    bucket.setDefaultMassProperties(SimTK::MassProperties(
        mp.getMass() + m, (mp.getMass() * mp.getMassCenter() + m * point.point) / (mp.getMass() + m),
        mp.calcInertia() + SimTK::Inertia::pointMassAt(point.point, m)));
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    s.updQ() = Q;
    system.realize(s, SimTK::Stage::Position);
    std::vector<ActuatorMount> mounts;
    for (const auto& [b, r] : arm)
        mounts.push_back({{loaded.body(b.link).getMobilizedBodyIndex(), b.point},
                          {loaded.body(r.link).getMobilizedBodyIndex(), r.point}});
    const std::vector<double> heavy = effectiveActuatorMasses(matter, s, mounts);

    model.reset(Q);
    model.update({0.0, 0.0, 0.0}, 0.0);
    const std::vector<double> ratio = model.payloadInertiaRatios(m);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(ratio[i], bare[i] / heavy[i], 1e-9) << "actuator " << i;
        EXPECT_LT(ratio[i], 1.0) << "actuator " << i;
    }
}

namespace {

std::vector<Override> kBucketPayload(double kg) {
    return {{"mechanism.payload.link", "bucket"},
            {"mechanism.payload.x", "0.2 m"},
            {"mechanism.payload.y", "-0.05 m"},
            {"mechanism.payload.z", "0 m"},
            {"mechanism.payload.mass", std::to_string(kg) + " kg"}};
}

} // namespace

// The shipped excavator with 20 kg in its bucket (the arm's rated load): weighed, the estimate
// ends within 2 % and every actuator tracks, its valve never saturated; frozen at 0 kg (the load
// without the payload, k2s as written), the stick cavitates within the first second.
TEST(PayloadWeighing, TheExcavatorWeighsTwentyKilogramsAndTracksWhereFrozenItCavitates) {
    const std::string file = kMechanisms + "excavator_ofalugre.xml";
    const MechanismSpec weighed = loadMechanismScenario(file, kBucketPayload(20));
    ASSERT_TRUE(weighed.payloadWeighing);
    const MechanismRunResult r = runMechanism(weighed);
    const nlohmann::ordered_json s = summaryJson(r);
    for (const auto& [name, a] : s["actuators"].items()) {
        EXPECT_NEAR(a["payload_estimate_kg"].get<double>(), 20.0, 0.4) << name;
        EXPECT_EQ(a["saturated_fraction"].get<double>(), 0.0) << name;
    }
    // PI tracks this arm with its payload to 0.33 mm; the weighed OFALuGre far better.
    EXPECT_LT(r.worst.Me_m, 0.15e-3);

    std::vector<Override> frozen = kBucketPayload(20);
    frozen.push_back({"payload_weighing.frozen", "true"});
    try {
        runMechanism(loadMechanismScenario(file, frozen));
        ADD_FAILURE() << "the frozen run should cavitate";
    } catch (const SimulationFailure& e) {
        EXPECT_LT(e.time_s(), 1.0);
        EXPECT_NE(e.reason().find("actuator 'stick'"), std::string::npos) << e.reason();
        EXPECT_NE(e.reason().find("cavitate"), std::string::npos) << e.reason();
    }
}

// The bucket's design_mass_exponent="0.5": its design mass is the geometric mean of its effective
// mass without the payload (the file's run with none) and with it (the plant's own, which carries
// it), the payload weighed at rest before the run; the boom's and the stick's (no exponent) stay.
TEST(PayloadWeighing, TheBucketsDesignMassCarriesHalfTheWeighedPayloadsInertiaInLogs) {
    const std::string file = kMechanisms + "excavator_ofalugre.xml";
    const MechanismSpec bare = loadMechanismScenario(file), loaded = loadMechanismScenario(file, kBucketPayload(20));
    const MechanismSystem b(bare, std::vector<std::shared_ptr<SampleSink>>(3)),
        l(loaded, std::vector<std::shared_ptr<SampleSink>>(3));
    EXPECT_NEAR(l.designMass_kg(2), std::sqrt(b.designMass_kg(2) * l.effectiveMass_kg(2)), 1e-6 * l.designMass_kg(2));
    EXPECT_GT(l.effectiveMass_kg(2), 2 * b.designMass_kg(2)) << "20 kg more than doubles the bucket's";
    for (std::size_t i : {0u, 1u}) EXPECT_EQ(l.designMass_kg(i), b.designMass_kg(i)) << "actuator " << i;
    std::vector<Override> frozen = kBucketPayload(20);
    frozen.push_back({"payload_weighing.frozen", "true"});
    const MechanismSystem f(loadMechanismScenario(file, frozen), std::vector<std::shared_ptr<SampleSink>>(3));
    EXPECT_EQ(f.designMass_kg(2), b.designMass_kg(2)) << "frozen: the design mass without the payload";
}

TEST(PayloadWeighing, BadElementsNameTheFileLineAndWhatIsExpected) {
    const std::string file = kMechanisms + "excavator_ofalugre.xml";
    const auto messageOf = [](const std::string& scenario, const std::vector<Override>& o) {
        try {
            loadMechanismScenario(scenario, o);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const auto message = [&](const std::vector<Override>& o) { return messageOf(file, o); };
    int line = 0; // the element's line in the shipped file
    {
        std::ifstream in(file);
        std::string text;
        for (int n = 1; std::getline(in, text); ++n)
            if (text.find("<payload_weighing") != std::string::npos) line = n;
    }
    ASSERT_GT(line, 0);
    EXPECT_EQ(message({{"payload_weighing.link", "world"}}),
              file + ":" + std::to_string(line) +
                  ": <payload_weighing> attribute 'link': expected a link that moves, got 'world' (Ground)");
    EXPECT_NE(message({{"payload_weighing.initial", "30 kg"}}).find("expected min <= initial <= max"),
              std::string::npos);
    EXPECT_EQ(message({{"payload_weighing.forget_time", "-1 s"}}),
              "--set payload_weighing.forget_time=-1 s: expected a time >= 0 s, got '-1 s'");
    EXPECT_NE(message({{"actuator[bucket].controller.law.k2s_mass_exponent", "-1"}}).find("k2s_mass_exponent"),
              std::string::npos);
    EXPECT_NE(message({{"actuator[bucket].design_mass", "40 kg"}})
                  .find("expected design_mass_exponent on a computed design mass, not on a given design_mass"),
              std::string::npos);
    // Where nothing weighs a payload, an exponent would be silently idle.
    EXPECT_EQ(messageOf(kMechanisms + "excavator_pi.xml", {{"actuator[bucket].design_mass_exponent", "0.5"}}),
              "--set actuator[bucket].design_mass_exponent=0.5: expected a <payload_weighing> in the scenario: the "
              "exponent moves the design mass by the weighed payload's share, and nothing weighs one, got '0.5'");
}
