// SPDX-License-Identifier: Apache-2.0
// The controllers' model of a mechanism (run/MechanismLoadModel, docs/design/mechanism-control.md),
// against numbers computed independently of it:
//   - p(q) against the static start's forces (run/StaticForces, which solves J^T F = -f from
//     every force Simbody applies) and the boom's moment balance written here, at several poses;
//   - the pose found from strokes against the pose that made them (lengths from KinematicMap);
//   - the payload regressor against a difference of the static forces of a plant with and
//     without a point mass at the payload point (the static load is linear in that mass, so the
//     difference quotient is exact to rounding);
//   - the feedforward alone holds the excavator at its initial pose: started at the pressures of
//     p(q0), valves closed, it stays put, while from equal pressures it sags onto its hydraulic
//     springs by about F/k_h.
#include <hydrosim/mechanism/UrdfFile.h>
#include <hydrosim/forces/HydraulicActuator.h>
#include <hydrosim/run/KinematicMap.h>
#include <hydrosim/run/MechanismLoadModel.h>
#include <hydrosim/run/StaticForces.h>
#include <hydrosim/run/UrdfMechanism.h>

#include "C5030.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace hydrosim;
using SimTK::Vec3;

namespace {

const std::string kMechanisms = std::string(HYDROSIM_SOURCE_DIR) + "/scenarios/mechanisms/";
constexpr double kDeg = M_PI / 180.0, g = 9.81;

// The excavator's cylinders of docs/design/mechanisms.md: barrel pin, rod eye.
const std::vector<std::pair<Station, Station>> kExcavator = {
    {{"world", Vec3(0.15, -0.30, 0)}, {"boom", Vec3(0.50, -0.08, 0)}},
    {{"boom", Vec3(0.45, 0.10, 0)}, {"stick", Vec3(-0.15, 0.10, 0)}},
    {{"stick", Vec3(0.15, 0.07, 0)}, {"bucket", Vec3(-0.06, 0.06, 0)}},
};
const std::vector<double> kExcavatorPose = {30 * kDeg, -100 * kDeg, -60 * kDeg};

// A plant: the URDF under gravity, optionally a point mass on a link, and the state at pose q.
struct Plant {
    UrdfMechanism urdf;
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter{system};
    SimTK::GeneralForceSubsystem forces{system};
    SimTK::State state;
    Plant(const std::string& file, const Vec3& gravity, const std::vector<double>& q, const Station* mass = nullptr,
          double mass_kg = 0)
        : urdf(loadUrdf(kMechanisms + file)) {
        urdf.addTo(matter);
        if (mass) {
            SimTK::MobilizedBody& b = urdf.updBody(mass->link);
            const SimTK::MassProperties mp = b.getDefaultMassProperties();
            const double m = mp.getMass();
            b.setDefaultMassProperties(
                SimTK::MassProperties(m + mass_kg, (m * mp.getMassCenter() + mass_kg * mass->point) / (m + mass_kg),
                                      mp.calcInertia() + SimTK::Inertia::pointMassAt(mass->point, mass_kg)));
        }
        SimTK::Force::Gravity(forces, matter, gravity);
        system.realizeTopology();
        state = system.getDefaultState();
        std::size_t c = 0;
        for (const UrdfJoint& j : urdf.joints())
            if (j.type == UrdfJointType::Revolute) urdf.setQ(state, j.name, q[c++]);
        system.realize(state, SimTK::Stage::Position);
    }
    std::vector<ActuatorMount> mounts(const std::vector<std::pair<Station, Station>>& a) const {
        std::vector<ActuatorMount> m;
        for (const auto& [b, r] : a)
            m.push_back({{urdf.body(b.link).getMobilizedBodyIndex(), b.point},
                         {urdf.body(r.link).getMobilizedBodyIndex(), r.point}});
        return m;
    }
    std::vector<double> staticForces(const std::vector<std::pair<Station, Station>>& a) const {
        return staticActuatorForces(system, state, mounts(a), std::vector<double>(a.size(), 0.0));
    }
};

std::vector<double> midLengths(const UrdfMechanism& urdf, const std::vector<std::pair<Station, Station>>& a,
                               const std::vector<double>& q) {
    const KinematicMap map(urdf);
    std::vector<double> l;
    for (const auto& [b, r] : a) l.push_back(map.length(b, r, q));
    return l;
}

} // namespace

