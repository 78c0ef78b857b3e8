// SPDX-License-Identifier: Apache-2.0
// The design documents the code relies on are the repository's own (docs/design/): every
// citation of one in the code, scenarios, tests and docs names a file there, and every quoted
// heading it gives ("docs/design/plant.md "Parameters"") is a heading of that file. No citation
// names a design document by a name the repository does not hold (the upper-case names of the
// notes the design began from).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

bool isCited(const fs::path& p) {
    const std::string ext = p.extension().string(), name = p.filename().string();
    return ext == ".h" || ext == ".cpp" || ext == ".xml" || ext == ".md" || ext == ".urdf" || ext == ".cmake" ||
           name == "CMakeLists.txt";
}

// Every file that may cite a design document.
std::vector<fs::path> citingFiles(const fs::path& root) {
    std::vector<fs::path> files = {root / "README.md", root / "CONTRIBUTING.md", root / "CMakeLists.txt"};
    for (const char* dir : {"physics", "control", "forces", "model", "input", "run", "report", "mechanism", "suite",
                            "sweep", "apps", "python", "tests", "examples", "cmake", "scenarios", "docs", "tools"})
        for (const auto& e : fs::recursive_directory_iterator(root / dir))
            if (e.is_regular_file() && (isCited(e.path()) || e.path().parent_path().filename() == "tools"))
                files.push_back(e.path());
    return files;
}

// The headings of a markdown file, without their #'s.
std::set<std::string> headings(const fs::path& p) {
    std::set<std::string> out;
    std::istringstream in(readAll(p));
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] != '#') continue;
        const std::size_t text = line.find_first_not_of("# ");
        if (text != std::string::npos) out.insert(line.substr(text));
    }
    return out;
}

} // namespace

TEST(DesignCitations, EveryCitationNamesAFileAndHeadingOfDocsDesign) {
    const fs::path root = HYDROSIM_SOURCE_DIR, design = root / "docs" / "design";
    std::map<std::string, std::set<std::string>> pages;
    for (const auto& e : fs::directory_iterator(design))
        if (e.path().extension() == ".md") pages[e.path().filename().string()] = headings(e.path());
    ASSERT_GE(pages.size(), 5u);
    // A citation: design/<page>.md, then (possibly after a link's ')' or a '(') a quoted heading.
    const std::regex citation(R"re(design/([a-z-]+\.md)\)?(?: \(?"([^"\n]+)")?)re");
    std::size_t cited = 0, withHeading = 0;
    for (const fs::path& f : citingFiles(root)) {
        const std::string text = readAll(f);
        for (auto it = std::sregex_iterator(text.begin(), text.end(), citation); it != std::sregex_iterator(); ++it) {
            const std::string page = (*it)[1], heading = (*it)[2];
            ++cited;
            const auto p = pages.find(page);
            if (p == pages.end()) {
                ADD_FAILURE() << f << " cites design/" << page << ", which docs/design/ does not hold";
                continue;
            }
            if (heading.empty()) continue;
            ++withHeading;
            EXPECT_TRUE(p->second.count(heading))
                << f << " cites design/" << page << " \"" << heading << "\", not a heading of docs/design/" << page;
        }
    }
    EXPECT_GT(cited, 100u);
    EXPECT_GT(withHeading, 10u);
}

TEST(DesignCitations, NoDesignDocumentIsNamedOutsideTheRepository) {
    const fs::path root = HYDROSIM_SOURCE_DIR;
    // The notes' upper-case names, as a word (docs/design/plant.md is the repository's own).
    const std::regex outside(
        R"re((^|[^\w/-])(PLANT|CONTROLLERS|MECHANISMS|MECHANISM-CONTROL|CIRCUITS|SIMBODY-NOTES)\.md)re");
    for (const fs::path& f : citingFiles(root)) {
        if (f.filename() == "test_design_citations.cpp") continue;
        const std::string text = readAll(f);
        std::smatch m;
        if (std::regex_search(text, m, outside))
            ADD_FAILURE() << f << " names " << m[2] << ".md, not in the repository";
        EXPECT_EQ(text.find("../shared"), std::string::npos) << f << " names a path outside the repository";
    }
}
