// SPDX-License-Identifier: Apache-2.0
// Each of the plant's fast time scales beside the fields that set it and by how much, so that a
// plant too stiff for the run is refused with the one field to change named.
#include <hydrosim/input/TimeScales.h>

#include <hydrosim/input/Units.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace hydrosim {

namespace {

using D = Dimension;

std::string formatNumber(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", x);
    return buf;
}

// One of the plant's time scales (PlantTimeScales) and the fields it comes from, each with the
// factor by which its value changes the steps a sample from the default plant's (docs/design/plant.md, Ts =
// 0.5 ms): the largest factor names the field to blame, the others that raised it are context.
struct Cause {
    const Field* field;
    double factor;
};
struct TimeScale {
    std::string what;
    double rate;
    D dimension;
    bool oscillation; // what an implicit integrator must follow too
    std::vector<Cause> causes;
};

// The plant and the default plant its factors are relative to, with their time scales.
struct Compared {
    const PlantSpec& p;
    const PlantSpec& p0;
    const PlantTimeScales& t;
    const PlantTimeScales& t0;
    double M0_M; // the default mass over the plant's
    double inverseVolumes; // 1/V1 + 1/V2 at the initial stroke
};

// x / x0 for a value whose default may be 0 (then any positive value is all the cause).
double ratio(double x, double x0) { return x0 > 0 ? x / x0 : x > 0 ? INFINITY : 1.0; }

TimeScale hydraulicScale(const Compared& c, const PlantFields& f) {
    const ActuatorParameters &a = c.p.actuator, &a0 = c.p0.actuator;
    const double s0 = c.p.initialStroke_m;
    const double be = a.bulkModulus_Pa / a0.bulkModulus_Pa;
    // The geometry's shares: areas, volumes at mid-stroke, and the initial stroke's offset from it.
    // Double rod: A/A0, Vt0/Vt and the inverse volumes relative to 4/Vt. Single rod, for the
    // frequency (A1^2/V1 + A2^2/V2): the mean square area (A1^2 + A2^2)/2 over A0^2, the inverse
    // volume that weighs the squares at mid-stroke over 4/Vt0 (blamed on the stiffer chamber's
    // dead volume), the initial stroke's change of the sum.
    const Field* areaField = &f.area;
    const Field* volumeField = &f.volume;
    double areaShare, volumeShare, offMid;
    if (a.doubleRod()) {
        areaShare = a.area_m2 / a0.area_m2;
        volumeShare = a0.totalVolume_m3 / a.totalVolume_m3;
        offMid = c.inverseVolumes * a.totalVolume_m3 / 4.0;
    } else {
        const double A1 = a.area1_m2(), A2 = a.area2_m2(), V1 = a.chamber1MidVolume_m3(), V2 = a.chamber2MidVolume_m3();
        const double meanSquare = 0.5 * (A1 * A1 + A2 * A2), stiffness = A1 * A1 / V1 + A2 * A2 / V2;
        const double inverse0 = 4.0 / a0.totalVolume_m3;
        areaShare = std::sqrt(meanSquare) / a0.area_m2;
        volumeShare = stiffness / meanSquare / inverse0;
        offMid = (A1 * A1 / a.chamber1Volume_m3(s0) + A2 * A2 / a.chamber2Volume_m3(s0)) / stiffness;
        areaField = &f.area1;
        volumeField = A1 * A1 / V1 >= A2 * A2 / V2 ? &f.deadVolumeCap : &f.deadVolumeRod;
    }
    return {a.doubleRod() ? "the hydraulic natural frequency sqrt(be A^2 (1/V1 + 1/V2)/M) at the initial stroke"
                          : "the hydraulic natural frequency sqrt(be (A1^2/V1 + A2^2/V2)/M) at the initial stroke",
            c.t.hydraulic_rad_per_s,
            D::AngularFrequency,
            true,
            {{&f.mass, std::sqrt(c.M0_M)},
             {&f.bulkModulus, std::sqrt(be)},
             {areaField, areaShare},
             {volumeField, std::sqrt(volumeShare)},
             {&f.initialStroke, std::sqrt(offMid)}}};
}

TimeScale valveScale(const Compared& c, const PlantFields& f) {
    // Order 2 rings unless critically damped; order 1 only decays.
    const ValveParameters &v = c.p.actuator.valve, &v0 = c.p0.actuator.valve;
    return {v.order == 1 ? "the valve's rate 1/tau = natural_frequency" : "the valve's natural frequency",
            c.t.valve_rad_per_s,
            D::AngularFrequency,
            v.order == 2 && v.dampingRatio < 1,
            {{&f.valveFrequency, ratio(v.naturalFrequency_rad_per_s, v0.naturalFrequency_rad_per_s)}}};
}

TimeScale endStopScale(const Compared& c, const PlantFields& f) {
    const ActuatorParameters &a = c.p.actuator, &a0 = c.p0.actuator;
    return {"the end-stop contact frequency sqrt(k/M)",
            c.t.endStop_rad_per_s,
            D::AngularFrequency,
            true,
            {{&f.stopStiffness, std::sqrt(ratio(a.endStops.stiffness_N_per_m, a0.endStops.stiffness_N_per_m))},
             {&f.mass, std::sqrt(c.M0_M)}}};
}

TimeScale bristleScale(const Compared& c, const PlantFields& f) {
    const ActuatorParameters &a = c.p.actuator, &a0 = c.p0.actuator;
    const LuGreParameters &l = a.lugre, &l0 = a0.lugre;
    if (c.t.bristle_per_s < c.t.bristleUncapped_per_s)
        return {"the bristle relaxation rate N(v) = sigma0 v/g_s(v) capped at bristle_rate_cap",
                c.t.bristle_per_s,
                D::Rate,
                false,
                {{&f.bristleRateCap, ratio(a.bristleRateCap_per_s, a0.bristleRateCap_per_s)}}};
    // Uncapped, relative to the default plant's capped rate: the cap's own share is what
    // lifting it gives the default curve (t0's uncapped over capped rate).
    const double speed = a.noLoadSpeed_m_per_s(), speed0 = a0.noLoadSpeed_m_per_s();
    return {"the bristle relaxation rate N(v) = sigma0 v/g_s(v) at the no-load speed v = " + formatNumber(speed) +
                " m/s, uncapped (bristle_rate_cap is above it; bounded by sigma0 v/(fc tanh(b3 v)))",
            c.t.bristle_per_s,
            D::Rate,
            false,
            {{&f.bristleRateCap, c.t0.bristleUncapped_per_s / c.t0.bristle_per_s},
             {&f.sigma0, l.sigma0_N_per_m / l0.sigma0_N_per_m},
             {&f.fc, l0.fc_N / l.fc_N},
             {&f.ratedFlow, speed / speed0}}};
}

TimeScale preSlidingScale(const Compared& c, const PlantFields& f) {
    const LuGreParameters &l = c.p.actuator.lugre, &l0 = c.p0.actuator.lugre;
    return {"the pre-sliding frequency sqrt(sigma0/M) of the bristles",
            c.t.preSliding_rad_per_s,
            D::AngularFrequency,
            true,
            {{&f.sigma0, std::sqrt(l.sigma0_N_per_m / l0.sigma0_N_per_m)}, {&f.mass, std::sqrt(c.M0_M)}}};
}

TimeScale viscousScale(const Compared& c, const PlantFields& f) {
    const LuGreParameters &l = c.p.actuator.lugre, &l0 = c.p0.actuator.lugre;
    return {"the viscous friction's rate sigma2/M",
            c.t.viscous_per_s,
            D::Rate,
            false,
            {{&f.sigma2, ratio(l.sigma2_Ns_per_m, l0.sigma2_Ns_per_m)}, {&f.mass, c.M0_M}}};
}

TimeScale leakageScale(const Compared& c, const PlantFields& f) {
    const ActuatorParameters &a = c.p.actuator, &a0 = c.p0.actuator;
    const double s0 = c.p.initialStroke_m;
    const double be = a.bulkModulus_Pa / a0.bulkModulus_Pa;
    // The geometry's shares as for the hydraulic frequency: double rod, Vt0/Vt and the inverse
    // volumes relative to 4/Vt; single rod, for the leakage (1/V1 + 1/V2), the same with unit
    // weights (blamed on the smaller chamber's dead volume).
    const Field* leakVolumeField = &f.volume;
    double leakVolumeShare, leakOffMid;
    if (a.doubleRod()) {
        leakVolumeShare = a0.totalVolume_m3 / a.totalVolume_m3;
        leakOffMid = c.inverseVolumes * a.totalVolume_m3 / 4.0;
    } else {
        const double V1 = a.chamber1MidVolume_m3(), V2 = a.chamber2MidVolume_m3();
        const double inverseMid = 1.0 / V1 + 1.0 / V2, inverse0 = 4.0 / a0.totalVolume_m3;
        leakVolumeShare = inverseMid / inverse0;
        leakOffMid = c.inverseVolumes / inverseMid;
        leakVolumeField = V1 <= V2 ? &f.deadVolumeCap : &f.deadVolumeRod;
    }
    // The leakage coefficients' share, apart from the volumes and the bulk modulus.
    const double internal = a.internalLeakage_m3_per_s_Pa * c.inverseVolumes;
    const double external = a.externalLeakage_m3_per_s_Pa / std::min(a.chamber1Volume_m3(s0), a.chamber2Volume_m3(s0));
    const double coefficients = ratio((internal + external) / c.inverseVolumes, a0.internalLeakage_m3_per_s_Pa);
    return {"the pressures' decay rate through the leakage be (Ci (1/V1 + 1/V2) + Ce/min(V1, V2))",
            c.t.leakage_per_s,
            D::Rate,
            false,
            {{internal >= external ? &f.internalLeakage : &f.externalLeakage, coefficients},
             {&f.bulkModulus, be},
             {leakVolumeField, leakVolumeShare},
             {&f.initialStroke, leakOffMid}}};
}

TimeScale loadScale(const Compared& c, const PlantFields& f) {
    return {"the external sine load's frequency",
            c.t.load_rad_per_s,
            D::AngularFrequency,
            true,
            {{&f.loadFrequency, INFINITY}}};
}

// The refusal: the largest cause of the fastest scale blamed, the others that raised it (and Ts,
// and the integrator) named as context.
[[noreturn]] void failTooStiff(const ScenarioSpec& s, const TimeScale& fastest, double steps, const Field& ts,
                               const Field& integrator) {
    const double Ts = s.controller.samplePeriod_s, Ts0 = ControllerSpec{}.samplePeriod_s;
    const bool implicit = isImplicit(s.simulation.integrator);
    std::vector<Cause> causes = fastest.causes;
    causes.push_back({&ts, Ts / Ts0});
    const auto blamed = std::max_element(causes.begin(), causes.end(),
                                         [](const Cause& x, const Cause& y) { return x.factor < y.factor; });
    std::vector<Field> context;
    for (const Cause& c : causes)
        if (&c != &*blamed && (c.factor > 1 || c.field == &ts)) context.push_back(*c.field);
    context.push_back(integrator);
    const char* name = toString(s.simulation.integrator);
    const std::string limit = formatNumber(kExplicitStabilityLimit);
    failContradiction(*blamed->field, context,
                      std::string("a plant whose fastest ") + (implicit ? "oscillation " : "time scale ") + name +
                          " can follow in at most " + std::to_string(kMaxStepsPerSample) +
                          " steps per sample (the run's budget), but " + fastest.what + " is " +
                          formatNumber(fastest.rate) + " " + siUnit(fastest.dimension) + ", which would need " +
                          formatNumber(steps) + " steps per sample of Ts = " + formatQuantity(Ts, D::Time) +
                          " (rate*Ts/" + limit +
                          (implicit ? ": about " + limit + " rad of the oscillation a step)"
                                    : ": an explicit step is stable up to rate*step = " + limit + ")"));
}

} // namespace

