// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/Gnuplot.h>

#include <hydrosim/report/ChildProcess.h>
#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <stdexcept>
#include <unistd.h>
#include <vector>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

bool isControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

// Runs `gnuplot -e "outfile='<image>'" <script>` with dir as its working directory and returns its
// exit status; its stdout and stderr are collected into output.
int runGnuplot(const fs::path& dir, const std::string& script, const std::string& image, std::string& output) {
    try {
        return runProgram({"gnuplot", "-e", "outfile='" + image + "'", script}, dir, output);
    } catch (const std::runtime_error& e) {
        throw PlotError(e.what());
    }
}

// The last few lines of gnuplot's messages, on one line, for an error message.
std::string lastLines(const std::string& text) {
    std::vector<std::string> lines;
    std::size_t begin = 0;
    while (begin < text.size()) {
        const std::size_t end = std::min(text.find('\n', begin), text.size());
        if (text.find_first_not_of(" \t", begin) < end) lines.push_back(text.substr(begin, end - begin));
        begin = end + 1;
    }
    std::string out;
    for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i)
        out += (out.empty() ? "" : " | ") + lines[i];
    return out;
}

} // namespace

std::string gnuplotQuoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += '\'';
        out += isControl(c) ? '?' : c;
    }
    return out + "'";
}

std::string gnuplotComment(std::string s) {
    for (char& c : s)
        if (isControl(c)) c = '?';
    return s;
}

std::string pngTerminal(std::size_t width_px, std::size_t height_px) {
    const std::string size = std::to_string(width_px) + "," + std::to_string(height_px);
    return "# gnuplot-nox builds without cairo offer only the libgd png terminal.\n"
           "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
           "    set terminal pngcairo size " +
           size +
           " noenhanced\n"
           "} else {\n"
           "    set terminal png size " +
           size +
           " noenhanced\n"
           "}\n";
}

void renderGnuplot(const fs::path& dir, const std::string& stem, const std::string& image, const std::string& text) {
    const std::string script = stem + ".gp";
    const std::string tmp = "." + image + ".tmp" + std::to_string(::getpid());
    try {
        writeTextFile(dir / script, text);
    } catch (const OutputError& e) {
        throw PlotError(e.what());
    }
    std::string output;
    const int status = runGnuplot(dir, script, tmp, output);
    std::error_code ec;
    const fs::path tmpPath = dir / tmp;
    const bool drawn = status == 0 && fs::file_size(tmpPath, ec) > 0 && !ec;
    if (!drawn) {
        fs::remove(tmpPath, ec);
        fs::remove(dir / image, ec); // an earlier run's picture would not show these data
        const std::string what = "cannot draw " + image + ": ";
        if (status == 127)
            throw PlotError(what + "gnuplot is not installed or not on PATH (Debian package gnuplot-nox)");
        if (status == 126) throw PlotError(what + "gnuplot cannot enter the output folder");
        throw PlotError(what + "gnuplot " + script +
                        (status ? " exited with status " + std::to_string(status) : " wrote no image") +
                        (output.empty() ? "" : ": " + lastLines(output)));
    }
    fs::rename(tmpPath, dir / image);
}

} // namespace hydrosim
