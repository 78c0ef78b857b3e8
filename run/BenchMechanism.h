// SPDX-License-Identifier: Apache-2.0
#pragma once
// The bench of a scenario file (docs/design/plant.md) as a mechanism with one slider, made in code
// (no URDF file, so no urdfdom): a link of the load mass M on a prismatic joint along Ground's x whose frame is BenchSystem::kMidLength_m
// out, the plant's cylinder (named kBenchActuatorName) from Ground's origin to the link's, mid-stroke at that length, its
// trajectory the actuator's stroke reference from mid-stroke, no gravity, the plant's external
// load, and the design model's mass the plant file's. Built by MechanismSystem, it integrates
// the bench's equations in the bench's order, so that one system builder can run both
// (tests/test_bench_mechanism.cpp compares every output row with model/BenchSystem's).
#include <hydrosim/input/ScenarioSpec.h>
#include <hydrosim/run/MechanismSpec.h>

namespace hydrosim {

MechanismSpec benchAsMechanism(const ScenarioSpec& bench);

} // namespace hydrosim
