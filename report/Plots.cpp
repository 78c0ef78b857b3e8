#include <hydrosim/report/Plots.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hydrosim {

namespace fs = std::filesystem;

const std::vector<std::string> kEstimateColumns = {"theta1_hat_per_s2", "theta2_hat_per_s", "theta3_hat_per_s"};

namespace {

// A gnuplot double-quoted string literal.
std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// A plot clause of one CSV column against t, times scale ("1e3": m -> mm; "" for none).
std::string curve(const PlotSource& src, const std::string& column, const std::string& scale,
                  const std::string& style, const std::string& title) {
    std::string y = "column(" + quoted(column) + ")";
    if (!scale.empty()) y = scale + "*" + y;
    return quoted(src.csv) + " using (column(\"t\")):(" + y + ") with lines " + style + " title " + quoted(title);
}

// Stacked panels share the left margin so their time axes line up.
std::string multiplot(const std::string& title, std::size_t panels) {
    return "set multiplot layout " + std::to_string(panels) + ",1 title " + quoted(title) + "\nset lmargin 12\n";
}

std::string xlabelIfLast(std::size_t i, std::size_t n) { return i + 1 == n ? "set xlabel \"t (s)\"\n" : "unset xlabel\n"; }

std::string header(const std::string& stem) {
    return "# hydrosim: " + stem + ".png from the timeseries.csv files named below (SI columns, plotted in s, mm, V).\n"
           "# Draw it again with `gnuplot " + stem + ".gp` in this directory.\n"
           "if (!exists(\"outfile\")) outfile = " + quoted(stem + ".png") + "\n"
           "# gnuplot-nox builds without cairo offer only the libgd png terminal.\n"
           "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
           "    set terminal pngcairo size 1200,800 noenhanced\n"
           "} else {\n"
           "    set terminal png size 1200,800 noenhanced\n"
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
    return multiplot(title, 2) +
           "set ylabel \"error e (mm)\"\n" + xlabelIfLast(0, 2) +
           "plot " + curve(run, "e", "1e3", "lc 1", "e = y - x1d") + "\n"
           "set ylabel \"command u (V)\"\n" + xlabelIfLast(1, 2) +
           "plot " + curve(run, "u", "", "lc 2", "u (saturated)") + "\n"
           "unset multiplot\n";
}

std::string trackingPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    std::string s = multiplot(title, runs.size()) + "set ylabel \"position (mm)\"\n";
    for (std::size_t i = 0; i < runs.size(); ++i)
        s += xlabelIfLast(i, runs.size()) + "plot " + curve(runs[i], "x1d", "1e3", "dt 2 lc \"black\"", "x1d") + ", \\\n     " +
             curve(runs[i], "y", "1e3", "lc " + std::to_string(i + 1), "y, " + runs[i].title) + "\n";
    return s + "unset multiplot\n";
}

std::string errorsPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    std::string s = "set title " + quoted(title) + "\nset xlabel \"t (s)\"\nset ylabel \"error e = y - x1d (mm)\"\nplot ";
    for (std::size_t i = 0; i < runs.size(); ++i)
        s += (i ? ", \\\n     " : "") + curve(runs[i], "e", "1e3", "lc " + std::to_string(i + 1), runs[i].title);
    return s + "\n";
}

std::string inputsPlotScript(const std::string& title, const std::vector<PlotSource>& runs) {
    // One y range for all panels (the largest |u|), so the panels compare at a glance.
    std::string s = "u_max = 0\n";
    for (const auto& r : runs)
        s += "stats " + quoted(r.csv) + " using (abs(column(\"u\"))) nooutput\nu_max = (STATS_max > u_max) ? STATS_max : u_max\n";
    s += "if (u_max <= 0) u_max = 1\n" + multiplot(title, runs.size()) +
         "set yrange [-1.05*u_max:1.05*u_max]\nset ylabel \"command u (V)\"\n";
    for (std::size_t i = 0; i < runs.size(); ++i)
        s += xlabelIfLast(i, runs.size()) + "plot " + curve(runs[i], "u", "", "lc " + std::to_string(i + 1), runs[i].title) + "\n";
    return s + "unset multiplot\n";
}

std::string estimatesPlotScript(const std::string& title, const PlotSource& run) {
    const char* labels[] = {"theta1 estimate (1/s^2)", "theta2 estimate (1/s)", "theta3 estimate (1/s)"};
    // Estimates near their bounds move in the 7th digit: %g's 6 digits would repeat tick labels.
    std::string s = multiplot(title, 3) + "set format y \"%.7g\"\n";
    for (std::size_t i = 0; i < 3; ++i)
        s += "set ylabel " + quoted(labels[i]) + "\n" + xlabelIfLast(i, 3) + "plot " +
             curve(run, kEstimateColumns[i], "", "lc " + std::to_string(i + 1), kEstimateColumns[i] + ", " + run.title) + "\n";
    return s + "unset multiplot\n";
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
