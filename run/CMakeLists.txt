# SPDX-License-Identifier: Apache-2.0
# Running a scenario: its Simbody system, the simulation with its checks, the indexes.
hydrosim_layer(run
  SOURCES
    ScenarioSystem.cpp
    RunRecorder.cpp
    Simulation.cpp
    IntegratorFailure.cpp
    Metrics.cpp
    MemoryLimit.cpp
  PUBLIC hydrosim::model hydrosim::input)
