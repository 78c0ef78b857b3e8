#pragma once
// PNG plots of runs' results, drawn by gnuplot (Debian's gnuplot-nox) as a child process.
// Each plot is a script DIR/<stem>.gp kept beside DIR/<stem>.png. The script holds its data as
// inline data blocks: each plotted timeseries.csv column reduced, from the in-memory RunResult, to
// its M4 envelope at the PNG's pixel width (m4Envelope), so no peak is lost and the lines look as
// those of the full data, while gnuplot reads a few thousand points instead of every row. The
// script reads no other file: `cd DIR && gnuplot <stem>.gp` draws it again. Axes are in s, mm and
// V (the data blocks are SI, as the CSV files).
#include <hydrosim/run/Simulation.h>

#include <cstddef>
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

// The PNGs' size in pixels; the envelopes have one bin per pixel column of the full width.
inline constexpr std::size_t kPlotWidth_px = 1200, kPlotHeight_px = 800;

// One run's data for a plot: its legend title, the name of its timeseries.csv relative to the
// plot's dir (only named in the script's comments), and the result whose rows are plotted.
struct PlotSource {
    std::string title;
    std::string csv;
    const RunResult& result;
};

struct PlotPoint {
    double t, v;
};

// The M4 envelope of the series (t[i], v[i]), t non-decreasing: [t.front(), t.back()] split into
// `bins` equal bins, and of the samples in each bin its first, its min, its max and its last
// (the earliest sample of equal values), each sample once, in time order. So at most 4*bins points,
// each a sample of the series unchanged; a line through them drawn at most `bins` pixels wide
// looks as the full series' does, every peak included. Throws std::invalid_argument if the sizes
// differ or bins is 0.
std::vector<PlotPoint> m4Envelope(const std::vector<double>& t, const std::vector<double>& v, std::size_t bins);

// The scripts' bodies: the data blocks, then the plot commands (renderPlot adds the header with
// the terminal and output settings). Each throws PlotError if a run has no such column.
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
// The estimate columns (RunResult::signalNames) estimatesPlotScript plots.
extern const std::vector<std::string> kEstimateColumns;

// Writes dir/<stem>.gp (header + body), runs gnuplot on it inside dir to a temporary PNG and
// renames that to dir/<stem>.png, so the PNG is whole or absent. Throws PlotError, after removing
// any earlier dir/<stem>.png.
void renderPlot(const std::filesystem::path& dir, const std::string& stem, const std::string& body);

// Removes dir/<stem>.png and .gp, left by an earlier run, of a plot that is not drawn this time.
void removePlot(const std::filesystem::path& dir, const std::string& stem);

} // namespace hydrosim
