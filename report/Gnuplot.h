// SPDX-License-Identifier: Apache-2.0
#pragma once
// Drawing a picture with gnuplot (Debian's gnuplot-nox) as a child process, shared by the plots of
// results (report/Plots.h) and the pictures of a mechanism's motion (report/MechanismPictures.h).
// Each picture is a script DIR/<stem>.gp, kept beside the image it draws and holding its data
// inline, so `cd DIR && gnuplot <stem>.gp` draws it again. Needs no Simbody.
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>

namespace hydrosim {

// gnuplot is missing or failed, or a picture cannot be drawn from its data; what() names the
// picture and the cause.
class PlotError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A gnuplot single-quoted string literal: gnuplot expands `command` substitution and backslash
// escapes inside double quotes but neither inside single quotes, so a scenario name cannot run a
// command when the script is drawn (here or by a user re-running it). A quote is doubled; control
// characters, which would end the line, become '?'.
std::string gnuplotQuoted(const std::string& s);
// Text for a comment line: no control characters, which could end the comment.
std::string gnuplotComment(std::string s);
// The commands that choose a PNG terminal of width x height pixels, without enhanced text:
// pngcairo where this gnuplot has it, else libgd's png (gnuplot-nox builds without cairo).
std::string pngTerminal(std::size_t width_px, std::size_t height_px);

// Writes dir/<stem>.gp (script, whole), runs gnuplot on it inside dir with the variable outfile set
// to a temporary name (the script must `set output outfile`, with its own default for a user's
// run), and renames that file to dir/<image>, so the image is whole or absent. Throws PlotError
// (naming the image, not dir, which is usually a staging folder), after removing any earlier
// dir/<image>, which would not show these data.
void renderGnuplot(const std::filesystem::path& dir, const std::string& stem, const std::string& image,
                   const std::string& script);

} // namespace hydrosim
