// SPDX-License-Identifier: Apache-2.0
// examples/boom, built out of tree against an installed hydrosim (tests/install_and_build_example.cmake
// runs it first), must hold the boom at the reference stroke with the load pressure of its statics,
// computed here from the example's geometry without Simbody.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

namespace {

std::map<std::string, double> readOutput(const std::string& file) {
    std::ifstream in(file);
    std::map<std::string, double> values;
    std::string key;
    double value;
    while (in >> key >> value) values[key] = value;
    return values;
}

} // namespace

// The example's geometry (examples/boom/boom.cpp): boom 100 kg, centre of mass 0.5 m from the
// hinge, barrel at (0.3, -0.4) m, rod eye 0.6 m out on the boom, mid-stroke 0.5 m; A = 904.78 mm2.
// After the 10 mm step (t = 0.5 .. 1.5 s) and 2.5 s of settling under integral action (closed-loop
// poles near -4 1/s: e^-10 of the step remains, 0.5 um), the stroke is within 2 um of 10 mm. At
// rest the viscous friction vanishes (the residual rate, a few um/s, costs 4000 N s/m x v ~ 0.01 N
// of 1000 N), so PL A (r x e)_z = m g cx cos(theta) to 1e-3.
TEST(Example, BoomFromTheInstalledPackageHoldsTheReferenceWithItsStaticLoadPressure) {
    const auto v = readOutput(HYDROSIM_EXAMPLE_OUTPUT);
    ASSERT_EQ(v.count("stroke_mm"), 1u) << "no output in " << HYDROSIM_EXAMPLE_OUTPUT;
    ASSERT_EQ(v.count("angle_rad"), 1u);
    ASSERT_EQ(v.count("load_pressure_MPa"), 1u);
    const double th = v.at("angle_rad");
    const double rx = 0.6 * std::cos(th), ry = 0.6 * std::sin(th);
    const double dx = rx - 0.3, dy = ry + 0.4, length = std::hypot(dx, dy);
    const double arm = (rx * dy - ry * dx) / length;
    const double PLstatics = 100.0 * 9.81 * 0.5 * std::cos(th) / (904.78e-6 * arm);

    EXPECT_NEAR(v.at("stroke_mm"), 10.0, 2e-3);
    EXPECT_NEAR(v.at("stroke_mm"), (length - 0.5) * 1e3, 1e-6) << "stroke and angle disagree with the geometry";
    EXPECT_NEAR(v.at("load_pressure_MPa") * 1e6 / PLstatics, 1.0, 1e-3)
        << "PL " << v.at("load_pressure_MPa") << " MPa, statics " << PLstatics * 1e-6 << " MPa";
    EXPECT_LT(std::abs(v.at("rate_mm_per_s")), 0.05);
}
