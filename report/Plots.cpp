#include <hydrosim/report/Plots.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hydrosim {

namespace fs = std::filesystem;

const std::vector<std::string> kEstimateColumns = {"theta1_hat_per_s2", "theta2_hat_per_s", "theta3_hat_per_s"};

namespace {

// A gnuplot single-quoted string literal: gnuplot expands `command` substitution and backslash
// escapes inside double quotes but neither inside single quotes, so a scenario name cannot run a
// command when the script is drawn (here or by a user re-running it). A quote is doubled; control
// characters, which would end the line, become '?'.
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += '\'';
        out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
    }
    return out + "'";
}

// Text for a comment line: no control characters, which could end the comment.
std::string commentText(std::string s) {
    for (char& c : s)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
    return s;
}

// The data block of one run's column: $run<i>_<column>.
std::string blockName(std::size_t run, const std::string& column) {
    std::string name = "$run" + std::to_string(run + 1) + "_";
    for (char c : column) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    return name;
}

// An inline data block `name << EOD`, one "t,value" line per point of the column's M4 envelope,
// after a comment naming the column and its file.
std::string dataBlock(const std::string& name, const PlotSource& src, const std::string& column) {
    const M4Envelope* envelope = src.data.column(column);
    if (!envelope) throw PlotError("cannot plot " + src.csv + ": it has no column " + column);
    const std::vector<PlotPoint> points = envelope->points();
    std::string s = "# " + name + ": column " + commentText(column) + " of " + commentText(src.csv) + " against t, " +
                    std::to_string(points.size()) + " of its " + std::to_string(src.data.rows()) + " rows\n" +
                    name + " << EOD\n";
    s.reserve(s.size() + points.size() * 36 + 4);
    for (const PlotPoint& p : points) {
        appendCsvNumber(s, p.t);  // the very cells of timeseries.csv: finer than a pixel
        s += ',';
        appendCsvNumber(s, p.v);
        s += '\n';
    }
    return s + "EOD\n";
}

// A plot clause of a data block's values against t, times scale ("1e3": m -> mm; "" for none).
std::string curve(const std::string& block, const std::string& scale, const std::string& style, const std::string& title) {
    const std::string y = scale.empty() ? "$2" : scale + "*$2";
    return block + " using 1:(" + y + ") with lines " + style + " title " + quoted(title);
}

// Stacked panels share the left margin so their time axes line up.
std::string multiplot(const std::string& title, std::size_t panels) {
    return "set multiplot layout " + std::to_string(panels) + ",1 title " + quoted(title) + "\nset lmargin 12\n";
}

std::string xlabelIfLast(std::size_t i, std::size_t n) { return i + 1 == n ? "set xlabel \"t (s)\"\n" : "unset xlabel\n"; }

std::string header(const std::string& stem) {
    const std::string size = std::to_string(kPlotWidth_px) + "," + std::to_string(kPlotHeight_px);
    return "# hydrosim: " + stem + ".png. Its data are the inline blocks below, each an M4 envelope (first/min/max/last\n"
           "# sample per pixel column, " + std::to_string(kPlotWidth_px) + " columns over the run's time) of the timeseries.csv column it\n"
           "# names: every peak of the full data, in its SI units, plotted in s, mm, V.\n"
           "# Draw it again with `gnuplot " + stem + ".gp` in this directory; it reads no other file.\n"
           "if (!exists(\"outfile\")) outfile = " + quoted(stem + ".png") + "\n"
           "# gnuplot-nox builds without cairo offer only the libgd png terminal.\n"
           "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
           "    set terminal pngcairo size " + size + " noenhanced\n"
           "} else {\n"
           "    set terminal png size " + size + " noenhanced\n"
           "}\n"
           "set output outfile\n"
           "set datafile separator \",\"\n"
           "set grid\n"
           "set key top right opaque\n";
}

