#pragma once
// PNG plots of timeseries.csv files, drawn by gnuplot (Debian's gnuplot-nox) as a child process.
// Each plot is a script DIR/<stem>.gp kept beside DIR/<stem>.png, reading the CSV files by relative
// path and their columns by name, so `cd DIR && gnuplot <stem>.gp` draws it again. Axes are in
// s, mm and V (the CSV files are SI).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace hydrosim {

// gnuplot is missing or failed; what() names the plot and the cause.
class PlotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// One run's data for a plot: its legend title and its timeseries.csv relative to the plot's dir.
struct PlotSource {
    std::string title;
    std::string csv;
};

// The scripts' bodies (everything after the terminal and output settings, which renderPlot adds).
// run.png: error (mm) and command (V) vs t, two panels.
std::string runPlotScript(const std::string& title, const PlotSource& run);
// tracking.png: one panel per run with x1d and y (mm).
std::string trackingPlotScript(const std::string& title, const std::vector<PlotSource>& runs);
// errors.png: e (mm) of every run in one panel, to compare them.
std::string errorsPlotScript(const std::string& title, const std::vector<PlotSource>& runs);
// inputs.png: one panel per run with u (V), on a common range.
std::string inputsPlotScript(const std::string& title, const std::vector<PlotSource>& runs);
// estimates.png: OFALuGre's three parameter estimates, stacked panels.
std::string estimatesPlotScript(const std::string& title, const PlotSource& run);
// The estimate columns estimatesPlotScript reads.
extern const std::vector<std::string> kEstimateColumns;

// Writes dir/<stem>.gp (header + body), runs gnuplot on it inside dir to a temporary PNG and
// renames that to dir/<stem>.png, so the PNG is whole or absent. Throws PlotError, after removing
// any earlier dir/<stem>.png.
void renderPlot(const std::filesystem::path& dir, const std::string& stem, const std::string& body);

// Removes dir/<stem>.png and .gp, left by an earlier run, of a plot that is not drawn this time.
void removePlot(const std::filesystem::path& dir, const std::string& stem);

} // namespace hydrosim
