// SPDX-License-Identifier: Apache-2.0
#pragma once
// PNG plots of runs' results, drawn by gnuplot (Debian's gnuplot-nox) as a child process.
// Each plot is a script DIR/<stem>.gp kept beside DIR/<stem>.png. The script holds its data as
// inline data blocks: each plotted timeseries.csv column reduced to its M4 envelope at the PNG's
// pixel width (report/RunEnvelopes.h, built as the run goes), so no peak is lost and the lines look as
// those of the full data, while gnuplot reads a few thousand points instead of every row. The
// script reads no other file: `cd DIR && gnuplot <stem>.gp` draws it again. Axes are in s, mm and
// V (the data blocks are SI, as the CSV files).
#include <hydrosim/report/Gnuplot.h>
#include <hydrosim/report/M4Envelope.h>
#include <hydrosim/report/RunEnvelopes.h>
#include <hydrosim/run/Simulation.h>

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

// The PNGs' size in pixels; the envelopes have one bin per pixel column of the full width.
inline constexpr std::size_t kPlotWidth_px = 1200, kPlotHeight_px = 800;

// One run's data for a plot: its legend title, the name of its timeseries.csv relative to the
// plot's dir (only named in the script's comments), and the envelopes of its columns (built with
// kPlotWidth_px bins).
struct PlotSource {
    std::string title;
    std::string csv;
    const RunEnvelopes& data;
};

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

// Writes dir/<stem>.gp (header + body) and draws it to dir/<stem>.png with renderGnuplot
// (report/Gnuplot.h): the PNG is whole or absent; throws PlotError.
void renderPlot(const std::filesystem::path& dir, const std::string& stem, const std::string& body);

} // namespace hydrosim
