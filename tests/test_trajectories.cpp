// SPDX-License-Identifier: Apache-2.0
// References beyond the paper's: sine, and a table of points through a quintic spline, as files
// describe them and as the controllers get them (value and three derivatives).
#include "CliHarness.h"

#include <hydrosim/model/TableTrajectory.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace hydrosim;
namespace ht = hydrosim::testing;

namespace {

const std::string kSource = HYDROSIM_SOURCE_DIR;

// The normal PI scenario with its <trajectory> replaced, in dir (its plant file copied beside it).
fs::path scenarioWith(const fs::path& dir, const std::string& trajectory, const std::string& duration = "3 s") {
    fs::create_directories(dir / "models");
    fs::copy_file(kSource + "/scenarios/models/bench_default.xml", dir / "models/bench_default.xml",
                  fs::copy_options::overwrite_existing);
    std::string text = ht::slurp(kSource + "/scenarios/normal_pi.xml");
    const std::size_t a = text.find("<trajectory"), b = text.find("/>", a);
    text.replace(a, b + 2 - a, trajectory);
    const std::size_t d = text.find("duration=\"50 s\"");
    text.replace(d, 15, "duration=\"" + duration + "\"");
    std::ofstream(dir / "s.xml") << text;
    return dir / "s.xml";
}

std::string loadError(const fs::path& file) {
    try {
        loadScenario(file.string());
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// A table of x = A sin(w t) at spacing h over [0, T].
std::string sineTable(double A, double w, double h, double T, bool header = true) {
    std::ostringstream out;
    out.precision(17);
    if (header) out << "t,x\n";
    for (int i = 0; i * h <= T + 1e-12; ++i) out << i * h << "," << A * std::sin(w * i * h) << "\n";
    return out.str();
}

} // namespace

// The spline goes through every point, and between points follows a smooth function as a quintic
// spline does: its k-th derivative's error is of order h^(6-k) f^(6). For A = 10 mm, w = 3 rad/s,
// h = 10 ms: f^(6) = A w^6 = 7.3 m/s^6, so errors of about 1e-12 m, 1e-10 m/s, 1e-8 m/s2, 1e-6 m/s3
// (times a constant of order one); the bounds below leave a factor 100 and test away from the
// ends, where the spline's natural end conditions cost accuracy.
TEST(TableTrajectory, InterpolatesThePointsAndFollowsASmoothFunctionToThirdOrder) {
    const double A = 0.01, w = 3.0, h = 0.01;
    std::vector<double> t, x;
    for (int i = 0; i <= 300; ++i) {
        t.push_back(i * h);
        x.push_back(A * std::sin(w * i * h));
    }
    const TableTrajectory ref(t, x);
    for (std::size_t i = 1; i + 1 < t.size(); i += 7) EXPECT_NEAR(ref.sample(t[i]).x_m, x[i], 1e-14) << t[i];
    for (double tt = 0.5; tt < 2.5; tt += 0.0537) {
        const ReferenceSample r = ref.sample(tt);
        EXPECT_NEAR(r.x_m, A * std::sin(w * tt), 1e-10) << tt;
        EXPECT_NEAR(r.v_m_per_s, A * w * std::cos(w * tt), 1e-8) << tt;
        EXPECT_NEAR(r.a_m_per_s2, -A * w * w * std::sin(w * tt), 1e-6) << tt;
        EXPECT_NEAR(r.j_m_per_s3, -A * w * w * w * std::cos(w * tt), 1e-4) << tt;
    }
    // Held beyond the ends, at rest.
    for (double tt : {-1.0, 0.0, 3.0, 10.0}) {
        const ReferenceSample r = ref.sample(tt);
        EXPECT_EQ(r.x_m, tt <= 0 ? x.front() : x.back()) << tt;
        EXPECT_EQ(r.v_m_per_s, 0.0);
        EXPECT_EQ(r.j_m_per_s3, 0.0);
    }
    EXPECT_THROW(TableTrajectory({0, 1, 2, 3, 4}, {0, 0, 0, 0, 0}), std::invalid_argument);
    EXPECT_THROW(TableTrajectory({0, 1, 2, 2, 4, 5}, {0, 0, 0, 0, 0, 0}), std::invalid_argument);
}

// Through the program: the x1d column of a sine reference is A sin(w t + phase) to the CSV's ten
// digits, and a table reference reproduces its points at their times.
TEST(Trajectories, SineAndTableReachTheTimeseries) {
    const fs::path d = ht::scratch("trajectories", "run");
    const fs::path sine =
        scenarioWith(d / "sine", R"(<trajectory type="sine" amplitude="5 mm" frequency="1 Hz" phase="30 deg"/>)");
    ASSERT_EQ(ht::runHydrosim("run " + sine.string() + " --out " + (d / "o1").string(), d).exitCode, 0);
    std::ofstream(d / "table.csv") << sineTable(0.004, 2.0, 0.05, 3.5);
    const fs::path table = scenarioWith(d / "tab", R"(<trajectory type="table" file="../table.csv"/>)", "3.5 s");
    const ht::Result r = ht::runHydrosim("run " + table.string() + " --out " + (d / "o2").string(), d);
    ASSERT_EQ(r.exitCode, 0) << r.err;

    auto rows = [](const fs::path& csv) {
        std::vector<std::pair<double, double>> out; // (t, x1d)
        std::istringstream in(ht::slurp(csv));
        std::string line;
        std::getline(in, line);
        while (std::getline(in, line)) {
            const std::size_t c1 = line.find(','), c2 = line.find(',', c1 + 1);
            out.emplace_back(std::stod(line.substr(0, c1)), std::stod(line.substr(c1 + 1, c2 - c1 - 1)));
        }
        return out;
    };
    int checked = 0;
    for (const auto& [t, x] : rows(d / "o1/timeseries.csv")) {
        EXPECT_NEAR(x, 0.005 * std::sin(2 * M_PI * t + M_PI / 6), 1e-12) << t;
        ++checked;
    }
    EXPECT_EQ(checked, 3000);
    checked = 0;
    for (const auto& [t, x] : rows(d / "o2/timeseries.csv")) {
        const double k = std::round(t / 0.05);
        if (std::abs(t - k * 0.05) > 1e-9 || k == 0) continue;
        EXPECT_NEAR(x, 0.004 * std::sin(2.0 * k * 0.05), 1e-12) << t;
        ++checked;
    }
    EXPECT_EQ(checked, 69);
}

TEST(Trajectories, BadTablesAndMisplacedAttributesAreBadInput) {
    const fs::path d = ht::scratch("trajectories", "bad");
    auto table = [&](const std::string& name, const std::string& text) {
        std::ofstream(d / name) << text;
        return loadError(scenarioWith(d / name.substr(0, name.find('.')),
                                      "<trajectory type=\"table\" file=\"../" + name + "\"/>", "10 s"));
    };
    auto has = [](const std::string& m, const std::string& part) {
        EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' not in: " << m;
    };
    has(table("back.csv", "t,x\n0,0\n1,0\n2,0\n1.5,0\n3,0\n4,0\n5,0\n"), "back.csv:5: times must increase strictly");
    has(table("word.csv", "0,0\n1,0\n2,zero\n3,0\n4,0\n5,0\n"), "word.csv:3: expected a length");
    has(table("three.csv", "t,x\n0,0,0\n1,0\n"), "three.csv:2: expected two comma-separated numbers");
    has(table("short.csv", "0,0\n1,0\n2,0\n"), "at least 6 rows");
    has(table("far.csv", sineTable(0.05, 1.0, 0.5, 10)), "a table whose |x| stays < stroke/2");
    has(table("long.csv", sineTable(0.004, 1.0, 0.5, 20)), "at least the table's span 20 s");
    for (const std::string& m : {table("back.csv", "t,x\n0,0\n1,0\n2,0\n1.5,0\n3,0\n4,0\n5,0\n")})
        has(m, "s.xml:"), has(m, "<trajectory> attribute 'file'");
    has(loadError(scenarioWith(d / "nofile", R"(<trajectory type="table"/>)")), "a CSV file of t [s], x [m] rows");
    has(loadError(scenarioWith(d / "missing", R"(<trajectory type="table" file="none.csv"/>)")), "none.csv");
    has(loadError(scenarioWith(d / "stray", R"(<trajectory type="sine" amplitude="1 mm" file="x.csv"/>)")),
        "only <trajectory type=\"table\"> reads one");
    has(loadError(scenarioWith(d / "phase", R"(<trajectory type="sine" amplitude="1 mm" phase="7 rad"/>)")),
        "<trajectory> attribute 'phase'");
    has(loadError(scenarioWith(d / "deg", R"(<trajectory type="sine" amplitude="1 mm" phase="30 m"/>)")), "an angle");
    EXPECT_EQ(loadError(scenarioWith(
                  d / "ok", R"(<trajectory type="sine" amplitude="1 mm" frequency="10 rad/s" phase="-90 deg"/>)")),
              "");
}
