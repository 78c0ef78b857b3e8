// SPDX-License-Identifier: Apache-2.0
// The embedding section of docs/building-and-embedding.md shows examples/boom, which the package test builds and checks
// (tests/check_example.cpp): the shown code must be that example's files, character for character.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace {

std::string slurp(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// The body of the first ```lang block after `heading` in text, or "" if there is none.
std::string fencedBlockAfter(const std::string& text, const std::string& heading, const std::string& lang,
                             std::size_t& from) {
    const std::size_t h = text.find(heading, from);
    if (h == std::string::npos) return "";
    const std::string open = "```" + lang + "\n";
    const std::size_t b = text.find(open, h);
    if (b == std::string::npos) return "";
    const std::size_t e = text.find("```\n", b + open.size());
    if (e == std::string::npos) return "";
    from = e;
    return text.substr(b + open.size(), e - b - open.size());
}

} // namespace

TEST(Readme, EmbeddingSectionShowsTheTestedExampleVerbatim) {
    const std::string readme = slurp(HYDROSIM_SOURCE_DIR "/docs/building-and-embedding.md");
    const std::string heading = "## Embedding the actuator in your own mechanism";
    ASSERT_NE(readme.find(heading), std::string::npos);
    std::size_t at = readme.find(heading);
    const std::string cmake = fencedBlockAfter(readme, heading, "cmake", at);
    const std::string cpp = fencedBlockAfter(readme, "", "cpp", at);
    EXPECT_EQ(cmake, slurp(HYDROSIM_SOURCE_DIR "/examples/boom/CMakeLists.txt"));
    EXPECT_EQ(cpp, slurp(HYDROSIM_SOURCE_DIR "/examples/boom/boom.cpp"));
}
