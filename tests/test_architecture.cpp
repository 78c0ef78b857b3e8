// SPDX-License-Identifier: Apache-2.0
// The layers of docs/architecture.md: each folder includes only the layers below it, and the
// Simbody-free layers (physics, control, spec) include no Simbody header, so a controller can be
// built for a rig without Simbody.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

TEST(Architecture, EveryLayerIncludesOnlyTheLayersBelowIt) {
    const std::map<std::string, std::set<std::string>> allowed = {
        {"physics", {"physics"}},
        {"control", {"control", "physics"}},
        {"forces", {"forces", "physics", "config.h"}},
        {"model", {"model", "forces", "control", "physics"}},
        {"input", {"input", "control", "physics"}},
        {"mechanism", {"mechanism", "report", "run", "model", "forces", "input", "control", "physics"}},
        {"run", {"run", "model", "input", "forces", "control", "physics"}},
        {"report", {"report", "run", "model", "input", "forces", "control", "physics"}},
        {"suite", {"suite", "mechanism", "report", "run", "model", "input", "forces", "control", "physics"}},
        {"sweep", {"sweep", "mechanism", "report", "run", "model", "input", "forces", "control", "physics"}},
        {"apps",
         {"hydrosim.h", "suite", "sweep", "report", "run", "mechanism", "model", "input", "forces", "control",
          "physics"}},
    };
    const std::set<std::string> simbodyFree = {"physics", "control", "input"};
    const std::regex include(R"(^\s*#\s*include\s*<(hydrosim/([^/>]+)|Simbody\.h|SimTK[^>]*)[^>]*>)");
    int files = 0;
    for (const auto& [layer, deps] : allowed) {
        for (const auto& entry : fs::recursive_directory_iterator(fs::path(HYDROSIM_SOURCE_DIR) / layer)) {
            const std::string ext = entry.path().extension().string();
            if (ext != ".h" && ext != ".cpp") continue;
            ++files;
            std::ifstream in(entry.path());
            std::string line;
            for (int n = 1; std::getline(in, line); ++n) {
                std::smatch m;
                if (!std::regex_search(line, m, include)) continue;
                const std::string where = entry.path().string() + ":" + std::to_string(n) + ": " + line;
                if (m[2].matched) {
                    EXPECT_TRUE(deps.count(m[2].str()))
                        << where << "  (" << layer << " may include only layers below it)";
                    EXPECT_FALSE(simbodyFree.count(layer) && m[2].str() == "forces") << where;
                } else {
                    EXPECT_FALSE(simbodyFree.count(layer)) << where << "  (" << layer << " must not need Simbody)";
                }
            }
        }
    }
    EXPECT_GT(files, 40);
}