// The boom's moment balance about O, F (e x n)_z = m g x_com, at 20, 30 and 40 deg.
TEST(LoadModel, BoomLoadIsItsMomentBalance) {
    const std::vector<std::pair<Station, Station>> cyl = {
        {{"world", Vec3(0.15, -0.30, 0)}, {"boom", Vec3(0.50, -0.08, 0)}}};
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "boom.urdf");
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), cyl, midLengths(urdf, cyl, {30 * kDeg}), std::nullopt);
    for (double deg : {20.0, 30.0, 40.0}) {
        const double q = deg * kDeg;
        const Plant plant("boom.urdf", Vec3(0, -g, 0), {q});
        const double ex = std::cos(q) * 0.50 + std::sin(q) * 0.08, ey = std::sin(q) * 0.50 - std::cos(q) * 0.08;
        const double nx = ex - 0.15, ny = ey + 0.30, l = std::hypot(nx, ny);
        const double F = 40 * g * 0.5 * std::cos(q) / ((ex * ny - ey * nx) / l);
        const std::vector<LoadSample> p = model.at(plant.state.getQ());
        EXPECT_NEAR(p[0].force_N, F, 1e-9 * F) << deg << " deg";
        EXPECT_EQ(p[0].payloadRegressor_N_per_kg, 0.0) << "no payload point, no regressor";
    }
}

// p(q) is the static start's force at the initial pose and at three others.
TEST(LoadModel, ExcavatorLoadIsTheStaticStartsForce) {
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "excavator.urdf");
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), kExcavator, midLengths(urdf, kExcavator, kExcavatorPose),
                             std::nullopt);
    const std::vector<std::vector<double>> poses = {kExcavatorPose,
                                                    {40 * kDeg, -90 * kDeg, -50 * kDeg},
                                                    {20 * kDeg, -110 * kDeg, -70 * kDeg},
                                                    {35 * kDeg, -95 * kDeg, -65 * kDeg}};
    for (const std::vector<double>& q : poses) {
        const Plant plant("excavator.urdf", Vec3(0, -g, 0), q);
        const std::vector<double> F = plant.staticForces(kExcavator);
        const std::vector<LoadSample> p = model.at(plant.state.getQ());
        for (std::size_t i = 0; i < 3; ++i)
            EXPECT_NEAR(p[i].force_N, F[i], 1e-9 * 1600) << "actuator " << i << " at q1 = " << q[0];
    }
}

// From the strokes of a pose (and the initial pose as the start), the model finds that pose and
// the load there; from a second sample, the load's rate over it.
TEST(LoadModel, PoseFromStrokes) {
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "excavator.urdf");
    const std::vector<double> mid = midLengths(urdf, kExcavator, kExcavatorPose);
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), kExcavator, mid, std::nullopt);
    const Plant start("excavator.urdf", Vec3(0, -g, 0), kExcavatorPose);
    model.reset(start.state.getQ());
    const std::vector<double> q = {31 * kDeg, -101 * kDeg, -59 * kDeg}, q2 = {31.1 * kDeg, -101 * kDeg, -59 * kDeg};
    std::vector<double> s, s2;
    const KinematicMap map(urdf);
    for (std::size_t i = 0; i < 3; ++i) {
        s.push_back(map.length(kExcavator[i].first, kExcavator[i].second, q) - mid[i]);
        s2.push_back(map.length(kExcavator[i].first, kExcavator[i].second, q2) - mid[i]);
    }
    const std::vector<LoadSample> at1 = model.update(s, 1.0);
    for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(model.pose()[int(c)], q[c], 1e-9) << "coordinate " << c;
    const Plant plant("excavator.urdf", Vec3(0, -g, 0), q), plant2("excavator.urdf", Vec3(0, -g, 0), q2);
    const std::vector<double> F = plant.staticForces(kExcavator), F2 = plant2.staticForces(kExcavator);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(at1[i].force_N, F[i], 1e-6) << "actuator " << i;
        EXPECT_EQ(at1[i].rate_N_per_s, 0.0) << "no rate at the first sample";
    }
    const std::vector<LoadSample> at2 = model.update(s2, 1.5);
    for (std::size_t i = 0; i < 3; ++i)
        EXPECT_NEAR(at2[i].rate_N_per_s, (F2[i] - F[i]) / 0.5, 1e-5) << "actuator " << i;
}

