# Parameter sweeps (`hydrosim sweep`): sweep files, the samples from a seed, the parallel and
# resumable runner, shards and their merge, sweep.csv/json and the plots. Above report and run.
hydrosim_layer(sweep
  SOURCES
    SweepSpec.cpp
    Sweep.cpp
  PUBLIC hydrosim::report hydrosim::run hydrosim::spec nlohmann_json::nlohmann_json tinyxml2::tinyxml2)
