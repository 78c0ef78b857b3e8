// SPDX-License-Identifier: Apache-2.0
// The plant's parameter table (input/PlantParameter.h): the documentation's copy is the code's,
// and every row's --set path reaches the member the row names, with the row's range.
#include <hydrosim/input/PlantParameter.h>
#include <hydrosim/input/ScenarioLoader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

using namespace hydrosim;

namespace {

const char* kBench = HYDROSIM_SOURCE_DIR "/scenarios/normal_pi.xml";
const char* kSingleRod = HYDROSIM_SOURCE_DIR "/scenarios/models/c50_30.xml";

std::string text(double x) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return buf;
}

// A value the row accepts that is not its default: the default moved by a tenth within its range,
// or, where the default is 0, a value small on the dimension's scale (a plant stays runnable).
double otherValue(const PlantParameter& row, double defaultValue) {
    if (defaultValue == 0) {
        switch (row.dimension) {
            case Dimension::Leakage: return 1e-13; // m3/(s*Pa): a tenth of a tight piston seal
            case Dimension::Pressure: return 1e5; // Pa: a return line's back pressure
            case Dimension::Length: return 1e-3;
            case Dimension::Force: return 10.0;
            case Dimension::AngularFrequency: return 1.0;
            case Dimension::Dimensionless: return 0.01; // an air fraction: 1 % at atmospheric pressure
            default: ADD_FAILURE() << row.path() << ": no test value for a zero default"; return 1.0;
        }
    }
    const double up = defaultValue * 1.1;
    return row.range.contains(up) ? up : defaultValue * 0.9;
}

} // namespace

TEST(PlantParameters, TheDocumentsTableIsTheCodes) {
    std::ifstream in(HYDROSIM_SOURCE_DIR "/docs/scenario-files.md");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string doc = ss.str();
    const std::string begin = "<!-- plant parameters: the output of `hydrosim parameters` -->\n";
    const std::string end = "<!-- end of plant parameters -->";
    const auto b = doc.find(begin), e = doc.find(end);
    ASSERT_NE(b, std::string::npos) << "docs/scenario-files.md has lost its marker: " << begin;
    ASSERT_NE(e, std::string::npos) << "docs/scenario-files.md has lost its marker: " << end;
    EXPECT_EQ(doc.substr(b + begin.size(), e - b - begin.size()), plantParameterTable())
        << "docs/scenario-files.md's plant table is not the code's: paste `build/hydrosim parameters` between its "
           "markers";
}

TEST(PlantParameters, EachRowIsDeclaredOnceAndEveryElementIsContiguous) {
    std::set<std::string> paths, elementsSeen;
    std::string last;
    for (const PlantParameter& row : plantParameters()) {
        EXPECT_TRUE(paths.insert(row.path()).second) << row.path() << " is declared twice";
        if (row.element != last) {
            EXPECT_TRUE(elementsSeen.insert(row.element).second) << "<" << row.element << ">'s rows are split";
            last = row.element;
        }
        EXPECT_GT(std::string(row.doc).size(), 5u) << row.path() << " has no documentation";
    }
}

// Every quantity with a member: --set plant.PATH=VALUE sets exactly that member, on the plant
// where the row applies (the bench's double rod, or the C50/30 single rod).
TEST(PlantParameters, EveryQuantitysSetPathReachesItsMember) {
    int checked = 0;
    for (const PlantParameter& row : plantParameters()) {
        if (row.kind != ParameterKind::Quantity || !row.quantity) continue;
        const bool singleRod = row.scope == CylinderScope::SingleRod;
        std::vector<Override> base;
        if (singleRod) base.push_back({"plant.file", kSingleRod});
        ScenarioSpec before = loadScenario(kBench, base);
        const double value = otherValue(row, row.quantity(before.plant));
        std::vector<Override> set = base;
        set.push_back({"plant." + row.path(), text(value)});
        ScenarioSpec after = loadScenario(kBench, set);
        EXPECT_EQ(row.quantity(after.plant), value) << row.path();
        // Nothing else moved: put the value back and the plants are the same field by field.
        row.quantity(after.plant) = row.quantity(before.plant);
        for (const PlantParameter& other : plantParameters()) {
            if (other.kind == ParameterKind::Quantity && other.quantity) {
                EXPECT_EQ(other.quantity(after.plant), other.quantity(before.plant))
                    << "--set plant." << row.path() << " also changed " << other.path();
            }
        }
        ++checked;
    }
    EXPECT_EQ(checked, 34) << "the table's quantities with a member (44 rows less 6 choices, flags and whole numbers, "
                              "less bore, rod, area1 and area2)";
}

TEST(PlantParameters, ARowsRangeIsTheLoadersCheck) {
    const PlantParameter& fc = plantParameter("friction", "fc");
    try {
        loadScenario(kBench, {{"plant." + fc.path(), "0 N"}});
        FAIL() << "fc = 0 loaded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("expected a force " + fc.range.describe(fc.dimension)), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(plantParameter("friction", "fss"), std::logic_error);
}

TEST(PlantParameters, ChoicesFlagsAndWholeNumbersReachTheirMembers) {
    const ScenarioSpec s = loadScenario(kBench, {{"plant.valve.order", "1"},
                                                 {"plant.end_stops.enabled", "false"},
                                                 {"plant.friction.model", "viscous"},
                                                 {"plant.cylinder.model", "load_pressure"},
                                                 {"plant.external_load.type", "constant"}});
    EXPECT_EQ(s.plant.actuator.valve.order, 1);
    EXPECT_FALSE(s.plant.actuator.endStops.enabled);
    EXPECT_EQ(s.plant.actuator.friction, FrictionModel::Viscous);
    EXPECT_EQ(s.plant.actuator.hydraulics, HydraulicsModel::LoadPressure);
    EXPECT_EQ(s.plant.externalLoad.type, ExternalLoadType::Constant);
    PlantSpec defaults;
    EXPECT_EQ(defaultText(plantParameter("cylinder", "type"), false), "'double_rod'");
    EXPECT_EQ(defaultText(plantParameter("valve", "rated_flow"), true), "19 L/min");
    EXPECT_EQ(defaultText(plantParameter("valve", "natural_frequency"), true), "120 Hz");
    EXPECT_EQ(defaultText(plantParameter("cylinder", "dead_volume_cap"), true), "") << "required, no default";
    EXPECT_EQ(plantParameter("cylinder", "stroke").quantity(defaults), 0.088);
}

// The single rod's combined rows: bore and rod give the two areas.
TEST(PlantParameters, BoreAndRodGiveTheSingleRodsAreas) {
    const ScenarioSpec s = loadScenario(
        kBench, {{"plant.file", kSingleRod}, {"plant.cylinder.bore", "63 mm"}, {"plant.cylinder.rod", "36 mm"}});
    EXPECT_DOUBLE_EQ(s.plant.actuator.capArea_m2, M_PI / 4 * 0.063 * 0.063);
    EXPECT_DOUBLE_EQ(s.plant.actuator.annulusArea_m2, M_PI / 4 * (0.063 * 0.063 - 0.036 * 0.036));
}
