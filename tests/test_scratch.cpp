// SPDX-License-Identifier: Apache-2.0
// The tests' scratch folders (tests/CliHarness.h scratch()): under the build tree's test area,
// removed when the test that made them passes, kept and named when it fails. A GoogleTest
// listener does the removal at the end of each test, so a test needs no clean-up of its own; a
// folder a fixture makes for its whole suite (in SetUpTestSuite, outside any test) goes at the
// end of the suite, so that the suite's later tests still find it when they run in one process.
#include "CliHarness.h"

#include <gtest/gtest.h>

#include <iostream>
#include <vector>

namespace hydrosim::testing {

namespace {

std::vector<std::filesystem::path>& made() {
    static std::vector<std::filesystem::path> dirs;
    return dirs;
}

std::vector<std::filesystem::path>& madeForSuite() {
    static std::vector<std::filesystem::path> dirs;
    return dirs;
}

void endFolders(std::vector<std::filesystem::path>& folders, bool passed, const std::string& owner) {
    for (const std::filesystem::path& d : folders) {
        if (passed) {
            std::error_code ec;
            std::filesystem::remove_all(d, ec);
        } else {
            std::cerr << "[ scratch  ] kept for the failed " << owner << ": " << d.string() << "\n";
        }
    }
    folders.clear();
}

// At the end of a test: its scratch folders removed if it passed, kept and named if not.
void endScratch(bool passed, const std::string& test) { endFolders(made(), passed, "test " + test); }

class ScratchCleaner : public ::testing::EmptyTestEventListener {
    void OnTestEnd(const ::testing::TestInfo& info) override {
        endScratch(info.result()->Passed(), std::string(info.test_suite_name()) + "." + info.name());
    }
    void OnTestSuiteEnd(const ::testing::TestSuite& suite) override {
        endFolders(madeForSuite(), suite.Passed(), std::string("suite ") + suite.name());
    }
};

const bool registered = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleaner);
    return true;
}();

} // namespace

std::filesystem::path scratch(const std::string& suite, const std::string& name) {
    const auto d =
        std::filesystem::current_path() / "scratch" / (suite + "_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    (::testing::UnitTest::GetInstance()->current_test_info() ? made() : madeForSuite()).push_back(d);
    return d;
}

} // namespace hydrosim::testing

namespace {

using hydrosim::testing::endScratch;
using hydrosim::testing::scratch;

TEST(Scratch, AFolderIsUnderTheBuildTreeAndGoneOnceItsTestPassed) {
    const std::filesystem::path d = scratch("scratch", "pass");
    EXPECT_TRUE(std::filesystem::is_directory(d));
    EXPECT_EQ(d.parent_path(), std::filesystem::current_path() / "scratch");
    // Not in the system's temporary folder, unless the build tree itself is there.
    const std::string temp = std::filesystem::temp_directory_path().string();
    if (std::filesystem::current_path().string().rfind(temp, 0) != 0) {
        EXPECT_NE(d.string().rfind(temp, 0), 0u) << d;
    }
    endScratch(true, "Scratch.pass");
    EXPECT_FALSE(std::filesystem::exists(d)) << d;
}

TEST(Scratch, AFailedTestsFolderIsKept) {
    const std::filesystem::path d = scratch("scratch", "fail");
    endScratch(false, "Scratch.fail");
    EXPECT_TRUE(std::filesystem::is_directory(d)) << d;
    std::filesystem::remove_all(d);
}

} // namespace