// gamma = dF/dm_p: the static forces with 25 kg at the bucket's point less those without, over 25 kg.
TEST(LoadModel, PayloadRegressorIsTheStaticForcePerKilogram) {
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "excavator.urdf");
    const Station payload{"bucket", Vec3(0.2, -0.05, 0)};
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), kExcavator, midLengths(urdf, kExcavator, kExcavatorPose), payload);
    for (const std::vector<double>& q : {kExcavatorPose, std::vector<double>{40 * kDeg, -90 * kDeg, -50 * kDeg}}) {
        const Plant bare("excavator.urdf", Vec3(0, -g, 0), q),
            loaded("excavator.urdf", Vec3(0, -g, 0), q, &payload, 25.0);
        const std::vector<double> F0 = bare.staticForces(kExcavator), F1 = loaded.staticForces(kExcavator);
        const std::vector<LoadSample> p = model.at(bare.state.getQ());
        for (std::size_t i = 0; i < 3; ++i) {
            EXPECT_NEAR(p[i].payloadRegressor_N_per_kg, (F1[i] - F0[i]) / 25.0, 1e-9 * 100) << "actuator " << i;
            EXPECT_NEAR(p[i].force_N, F0[i], 1e-9 * 1600) << "the payload is not in p";
        }
    }
}

namespace {

// The excavator on three closed C50/30 cylinders (no friction, no leakage) for 0.3 s, started at
// the pressures of forces F (P1 A1 - P2 A2 = F, P1 + P2 = Ps): the largest rod-eye excursion [m].
double closedValveDrift(const std::vector<double>& F) {
    Plant plant("excavator.urdf", Vec3(0, -g, 0), kExcavatorPose);
    const std::vector<double> mid = midLengths(plant.urdf, kExcavator, kExcavatorPose);
    std::vector<std::unique_ptr<HydraulicActuator>> cylinders;
    const double strokes[3] = {0.200, 0.120, 0.100};
    for (std::size_t i = 0; i < 3; ++i) {
        ActuatorParameters a = c5030();
        a.stroke_m = strokes[i];
        a.internalLeakage_m3_per_s_Pa = 0;
        a.friction = FrictionModel::None;
        const auto& [b, r] = kExcavator[i];
        cylinders.push_back(std::make_unique<HydraulicActuator>(plant.forces, plant.urdf.body(b.link), b.point,
                                                                plant.urdf.body(r.link), r.point, mid[i], a));
    }
    plant.system.realizeTopology();
    SimTK::State s = plant.system.getDefaultState();
    s.updQ() = plant.state.getQ();
    for (std::size_t i = 0; i < 3; ++i) {
        cylinders[i]->setCommand(s, 0.0);
        if (F.empty()) cylinders[i]->setRestState(s);
        else cylinders[i]->setStaticState(s, F[i]);
    }
    SimTK::RungeKuttaMersonIntegrator integ(plant.system);
    integ.setAccuracy(1e-8);
    SimTK::TimeStepper ts(plant.system, integ);
    ts.initialize(s);
    plant.system.realize(s, SimTK::Stage::Position);
    const SimTK::MobilizedBody& bucket = plant.urdf.body("bucket");
    const Vec3 start = bucket.findStationLocationInGround(s, Vec3(0.3, 0, 0));
    double worst = 0;
    for (int k = 1; k <= 300; ++k) {
        ts.stepTo(k * 1e-3);
        worst = std::max(worst, (bucket.findStationLocationInGround(integ.getState(), Vec3(0.3, 0, 0)) - start).norm());
    }
    return worst;
}

} // namespace

// The boom cylinder alone, closed, is a spring k_h = be (A1^2/V1 + A2^2/V2) = 4.9e6 N/m holding
// 1584 N: from equal areas' pressures the arm sags some F/k_h = 0.3 mm at the boom's eye (more at
// the bucket's tip, and it rings); from the feedforward's pressures it stays within 1e-3 of that.
TEST(LoadModel, FeedforwardAloneHoldsTheExcavatorAtItsInitialPose) {
    const UrdfMechanism urdf = loadUrdf(kMechanisms + "excavator.urdf");
    MechanismLoadModel model(urdf, Vec3(0, -g, 0), kExcavator, midLengths(urdf, kExcavator, kExcavatorPose),
                             std::nullopt);
    const Plant plant("excavator.urdf", Vec3(0, -g, 0), kExcavatorPose);
    std::vector<double> F;
    for (const LoadSample& p : model.at(plant.state.getQ())) F.push_back(p.force_N);
    const double held = closedValveDrift(F), sagged = closedValveDrift({});
    EXPECT_GT(sagged, 1e-4) << "without the feedforward the arm sags";
    EXPECT_LT(held, 1e-3 * sagged) << "moved " << held * 1e3 << " mm";
}
