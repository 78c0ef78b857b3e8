// SPDX-License-Identifier: Apache-2.0
#pragma once
// Another program run to its end (gnuplot for the plots, sbatch for a sweep's Slurm array):
// argv[0] found on PATH, started in a working directory with stdin from /dev/null, its stdout and
// stderr collected. No shell: arguments go to it as they are.
#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

// Its exit status: 0..255 as it exited, 126 if it could not enter dir, 127 if it could not be
// started (not found), 128 + N if signal N ended it. std::runtime_error if no child could be made.
int runProgram(const std::vector<std::string>& argv, const std::filesystem::path& dir, std::string& output);

} // namespace hydrosim
