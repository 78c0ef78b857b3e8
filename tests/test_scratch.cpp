// SPDX-License-Identifier: Apache-2.0
// The tests' scratch folders (tests/CliHarness.h scratch()): under the build tree's test area,
// removed when the test that made them passes, kept and named when it fails. A GoogleTest
// listener does the removal at the end of each test, so a test needs no clean-up of its own.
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

class ScratchCleaner : public ::testing::EmptyTestEventListener {
    void OnTestEnd(const ::testing::TestInfo& info) override {
        for (const std::filesystem::path& d : made()) {
            if (info.result()->Passed()) {
                std::error_code ec;
                std::filesystem::remove_all(d, ec);
            } else {
                std::cerr << "[ scratch  ] kept for the failed test " << info.test_suite_name() << "." << info.name() << ": "
                          << d.string() << "\\n";
            }
        }
        made().clear();
    }
};

const bool registered = [] {
    ::testing::UnitTest::GetInstance()->listeners().Append(new ScratchCleaner);
    return true;
}();

} // namespace

std::filesystem::path scratch(const std::string& suite, const std::string& name) {
    const auto d = std::filesystem::current_path() / "scratch" / (suite + "_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    made().push_back(d);
    return d;
}

} // namespace hydrosim::testing

namespace {

std::filesystem::path kept;

// The first of the pair makes a folder and passes; the second, run after it in the same process
// (GoogleTest keeps a file's order), finds it gone. Under ctest each test is a process of its own,
// so there the second only checks that its own folder lies under the build tree.
TEST(Scratch, AFolderIsUnderTheBuildTreeAndGoneOnceItsTestPassed) {
    kept = hydrosim::testing::scratch("scratch", "pass");
    EXPECT_TRUE(std::filesystem::is_directory(kept));
    EXPECT_EQ(kept.parent_path(), std::filesystem::current_path() / "scratch");
    EXPECT_NE(kept.string().rfind(std::filesystem::temp_directory_path().string(), 0), 0u) << kept;
}

TEST(Scratch, TheFolderOfTheTestBeforeIsGone) {
    if (kept.empty()) GTEST_SKIP() << "run alone (ctest): the test before ran in another process";
    EXPECT_FALSE(std::filesystem::exists(kept)) << kept;
}

} // namespace