// Runs `gnuplot -e "outfile='<png>'" <script>` with dir as its working directory and returns its
// exit status; its stdout and stderr are collected into output.
int runGnuplot(const fs::path& dir, const std::string& script, const std::string& png, std::string& output) {
    // Everything the child needs is built before fork: after it only async-signal-safe calls.
    const std::string dirText = dir.string(), outArg = "outfile='" + png + "'";
    const char* const argv[] = {"gnuplot", "-e", outArg.c_str(), script.c_str(), nullptr};
    int pipeFd[2];
    if (::pipe(pipeFd) != 0) throw PlotError(std::string("cannot create a pipe for gnuplot: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(pipeFd[0]);
        ::close(pipeFd[1]);
        throw PlotError(std::string("cannot start gnuplot: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::dup2(pipeFd[1], STDOUT_FILENO);
        ::dup2(pipeFd[1], STDERR_FILENO);
        ::close(pipeFd[0]);
        ::close(pipeFd[1]);
        const int devNull = ::open("/dev/null", O_RDONLY);
        if (devNull >= 0) ::dup2(devNull, STDIN_FILENO);
        if (::chdir(dirText.c_str()) != 0) ::_exit(126);
        ::execvp("gnuplot", const_cast<char* const*>(argv));
        ::_exit(127);   // the shell's "command not found"
    }
    ::close(pipeFd[1]);
    char buf[4096];
    for (;;) {
        const ssize_t n = ::read(pipeFd[0], buf, sizeof buf);
        if (n > 0) output.append(buf, std::size_t(n));
        else if (n == 0 || errno != EINTR) break;
    }
    ::close(pipeFd[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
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
    for (std::size_t i = lines.size() > 3 ? lines.size() - 3 : 0; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
    return out;
}

} // namespace

std::string runPlotScript(const std::string& title, const PlotSource& run) {
    const std::string e = blockName(0, "e"), u = blockName(0, "u");
    return dataBlock(e, run, "e") + dataBlock(u, run, "u") + multiplot(title, 2) +
           "set ylabel \"error e (mm)\"\n" + xlabelIfLast(0, 2) +
           "plot " + curve(e, "1e3", "lc 1", "e = y - x1d") + "\n"
           "set ylabel \"command u (V)\"\n" + xlabelIfLast(1, 2) +
           "plot " + curve(u, "", "lc 2", "u (saturated)") + "\n"
           "unset multiplot\n";
}

std::string trackingPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    std::string blocks, s = multiplot(title, runs.size()) + "set ylabel \"position (mm)\"\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string x1d = blockName(i, "x1d"), y = blockName(i, "y");
        blocks += dataBlock(x1d, runs[i], "x1d") + dataBlock(y, runs[i], "y");
        s += xlabelIfLast(i, runs.size()) + "plot " + curve(x1d, "1e3", "dt 2 lc \"black\"", "x1d") + ", \\\n     " +
             curve(y, "1e3", "lc " + std::to_string(i + 1), "y, " + runs[i].title) + "\n";
    }
    return blocks + s + "unset multiplot\n";
}

std::string errorsPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    std::string blocks, s = "set title " + quoted(title) + "\nset xlabel \"t (s)\"\nset ylabel \"error e = y - x1d (mm)\"\nplot ";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string e = blockName(i, "e");
        blocks += dataBlock(e, runs[i], "e");
        s += (i ? ", \\\n     " : "") + curve(e, "1e3", "lc " + std::to_string(i + 1), runs[i].title);
    }
    return blocks + s + "\n";
}

std::string inputsPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    // One y range for all panels (the largest |u|; each envelope keeps its run's extremes), so the
    // panels compare at a glance.
    std::string blocks, s = "u_max = 0\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string u = blockName(i, "u");
        blocks += dataBlock(u, runs[i], "u");
        s += "stats " + u + " using (abs($2)) nooutput\nu_max = (STATS_max > u_max) ? STATS_max : u_max\n";
    }
    s += "if (u_max <= 0) u_max = 1\n" + multiplot(title, runs.size()) +
         "set yrange [-1.05*u_max:1.05*u_max]\nset ylabel \"command u (V)\"\n";
    for (std::size_t i = 0; i < runs.size(); ++i)
        s += xlabelIfLast(i, runs.size()) + "plot " + curve(blockName(i, "u"), "", "lc " + std::to_string(i + 1), runs[i].title) + "\n";
    return blocks + s + "unset multiplot\n";
}

std::string estimatesPlotScript(const std::string& title, const PlotSource& run) {
    const char* labels[] = {"theta1 estimate (1/s^2)", "theta2 estimate (1/s)", "theta3 estimate (1/s)"};
    // Estimates near their bounds move in the 7th digit: %g's 6 digits would repeat tick labels.
    std::string blocks, s = multiplot(title, 3) + "set format y \"%.7g\"\n";
    for (std::size_t i = 0; i < 3; ++i) {
        const std::string theta = blockName(0, kEstimateColumns[i]);
        blocks += dataBlock(theta, run, kEstimateColumns[i]);
        s += "set ylabel " + quoted(labels[i]) + "\n" + xlabelIfLast(i, 3) + "plot " +
             curve(theta, "", "lc " + std::to_string(i + 1), kEstimateColumns[i] + ", " + run.title) + "\n";
    }
    return blocks + s + "unset multiplot\n";
}

void renderPlot(const fs::path& dir, const std::string& stem, const std::string& body) {
    const std::string script = stem + ".gp", png = stem + ".png";
    const std::string tmp = "." + png + ".tmp" + std::to_string(::getpid());
    try {
        writeTextFile(dir / script, header(stem) + body);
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
        fs::remove(dir / png, ec);   // an earlier run's picture would not show these data
        const std::string what = "cannot draw " + png + ": ";
        if (status == 127) throw PlotError(what + "gnuplot is not installed or not on PATH (Debian package gnuplot-nox)");
        if (status == 126) throw PlotError(what + "gnuplot cannot enter the output folder");
        throw PlotError(what + "gnuplot " + script + (status ? " exited with status " + std::to_string(status) : " wrote no image") +
                        (output.empty() ? "" : ": " + lastLines(output)));
    }
    fs::rename(tmpPath, dir / png);
}

} // namespace hydrosim
