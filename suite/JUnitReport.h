// SPDX-License-Identifier: Apache-2.0
#pragma once
// The JUnit XML report of a `hydrosim test` run, the form CI systems read: one <testsuite>
// "hydrosim" in <testsuites>, one <testcase> per scenario (name: the scenario's, classname: its
// file's path with '/' as '.'), a <failure> per expectation that does not hold, an <error> for a
// run that failed unexpectedly, <system-out> with every check. No timings: the report of a suite
// is the same file for any number of jobs and any machine.
#include <hydrosim/suite/ScenarioSuite.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

std::string junitXml(const std::vector<SuiteCase>& cases, const std::vector<CaseResult>& results);
// Whether file can be written (its folder exists and takes a new file): OutputError naming it
// otherwise, so that `hydrosim test --junit` says so before anything runs.
void checkJUnitWritable(const std::filesystem::path& file);
// Writes it to file (via a temporary and a rename, so a report is whole or absent); OutputError.
void writeJUnit(const std::filesystem::path& file, const std::vector<SuiteCase>& cases,
                const std::vector<CaseResult>& results);

} // namespace hydrosim
