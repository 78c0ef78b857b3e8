// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/suite/Expectations.h>

#include <hydrosim/input/Units.h>
#include <hydrosim/report/OutputFiles.h>

#include <cmath>
#include <cstdio>

namespace hydrosim {

namespace {

// %.6g, as every number in hydrosim's messages.
std::string number(double v) { return formatQuantity(v, Dimension::Dimensionless); }

const nlohmann::ordered_json* field(const nlohmann::ordered_json& j, const std::string& key) {
    if (!j.is_object()) return nullptr;
    const auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
}

} // namespace

std::optional<double> summaryIndex(const nlohmann::ordered_json& summary, const std::string& name) {
    const nlohmann::ordered_json* v = nullptr;
    const std::size_t dot = name.rfind('.');
    if (dot == std::string::npos) {
        const nlohmann::ordered_json* worst = field(summary, "worst");
        v = worst ? field(*worst, name) : field(summary, name);
        if (!v && worst) {
            // u_max_run_V has no worst in the summary: the largest over the actuators.
            const nlohmann::ordered_json* actuators = field(summary, "actuators");
            std::optional<double> largest;
            if (actuators && actuators->is_object())
                for (const auto& a : actuators->items())
                    if (const auto* x = field(a.value(), name); x && x->is_number())
                        largest = std::max(largest.value_or(-INFINITY), x->get<double>());
            return largest;
        }
    } else {
        const std::string owner = name.substr(0, dot), index = name.substr(dot + 1);
        if (owner == "worst") {
            if (const auto* worst = field(summary, "worst")) v = field(*worst, index);
            if (!v) return summaryIndex(summary, index);
        } else if (const auto* actuators = field(summary, "actuators")) {
            if (const auto* a = field(*actuators, owner)) v = field(*a, index);
        }
    }
    if (!v || !v->is_number()) return std::nullopt;
    return v->get<double>();
}

nlohmann::ordered_json summaryIndexes(const nlohmann::ordered_json& summary) {
    nlohmann::ordered_json out = nlohmann::ordered_json::object();
    const nlohmann::ordered_json* actuators = field(summary, "actuators");
    for (const std::string& n : expectableIndexes()) {
        const std::string name = actuators ? "worst." + n : n;
        if (const auto v = summaryIndex(summary, name)) out[name] = *v;
    }
    if (actuators && actuators->is_object())
        for (const auto& a : actuators->items())
            for (const std::string& n : expectableIndexes())
                if (const auto v = summaryIndex(summary, a.key() + "." + n)) out[a.key() + "." + n] = *v;
    return out;
}

std::vector<ExpectationCheck> checkIndexes(const ExpectSpec& e, const nlohmann::ordered_json& summary) {
    std::vector<ExpectationCheck> checks;
    for (const IndexExpectation& x : e.indexes) {
        ExpectationCheck c;
        c.index = x.index;
        const std::optional<double> v = summaryIndex(summary, x.index);
        if (!v) {
            c.passed = false;
            c.message = x.index + ": not in the run's summary (" + x.where + ")";
        } else if (x.max && !(*v <= *x.max)) {
            c.passed = false;
            c.message = x.index + " = " + number(*v) + " > max " + number(*x.max) + " (" + x.where + ")";
        } else if (x.min && !(*v >= *x.min)) {
            c.passed = false;
            c.message = x.index + " = " + number(*v) + " < min " + number(*x.min) + " (" + x.where + ")";
        } else {
            c.message = x.index + " = " + number(*v) + " within " + (x.min ? "[" + number(*x.min) : "(-inf") + ", " +
                        (x.max ? number(*x.max) + "]" : "inf)");
        }
        checks.push_back(c);
    }
    return checks;
}

std::vector<ExpectationCheck> checkBaseline(const ExpectSpec& e, const nlohmann::ordered_json& baseline,
                                            const nlohmann::ordered_json& summary) {
    std::vector<ExpectationCheck> checks;
    const nlohmann::ordered_json* stored = field(baseline, "indexes");
    if (!stored || !stored->is_object())
        return {{ExpectationCheck::Kind::Baseline, "baseline", "the baseline " + e.baselineFile + " has no \"indexes\"",
                 false}};
    for (const auto& item : stored->items()) {
        ExpectationCheck c;
        c.kind = ExpectationCheck::Kind::Baseline;
        c.index = item.key();
        const std::optional<double> v = summaryIndex(summary, item.key());
        if (!item.value().is_number() || !v) {
            c.passed = false;
            c.message = item.key() + ": in the baseline " + e.baselineFile + " but not in the run's summary";
            checks.push_back(c);
            continue;
        }
        const double b = item.value().get<double>(), limit = b + std::abs(b) * e.tolerance + 1e-9;
        c.passed = *v <= limit;
        c.message = item.key() + " = " + number(*v) + (c.passed ? " within " : ", beyond ") +
                    number(100 * e.tolerance) + " % above the baseline " + number(b) + " (" + e.baselineFile + ")";
        checks.push_back(c);
    }
    return checks;
}

std::string baselineText(const std::string& scenario, const nlohmann::ordered_json& summary) {
    nlohmann::ordered_json j;
    j["scenario"] = scenario;
    j["indexes"] = summaryIndexes(summary);
    return jsonFileText(j);
}

} // namespace hydrosim
