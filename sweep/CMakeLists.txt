# SPDX-License-Identifier: Apache-2.0
# Parameter sweeps (`hydrosim sweep`): sweep files, the samples from a seed, the parallel and
# resumable runner, shards and their merge, sweep.csv/json and the plots; bench and mechanism
# scenarios alike. Above mechanism, report and run.
hydrosim_layer(sweep
  SOURCES
    SweepSpec.cpp
    Sweep.cpp
    SweepOutputs.cpp
    SweepPlots.cpp
    SlurmArray.cpp
  PUBLIC hydrosim::mechanism hydrosim::report hydrosim::run hydrosim::input nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
