// SPDX-License-Identifier: Apache-2.0
#pragma once
// A run's summary.json checked against its scenario's <expect> (input/ExpectSpec.h): each
// <index> against its min and max, and, with a baseline, every index of the summary against the
// baseline's value: lower is better for all of them, so an index may exceed its baseline by at
// most the relative tolerance (and by 1e-9 absolute, for indexes that are 0). Plain JSON in, plain
// results out: no Simbody, no files but the baseline's.
#include <hydrosim/input/ExpectSpec.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hydrosim {

struct ExpectationCheck {
    enum class Kind { Index, Baseline, Status };
    Kind kind = Kind::Index;
    std::string index; // "Me_mm", "boom.mu_mm", "status"
    std::string message; // "Me_mm = 0.7123 > max 0.5 (FILE:LINE)": what a failure line says
    bool passed = true;
};

// The value of an index in a summary: the bench's top-level fields; a mechanism's
// "<actuator>.<index>", "worst.<index>", or "<index>" alone for the worst. Empty if absent.
std::optional<double> summaryIndex(const nlohmann::ordered_json& summary, const std::string& name);

// Every expectable index a summary has, by name as summaryIndex takes it (a mechanism's as
// worst.* and <actuator>.*), in a fixed order: what a baseline stores.
nlohmann::ordered_json summaryIndexes(const nlohmann::ordered_json& summary);

// The <index> expectations of e.
std::vector<ExpectationCheck> checkIndexes(const ExpectSpec& e, const nlohmann::ordered_json& summary);
// A baseline's indexes ({"indexes": {...}}) against the summary, at e's tolerance.
std::vector<ExpectationCheck> checkBaseline(const ExpectSpec& e, const nlohmann::ordered_json& baseline,
                                            const nlohmann::ordered_json& summary);

// The baseline file of a summary: {"scenario": ..., "indexes": summaryIndexes(...)}, as text.
std::string baselineText(const std::string& scenario, const nlohmann::ordered_json& summary);

} // namespace hydrosim
