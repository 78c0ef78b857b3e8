# SPDX-License-Identifier: Apache-2.0
# Outputs of runs: files, plots, the four-controller comparison and the paper's tables.
hydrosim_layer(report
  SOURCES
    OutputFiles.cpp
    CsvWriter.cpp
    TimeseriesWriter.cpp
    OutputSet.cpp
    M4Envelope.cpp
    RunEnvelopes.cpp
    ChildProcess.cpp
    Gnuplot.cpp
    Plots.cpp
    MechanismPictures.cpp
    Comparison.cpp
  PUBLIC hydrosim::run hydrosim::input nlohmann_json::nlohmann_json)
