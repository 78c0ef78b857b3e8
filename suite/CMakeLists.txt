# SPDX-License-Identifier: Apache-2.0
# Scenario test suites (`hydrosim test`): expectations in scenario files checked against the runs'
# summaries, baselines, the parallel runner and the JUnit report. Above mechanism, whose
# scenarios it runs too.
hydrosim_layer(suite
  SOURCES
    Expectations.cpp
    ScenarioSuite.cpp
    JUnitReport.cpp
  PUBLIC hydrosim::mechanism hydrosim::report hydrosim::run hydrosim::input nlohmann_json::nlohmann_json
         tinyxml2::tinyxml2)
