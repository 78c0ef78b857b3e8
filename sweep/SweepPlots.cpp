// SPDX-License-Identifier: Apache-2.0
// A sweep's plots from its loaded folder, each a PNG with the gnuplot script that draws it: the
// boxplots of Me and mu per controller, theta_hat against the true theta, and a scatter per parameter
// that varies.
#include <hydrosim/sweep/SweepInternal.h>

#include <hydrosim/report/Gnuplot.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace hydrosim {

namespace fs = std::filesystem;
using namespace sweep_internal;

namespace {

std::string plotHeader(const std::string& stem, std::size_t w, std::size_t h) {
    return "# hydrosim sweep: " + stem +
           ".png, its data the inline blocks below (from sweep.csv).\n"
           "# Draw it again with `gnuplot " +
           stem +
           ".gp` in this directory; it reads no other file.\n"
           "if (!exists(\"outfile\")) outfile = " +
           gnuplotQuoted(stem + ".png") + "\n" + pngTerminal(w, h) + "set output outfile\nset grid\n";
}

std::string safeStem(const std::string& s) {
    std::string out;
    for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
    return out;
}

// theta_hat at the end against the true theta, one panel per component, a colour per adaptive
// controller, with the line theta_hat = theta.
std::string thetaScript(const Loaded& l, const std::string& stem) {
    static const char* const labels[3] = {"theta1 = sigma0/M (1/s^2)", "theta2 = sigma1/M (1/s)",
                                          "theta3 = sigma2/M (1/s)"};
    std::string blocks;
    std::vector<std::size_t> adaptive;
    for (std::size_t c = 0; c < l.controllers.size(); ++c) {
        const auto pairs = thetaPairs(l, c);
        if (pairs[0].empty()) continue;
        adaptive.push_back(c);
        for (std::size_t k = 0; k < 3; ++k) {
            blocks += "$c" + std::to_string(c) + "k" + std::to_string(k) + " << EOD\n";
            for (const auto& [a, b] : pairs[k]) blocks += number(a) + " " + number(b) + "\n";
            blocks += "EOD\n";
        }
    }
    if (adaptive.empty()) return "";
    std::string s =
        plotHeader(stem, 1500, 500) + blocks + "set multiplot layout 1,3 title " +
        gnuplotQuoted(l.plan.at("name").get<std::string>() + ": theta_hat at the end against the plant's theta") + "\n";
    for (std::size_t k = 0; k < 3; ++k) {
        s += "set xlabel " + gnuplotQuoted("true " + std::string(labels[k])) + "\nset ylabel " +
             gnuplotQuoted("theta_hat at the end") + "\nplot x with lines dt 2 lc rgb 'gray' title 'theta_hat = theta'";
        for (std::size_t c : adaptive)
            s += ", $c" + std::to_string(c) + "k" + std::to_string(k) + " using 1:2 with points pt 7 ps 0.6 lc " +
                 std::to_string(c + 1) + " title " + gnuplotQuoted(l.controllers[c]);
        s += "\n";
    }
    return s + "unset multiplot\n";
}

std::string boxplotScript(const Loaded& l, const IndexEntry& index, const std::string& stem) {
    const std::string label = indexAxisLabel(index);
    const std::vector<std::vector<double>> v = indexValues(l, index.key);
    std::string blocks, xtics, plot;
    bool allPositive = true;
    for (std::size_t c = 0; c < v.size(); ++c) {
        blocks += "$c" + std::to_string(c) + " << EOD\n";
        for (double x : v[c]) {
            blocks += number(x) + "\n";
            allPositive = allPositive && x > 0;
        }
        blocks += "EOD\n";
        xtics += (c ? ", " : "") + gnuplotQuoted(l.controllers[c]) + " " + std::to_string(c + 1);
        if (!v[c].empty())
            plot += std::string(plot.empty() ? "plot " : ", ") + "$c" + std::to_string(c) + " using (" +
                    std::to_string(c + 1) + "):1 lc " + std::to_string(c + 1) + " notitle";
    }
    if (plot.empty()) return "";
    return plotHeader(stem, 900, 600) + blocks + "set title " +
           gnuplotQuoted(l.plan.at("name").get<std::string>() + ": " + label + " per controller over the samples") +
           "\nset style fill solid 0.25 border -1\nset style boxplot outliers pointtype 7\n"
           "set style data boxplot\nset xtics (" +
           xtics + ")\nset xrange [0.5:" + std::to_string(v.size()) + ".5]\n" +
           (allPositive ? "set logscale y\n" : "") + "set ylabel " + gnuplotQuoted(label) + "\n" + plot + "\n";
}

std::string scatterScript(const Loaded& l, std::size_t k, const std::string& stem) {
    std::string blocks;
    bool any = false;
    double lowest = INFINITY, highest = -INFINITY; // a parameter held at one value has nothing to show
    bool positive[kIndexCount] = {true, true, true, true, true}; // a logarithmic axis for Me, mu, sigma if so
    for (std::size_t c = 0; c < l.controllers.size(); ++c) {
        blocks += "$c" + std::to_string(c) + " << EOD\n";
        for (const auto& [i, s] : l.results) {
            const Json& v = s.at("values")[k];
            const Json& r = s.at("runs")[c];
            if (v.at("si").is_null() || r.at("status") != "ok") continue;
            const double x0 = v.at("si").get<double>();
            lowest = std::min(lowest, x0);
            highest = std::max(highest, x0);
            blocks += number(x0);
            for (std::size_t ix = 0; ix < kIndexCount; ++ix) {
                const double x = r.at(kIndexKeys[ix]).get<double>();
                blocks += " " + number(x);
                positive[ix] = positive[ix] && x > 0;
            }
            blocks += "\n";
            any = true;
        }
        blocks += "EOD\n";
    }
    if (!any || !(highest > lowest)) return "";
    std::string s = plotHeader(stem, 1200, 1000) + blocks + "set multiplot layout 3,2 title " +
                    gnuplotQuoted(l.plan.at("name").get<std::string>() + ": indexes against " + l.paths[k]) + "\n" +
                    "set xlabel " + gnuplotQuoted(l.paths[k] + " (SI)") + "\n";
    for (std::size_t ix = 0; ix < 5; ++ix) {
        s += std::string(ix < 3 && positive[ix] ? "set logscale y\n" : "unset logscale y\n") + "set ylabel " +
             gnuplotQuoted(indexAxisLabel(kIndexTable[ix])) + "\nplot ";
        for (std::size_t c = 0; c < l.controllers.size(); ++c)
            s += std::string(c ? ", " : "") + "$c" + std::to_string(c) + " using 1:" + std::to_string(ix + 2) +
                 " with points pt 7 ps 0.6 lc " + std::to_string(c + 1) + " title " + gnuplotQuoted(l.controllers[c]);
        s += "\n";
    }
    return s + "unset multiplot\n";
}

} // namespace

std::vector<std::string> sweep_internal::drawSweepPlots(const fs::path& dir, const Loaded& l) {
    std::vector<std::string> plots;
    auto draw = [&](const std::string& stem, const std::string& script) {
        if (script.empty()) return;
        renderGnuplot(dir, stem, stem + ".png", script);
        plots.push_back(stem + ".png");
    };
    draw("boxplot_Me", boxplotScript(l, kIndexTable[0], "boxplot_Me"));
    draw("boxplot_mu", boxplotScript(l, kIndexTable[1], "boxplot_mu"));
    draw("theta_against_true", thetaScript(l, "theta_against_true"));
    for (std::size_t k = 0; k < l.paths.size(); ++k) {
        const std::string stem = "scatter_" + safeStem(l.paths[k]);
        draw(stem, scatterScript(l, k, stem));
    }
    return plots;
}

} // namespace hydrosim
