// SPDX-License-Identifier: Apache-2.0
#pragma once
// What both fuzz targets do with their inputs' text: a file read whole (their base scenarios), and
// an input cut into --set lines.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace hydrosim::fuzz {

// The file's bytes; aborts if it cannot be read (a broken build, not a finding).
inline std::string readFile(const std::string& path) {
    std::string t;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) std::abort();
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) t.append(buf, n);
    std::fclose(f);
    return t;
}

// At most 64 lines.
inline std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::size_t begin = 0;
    while (begin <= text.size() && out.size() < 64) {
        const std::size_t end = text.find('\n', begin);
        out.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
        if (end == std::string::npos) break;
        begin = end + 1;
    }
    return out;
}

} // namespace hydrosim::fuzz