void checkTimeScales(const ScenarioSpec& s, const PlantFields& f, const Field& ts, const Field& integrator) {
    const PlantSpec p0;
    const PlantTimeScales t = plantTimeScales(s.plant), t0 = plantTimeScales(p0);
    // 1/V1 + 1/V2 at the initial stroke, relative to its mid-stroke value 4/Vt.
    const ActuatorParameters& a = s.plant.actuator;
    const double s0 = s.plant.initialStroke_m;
    const double inverseVolumes = 1.0 / a.chamber1Volume_m3(s0) + 1.0 / a.chamber2Volume_m3(s0);
    const Compared c{s.plant, p0, t, t0, p0.mass_kg / s.plant.mass_kg, inverseVolumes};
    const std::vector<TimeScale> scales = {hydraulicScale(c, f), valveScale(c, f),      endStopScale(c, f),
                                           bristleScale(c, f),   preSlidingScale(c, f), viscousScale(c, f),
                                           leakageScale(c, f),   loadScale(c, f)};

    const double Ts = s.controller.samplePeriod_s;
    const bool implicit = isImplicit(s.simulation.integrator);
    const TimeScale* fastest = nullptr;
    double steps = 0;
    for (const TimeScale& scale : scales) {
        // NaN only from a chamber that rounding leaves empty at the initial stroke: not runnable.
        const double n = std::isnan(scale.rate) ? INFINITY : stepsPerSample(scale.rate, Ts);
        if ((scale.oscillation || !implicit) && n > steps) {
            steps = n;
            fastest = &scale;
        }
    }
    if (!(steps > kMaxStepsPerSample)) return;
    failTooStiff(s, *fastest, steps, ts, integrator);
}

} // namespace hydrosim
