# SPDX-License-Identifier: Apache-2.0
# Outputs of runs, the bench's and any mechanism's: files, summaries, plots and pictures, the
# bench's four-controller comparison and the paper's tables.
hydrosim_layer(report
  SOURCES
    OutputFiles.cpp
    RunSummary.cpp
    CsvWriter.cpp
    TimeseriesWriter.cpp
    OutputSet.cpp
    M4Envelope.cpp
    RunEnvelopes.cpp
    ChildProcess.cpp
    Gnuplot.cpp
    Plots.cpp
    MechanismPictures.cpp
    MechanismFrameRecorder.cpp
    RunPictures.cpp
    Comparison.cpp
  PUBLIC hydrosim::run hydrosim::input nlohmann_json::nlohmann_json)
