// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/Plots.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hydrosim {

namespace fs = std::filesystem;

const std::vector<std::string> kEstimateColumns = {"theta1_hat_per_s2", "theta2_hat_per_s", "theta3_hat_per_s"};

namespace {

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
    std::string s = "# " + name + ": column " + gnuplotComment(column) + " of " + gnuplotComment(src.csv) +
                    " against t, " + std::to_string(points.size()) + " of its " + std::to_string(src.data.rows()) +
                    " rows\n" + name + " << EOD\n";
    s.reserve(s.size() + points.size() * 36 + 4);
    for (const PlotPoint& p : points) {
        appendCsvNumber(s, p.t); // the very cells of timeseries.csv: finer than a pixel
        s += ',';
        appendCsvNumber(s, p.v);
        s += '\n';
    }
    return s + "EOD\n";
}

// A plot clause of a data block's values against t, times scale ("1e3": m -> mm; "" for none).
std::string curve(const std::string& block, const std::string& scale, const std::string& style,
                  const std::string& title) {
    const std::string y = scale.empty() ? "$2" : scale + "*$2";
    return block + " using 1:(" + y + ") with lines " + style + " title " + gnuplotQuoted(title);
}

// Stacked panels share the left margin so their time axes line up.
std::string multiplot(const std::string& title, std::size_t panels) {
    return "set multiplot layout " + std::to_string(panels) + ",1 title " + gnuplotQuoted(title) + "\nset lmargin 12\n";
}

std::string xlabelIfLast(std::size_t i, std::size_t n) {
    return i + 1 == n ? "set xlabel \"t (s)\"\n" : "unset xlabel\n";
}

std::string header(const std::string& stem) {
    return "# hydrosim: " + stem +
           ".png. Its data are the inline blocks below, each an M4 envelope (first/min/max/last\n"
           "# sample per pixel column, " +
           std::to_string(kPlotWidth_px) +
           " columns over the run's time) of the timeseries.csv column it\n"
           "# names: every peak of the full data, in its SI units, plotted in s, mm, V.\n"
           "# Draw it again with `gnuplot " +
           stem +
           ".gp` in this directory; it reads no other file.\n"
           "if (!exists(\"outfile\")) outfile = " +
           gnuplotQuoted(stem + ".png") + "\n" + pngTerminal(kPlotWidth_px, kPlotHeight_px) +
           "set output outfile\n"
           "set datafile separator \",\"\n"
           "set grid\n"
           "set key top right opaque\n";
}

} // namespace

std::string runPlotScript(const std::string& title, const PlotSource& run) {
    const std::string e = blockName(0, "e"), u = blockName(0, "u");
    return dataBlock(e, run, "e") + dataBlock(u, run, "u") + multiplot(title, 2) + "set ylabel \"error e (mm)\"\n" +
           xlabelIfLast(0, 2) + "plot " + curve(e, "1e3", "lc 1", "e = y - x1d") +
           "\n"
           "set ylabel \"command u (V)\"\n" +
           xlabelIfLast(1, 2) + "plot " + curve(u, "", "lc 2", "u (saturated)") +
           "\n"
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
    // One panel per controller, each on its own scale (as the paper's Fig. 6 and 10): on one axis
    // PI's 0.7 mm would flatten OFALuGre's 11 um into the zero line.
    std::string blocks, s = multiplot(title, runs.size()) + "set ylabel \"e = y - x1d (mm)\"\n";
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const std::string e = blockName(i, "e");
        blocks += dataBlock(e, runs[i], "e");
        s += xlabelIfLast(i, runs.size()) + "plot " + curve(e, "1e3", "lc " + std::to_string(i + 1), runs[i].title) +
             "\n";
    }
    return blocks + s + "unset multiplot\n";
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
        s += xlabelIfLast(i, runs.size()) + "plot " +
             curve(blockName(i, "u"), "", "lc " + std::to_string(i + 1), runs[i].title) + "\n";
    return blocks + s + "unset multiplot\n";
}

std::string estimatesPlotScript(const std::string& title, const PlotSource& run) {
    const char* labels[] = {"theta1 estimate (1/s^2)", "theta2 estimate (1/s)", "theta3 estimate (1/s)"};
    // Estimates near their bounds move in the 7th digit: %g's 6 digits would repeat tick labels.
    std::string blocks, s = multiplot(title, 3) + "set format y \"%.7g\"\n";
    for (std::size_t i = 0; i < 3; ++i) {
        const std::string theta = blockName(0, kEstimateColumns[i]);
        blocks += dataBlock(theta, run, kEstimateColumns[i]);
        s += "set ylabel " + gnuplotQuoted(labels[i]) + "\n" + xlabelIfLast(i, 3) + "plot " +
             curve(theta, "", "lc " + std::to_string(i + 1), kEstimateColumns[i] + ", " + run.title) + "\n";
    }
    return blocks + s + "unset multiplot\n";
}

void renderPlot(const fs::path& dir, const std::string& stem, const std::string& body) {
    renderGnuplot(dir, stem, stem + ".png", header(stem) + body);
}

} // namespace hydrosim
