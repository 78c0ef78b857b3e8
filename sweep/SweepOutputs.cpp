// SPDX-License-Identifier: Apache-2.0
// The sweep folder's files: the sample files read and written whole, a folder loaded, sweep.csv
// and sweep.json from it (writeSweepOutputs), and the merge of sharded folders (mergeSweeps).
#include <hydrosim/sweep/Sweep.h>
#include <hydrosim/sweep/SweepInternal.h>

#include <hydrosim/report/OutputFiles.h>
#include <hydrosim/input/XmlFile.h>

#include <algorithm>
#include <cmath>

namespace hydrosim {

namespace fs = std::filesystem;
using namespace sweep_internal;

// Written whole or not at all: into a temporary file, then renamed.
void sweep_internal::replaceFile(const fs::path& path, const std::string& content) {
    const fs::path tmp = path.string() + ".tmp";
    writeTextFile(tmp, content);
    std::error_code ec;
    fs::rename(tmp, path, ec);
    if (ec) throw OutputError(path.string() + ": cannot be written: " + ec.message());
}

bool sweep_internal::readJson(const fs::path& path, Json& j) {
    std::string text, why;
    if (!readInputFile(path.string(), text, why)) return false;
    j = Json::parse(text, nullptr, false);
    return !j.is_discarded() && j.is_object();
}

fs::path sweep_internal::sampleFile(const fs::path& dir, std::size_t i) {
    return dir / "samples" / (std::to_string(i) + ".json");
}

std::string sweep_internal::number(double v) {
    std::string s;
    appendCsvNumber(s, v);
    return s;
}

namespace {

// Quantiles by linear interpolation between order statistics (R's type 7).
double quantile(const std::vector<double>& sorted, double p) {
    const double h = (double(sorted.size()) - 1) * p;
    const std::size_t lo = std::size_t(std::floor(h));
    if (lo + 1 >= sorted.size()) return sorted.back();
    return sorted[lo] + (h - double(lo)) * (sorted[lo + 1] - sorted[lo]);
}

Loaded loadFolder(const fs::path& dir) {
    Loaded l;
    if (!readJson(dir / "sweep_plan.json", l.plan) || !l.plan.contains("fingerprint"))
        throw InputError(dir.string() + ": not a sweep folder (no readable sweep_plan.json)");
    l.samples = l.plan.at("samples").get<std::size_t>();
    for (const auto& c : l.plan.at("controllers")) l.controllers.push_back(c.get<std::string>());
    for (const auto& p : l.plan.at("parameters")) l.paths.push_back(p.at("path").get<std::string>());
    const std::string fp = l.plan.at("fingerprint").get<std::string>();
    for (std::size_t i = 0; i < l.samples; ++i) {
        Json j;
        if (!readJson(sampleFile(dir, i), j)) continue;
        if (j.value("fingerprint", "") != fp)
            throw InputError(sampleFile(dir, i).string() + ": a sample of another sweep (fingerprint " +
                             j.value("fingerprint", "none") + ", the folder's sweep_plan.json " + fp + ")");
        l.results[i] = std::move(j);
    }
    return l;
}

// The names of the estimates some run ended with (theta_hat), in order of first appearance.
std::vector<std::string> estimateNames(const Loaded& l) {
    std::vector<std::string> names;
    for (const auto& [i, j] : l.results)
        for (const Json& r : j.at("runs"))
            if (r.contains("estimates_end"))
                for (const auto& [name, v] : r.at("estimates_end").items())
                    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
    return names;
}

// A mechanism's actuators (in the order of its runs' "actuators"), and whether any run reports a
// payload estimate; none for the bench.
std::vector<std::string> actuatorNames(const Loaded& l, bool& payloadEstimates, bool& payload) {
    std::vector<std::string> names;
    payloadEstimates = payload = false;
    for (const auto& [i, j] : l.results)
        for (const Json& r : j.at("runs")) {
            payload = payload || r.contains("payload_kg");
            if (!r.contains("actuators")) continue;
            for (const auto& [name, a] : r.at("actuators").items()) {
                if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
                payloadEstimates = payloadEstimates || a.contains("payload_estimate_kg");
            }
        }
    return names;
}

std::string csvText(const Loaded& l) {
    const std::vector<std::string> estimates = estimateNames(l);
    bool payloadEstimates = false, payload = false;
    const std::vector<std::string> actuators = actuatorNames(l, payloadEstimates, payload);
    std::string s = "sample,controller";
    for (const std::string& p : l.paths) s += "," + p;
    for (const char* k : kIndexKeys) s += std::string(",") + k;
    for (const std::string& e : estimates) s += "," + e + "_end";
    if (!estimates.empty()) s += ",theta1_true_per_s2,theta2_true_per_s,theta3_true_per_s";
    for (const std::string& a : actuators) {
        s += "," + a + ".Me_mm," + a + ".mu_mm";
        if (payloadEstimates) s += "," + a + ".payload_estimate_kg";
    }
    if (payload) s += ",payload_kg";
    s += ",status\n";
    for (const auto& [i, j] : l.results)
        for (const Json& r : j.at("runs")) {
            s += std::to_string(i) + "," + r.at("controller").get<std::string>();
            for (const Json& v : j.at("values"))
                s += "," + (v.at("si").is_null() ? v.at("text").get<std::string>() : number(v.at("si").get<double>()));
            const bool ok = r.at("status") == "ok";
            for (const char* k : kIndexKeys) s += "," + (ok ? number(r.at(k).get<double>()) : std::string());
            for (const std::string& e : estimates) {
                const bool has = ok && r.contains("estimates_end") && r.at("estimates_end").contains(e);
                s += "," + (has ? number(r.at("estimates_end").at(e).get<double>()) : std::string());
            }
            if (!estimates.empty())
                for (std::size_t k = 0; k < 3; ++k)
                    s += "," +
                         (ok && r.contains("theta_true") ? number(r.at("theta_true")[k].get<double>()) : std::string());
            for (const std::string& a : actuators) {
                const bool has = ok && r.contains("actuators") && r.at("actuators").contains(a);
                for (const char* k : {"Me_mm", "mu_mm"})
                    s += "," + (has ? number(r.at("actuators").at(a).at(k).get<double>()) : "");
                if (payloadEstimates) {
                    const bool est = has && r.at("actuators").at(a).contains("payload_estimate_kg");
                    s += "," + (est ? number(r.at("actuators").at(a).at("payload_estimate_kg").get<double>()) : "");
                }
            }
            if (payload) s += "," + (ok && r.contains("payload_kg") ? number(r.at("payload_kg").get<double>()) : "");
            s += ok ? ",ok\n" : ",diverged at " + number(r.at("time_s").get<double>()) + " s\n";
        }
    return s;
}

} // namespace

// Per controller, its finished runs' values of index k.
std::vector<std::vector<double>> sweep_internal::indexValues(const Loaded& l, const char* k) {
    std::vector<std::vector<double>> v(l.controllers.size());
    for (const auto& [i, j] : l.results) {
        const Json& runs = j.at("runs");
        for (std::size_t c = 0; c < runs.size(); ++c)
            if (runs[c].at("status") == "ok") v[c].push_back(runs[c].at(k).get<double>());
    }
    return v;
}

// theta_hat at the end against the plant's theta, per component: pairs (true, end) of the
// controller's finished runs.
std::array<std::vector<std::pair<double, double>>, 3> sweep_internal::thetaPairs(const Loaded& l, std::size_t c) {
    // The estimates the runs logged (theta1..3_hat, in their order), paired with theta_true's.
    const std::vector<std::string> names = estimateNames(l);
    std::array<std::vector<std::pair<double, double>>, 3> pairs;
    for (const auto& [i, s] : l.results) {
        const Json& r = s.at("runs")[c];
        if (r.at("status") != "ok" || !r.contains("theta_true") || !r.contains("estimates_end")) continue;
        for (std::size_t k = 0; k < std::min<std::size_t>(3, names.size()); ++k)
            if (r.at("estimates_end").contains(names[k]))
                pairs[k].push_back(
                    {r.at("theta_true")[k].get<double>(), r.at("estimates_end").at(names[k]).get<double>()});
    }
    return pairs;
}

namespace {

// Per component: the medians of the true and the final theta, and their Pearson correlation over
// the samples (null when either does not vary); null for a controller that does not adapt.
Json thetaAgainstTrue(const Loaded& l, std::size_t c) {
    const auto pairs = thetaPairs(l, c);
    if (pairs[0].empty()) return nullptr;
    Json j;
    for (std::size_t k = 0; k < 3; ++k) {
        const auto& p = pairs[k];
        std::vector<double> t, e;
        double mt = 0, me = 0;
        for (const auto& [a, b] : p) {
            t.push_back(a);
            e.push_back(b);
            mt += a / double(p.size());
            me += b / double(p.size());
        }
        double stt = 0, see = 0, ste = 0;
        for (const auto& [a, b] : p) {
            stt += (a - mt) * (a - mt);
            see += (b - me) * (b - me);
            ste += (a - mt) * (b - me);
        }
        std::sort(t.begin(), t.end());
        std::sort(e.begin(), e.end());
        Json x;
        x["true_median"] = quantile(t, 0.5);
        x["end_median"] = quantile(e, 0.5);
        x["correlation"] = stt > 0 && see > 0 ? Json(ste / std::sqrt(stt * see)) : Json(nullptr);
        j["theta" + std::to_string(k + 1)] = x;
    }
    return j;
}

Json summaryOf(const Loaded& l, std::size_t& diverged) {
    Json j;
    j["sweep"] = l.plan.at("name");
    j["fingerprint"] = l.plan.at("fingerprint");
    j["samples"] = l.samples;
    j["samples_present"] = l.results.size();
    Json controllers = Json::object();
    diverged = 0;
    for (std::size_t c = 0; c < l.controllers.size(); ++c) {
        Json cj;
        std::size_t ran = 0, div = 0;
        for (const auto& [i, s] : l.results) (s.at("runs")[c].at("status") == "ok" ? ran : div)++;
        diverged += div;
        cj["runs"] = ran + div;
        cj["diverged"] = div;
        Json q;
        for (const char* k : kIndexKeys) {
            std::vector<double> v = indexValues(l, k)[c];
            std::sort(v.begin(), v.end());
            if (v.empty()) {
                q[k] = nullptr;
                continue;
            }
            q[k] = {{"min", v.front()},         {"p5", quantile(v, 0.05)},
                    {"p25", quantile(v, 0.25)}, {"median", quantile(v, 0.5)},
                    {"p75", quantile(v, 0.75)}, {"p95", quantile(v, 0.95)},
                    {"max", v.back()}};
        }
        cj["quantiles"] = q;
        if (const Json t = thetaAgainstTrue(l, c); !t.is_null()) cj["theta_end_against_true"] = t;
        controllers[l.controllers[c]] = cj;
    }
    j["controllers"] = controllers;
    if (l.controllers.size() > 1) {
        std::map<std::string, std::size_t> rankings;
        std::vector<std::size_t> best(l.controllers.size(), 0);
        std::size_t ranked = 0;
        for (const auto& [i, s] : l.results) {
            const Json& runs = s.at("runs");
            std::vector<std::pair<double, std::size_t>> me;
            for (std::size_t c = 0; c < runs.size(); ++c)
                if (runs[c].at("status") == "ok") me.push_back({runs[c].at("Me_mm").get<double>(), c});
            if (me.size() != runs.size()) continue; // a diverged run: no ranking of this sample
            std::stable_sort(me.begin(), me.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
            std::string key;
            for (const auto& m : me) key += (key.empty() ? "" : "<") + l.controllers[m.second];
            ++rankings[key];
            ++best[me.front().second];
            ++ranked;
        }
        std::vector<std::pair<std::string, std::size_t>> order(rankings.begin(), rankings.end());
        std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
        j["samples_ranked"] = ranked;
        Json rj = Json::object();
        for (const auto& [k, n] : order) rj[k] = n;
        j["rankings_by_Me"] = rj;
        Json bj = Json::object();
        for (std::size_t c = 0; c < l.controllers.size(); ++c) bj[l.controllers[c]] = best[c];
        j["best_by_Me"] = bj;
    }
    j["runs_diverged"] = diverged;
    return j;
}

} // namespace

SweepTotals writeSweepOutputs(const fs::path& dir) {
    const Loaded l = loadFolder(dir);
    SweepTotals t;
    t.samples = l.samples;
    t.samplesPresent = l.results.size();
    replaceFile(dir / "sweep.csv", csvText(l));
    replaceFile(dir / "sweep.json", jsonFileText(summaryOf(l, t.runsDiverged)));
    t.plots = drawSweepPlots(dir, l);
    return t;
}

SweepTotals mergeSweeps(const std::vector<std::string>& folders, const fs::path& out) {
    std::vector<Loaded> parts;
    for (const std::string& f : folders) parts.push_back(loadFolder(f));
    const std::string fp = parts.front().plan.at("fingerprint").get<std::string>();
    for (std::size_t k = 1; k < parts.size(); ++k)
        if (parts[k].plan.at("fingerprint") != fp)
            throw InputError(folders[k] + ": a folder of another sweep (fingerprint " +
                             parts[k].plan.at("fingerprint").get<std::string>() + ", " + folders[0] + " has " + fp +
                             ")");
    std::error_code ec;
    fs::create_directories(out / "samples", ec);
    if (ec) throw OutputError(out.string() + ": cannot create the sweep folder: " + ec.message());
    Json old;
    if (fs::exists(out / "sweep_plan.json") &&
        (!readJson(out / "sweep_plan.json", old) || old.value("fingerprint", "") != fp))
        throw InputError(out.string() + ": holds another sweep: use another --out, or remove the folder");
    replaceFile(out / "sweep_plan.json", jsonFileText(parts.front().plan));
    for (std::size_t k = 0; k < parts.size(); ++k)
        for (const auto& [i, j] : parts[k].results)
            if (!fs::exists(sampleFile(out, i))) replaceFile(sampleFile(out, i), jsonFileText(j));
    return writeSweepOutputs(out);
}

} // namespace hydrosim
