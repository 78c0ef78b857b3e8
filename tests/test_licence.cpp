// SPDX-License-Identifier: Apache-2.0
// The licence is stated once (LICENSE, the Apache License 2.0) and named by every source file in
// its first line (after a script's #! line): C++ files, CMake files and the tools' scripts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// The line that must name the licence: the first, or the second after a #! line.
std::string licenceLine(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    if (line.rfind("#!", 0) == 0) std::getline(in, line);
    return line;
}

bool isSource(const fs::path& p) {
    const std::string name = p.filename().string(), ext = p.extension().string();
    return ext == ".h" || ext == ".cpp" || ext == ".cmake" || name == "CMakeLists.txt";
}

} // namespace

TEST(Licence, EverySourceFileNamesTheApacheLicence) {
    const fs::path root = HYDROSIM_SOURCE_DIR;
    ASSERT_TRUE(fs::exists(root / "LICENSE"));
    std::ifstream licence(root / "LICENSE");
    std::string first;
    while (first.empty() && std::getline(licence, first)) {}
    EXPECT_NE(first.find("Apache License"), std::string::npos) << first;

    std::vector<fs::path> files = {root / "CMakeLists.txt", root / "tools" / "bootstrap", root / "tools" / "sanitize",
                                   root / "tools" / "benchmark", root / ".ci" / "run"};
    for (const char* dir : {"physics", "control", "forces", "model", "input", "run", "report", "mechanism", "suite",
                            "sweep", "apps", "tests", "examples", "cmake"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir))
            if (e.is_regular_file() && isSource(e.path())) files.push_back(e.path());
    ASSERT_GT(files.size(), 150u);
    for (const fs::path& f : files)
        EXPECT_NE(licenceLine(f).find("SPDX-License-Identifier: Apache-2.0"), std::string::npos) << f;
}
