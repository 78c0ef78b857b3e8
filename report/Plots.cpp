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

// The values of a timeseries.csv column (by its name there) in the result's rows.
std::vector<double> columnValues(const PlotSource& src, const std::string& column) {
    const RunResult& r = src.result;
    std::vector<double> v;
    v.reserve(r.rows.size());
    auto fill = [&](auto get) {
        for (const SampleRecord& s : r.rows) v.push_back(get(s));
    };
    if (column == "t") fill([](const SampleRecord& s) { return s.t_s; });
    else if (column == "x1d") fill([](const SampleRecord& s) { return s.ref.x_m; });
    else if (column == "y") fill([](const SampleRecord& s) { return s.y_m; });
    else if (column == "e") fill([](const SampleRecord& s) { return s.error_m; });
    else if (column == "u") fill([](const SampleRecord& s) { return s.command_V; });
    else {
        const auto it = std::find(r.signalNames.begin(), r.signalNames.end(), column);
        if (it == r.signalNames.end()) throw PlotError("cannot plot " + src.csv + ": it has no column " + column);
        const std::size_t k = std::size_t(it - r.signalNames.begin());
        for (std::size_t i = 0; i < r.rows.size(); ++i) v.push_back(r.signalRow(i)[k]);
    }
    return v;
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
    const std::vector<PlotPoint> points = m4Envelope(columnValues(src, "t"), columnValues(src, column), kPlotWidth_px);
    std::string s = "# " + name + ": column " + commentText(column) + " of " + commentText(src.csv) + " against t, " +
                    std::to_string(points.size()) + " of its " + std::to_string(src.result.rows.size()) + " rows\n" +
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

std::vector<PlotPoint> m4Envelope(const std::vector<double>& t, const std::vector<double>& v, std::size_t bins) {
    if (t.size() != v.size()) throw std::invalid_argument("m4Envelope: " + std::to_string(t.size()) + " times but " +
                                                          std::to_string(v.size()) + " values");
    if (bins == 0) throw std::invalid_argument("m4Envelope: no bins");
    std::vector<PlotPoint> out;
    if (t.empty()) return out;
    out.reserve(std::min(t.size(), 4 * bins));
    const double t0 = t.front(), span = t.back() - t.front();
    // Bin of a time: monotone in t (each rounding step is), so bins come in order along the series.
    auto binOf = [&](double ti) {
        if (!(span > 0)) return std::size_t(0);
        const double b = (ti - t0) / span * double(bins);
        return b >= double(bins) ? bins - 1 : b > 0 ? std::size_t(b) : std::size_t(0);
    };
    // A NaN is no extremum, but stays as a bin's first or last sample.
    auto less = [&](std::size_t a, std::size_t b) { return v[a] < v[b] || (std::isnan(v[b]) && !std::isnan(v[a])); };
    std::size_t first = 0, lo = 0, hi = 0, bin = binOf(t[0]);
    auto flush = [&](std::size_t last) {
        std::size_t keep[] = {first, lo, hi, last};
        std::sort(std::begin(keep), std::end(keep));
        for (std::size_t k = 0; k < 4; ++k)
            if (k == 0 || keep[k] != keep[k - 1]) out.push_back({t[keep[k]], v[keep[k]]});
    };
    for (std::size_t i = 1; i < t.size(); ++i) {
        const std::size_t b = binOf(t[i]);
        if (b != bin) {
            flush(i - 1);
            first = lo = hi = i;
            bin = b;
            continue;
        }
        if (less(i, lo)) lo = i;
        if (less(hi, i)) hi = i;
    }
    flush(t.size() - 1);
    return out;
}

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
    writeFilesAtomically(dir, {{script, header(stem) + body}});
    std::string output;
    const int status = runGnuplot(dir, script, tmp, output);
    std::error_code ec;
    const fs::path tmpPath = dir / tmp;
    const bool drawn = status == 0 && fs::file_size(tmpPath, ec) > 0 && !ec;
    if (!drawn) {
        fs::remove(tmpPath, ec);
        fs::remove(dir / png, ec);   // an earlier run's picture would not show these data
        const std::string what = "cannot draw " + (dir / png).string() + ": ";
        if (status == 127) throw PlotError(what + "gnuplot is not installed or not on PATH (Debian package gnuplot-nox)");
        if (status == 126) throw PlotError(what + "cannot enter " + dir.string());
        throw PlotError(what + "gnuplot " + script + (status ? " exited with status " + std::to_string(status) : " wrote no image") +
                        (output.empty() ? "" : ": " + lastLines(output)));
    }
    fs::rename(tmpPath, dir / png);
}

void removePlot(const fs::path& dir, const std::string& stem) {
    std::error_code ec;
    fs::remove(dir / (stem + ".png"), ec);
    fs::remove(dir / (stem + ".gp"), ec);
}

} // namespace hydrosim
