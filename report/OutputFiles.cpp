#include <hydrosim/report/OutputFiles.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <signal.h>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace hydrosim {

void appendCsvNumber(std::string& out, double v) {
    // 10 significant digits resolve 1e-12 m on a 10 mm stroke and are the same on every run.
    // to_chars with a precision is specified as printf's "%.10g" in the C locale, byte for byte
    // ("-1.234567891e-308", "-inf", "nan" and the like all fit in buf), without its cost.
    char buf[32];
    const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 10);
    out.append(buf, r.ptr);
}

std::string timeseriesCsv(const RunResult& r) {
    std::string out = "t,x1d,y,y_meas,e,u,xv,P1,P2,z,Ff,u_raw,ydot,Q1,Q2,F_stop";
    for (const auto& n : r.signalNames) {
        out += ',';
        out += n;
    }
    out += '\n';
    out.reserve(r.rows.size() * 200);
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
        const SampleRecord& s = r.rows[i];
        const ActuatorReadout& p = s.plant;
        const double v[] = {s.t_s, s.ref.x_m, s.y_m, s.yMeasured_m, s.error_m, s.command_V, p.spool,
                            p.P1_Pa, p.P2_Pa, p.bristle_m, p.frictionForce_N, s.commandRaw_V,
                            p.strokeRate_m_per_s, p.Q1_m3_per_s, p.Q2_m3_per_s, p.endStopForce_N};
        bool first = true;
        for (double x : v) {
            if (!first) out += ',';
            first = false;
            appendCsvNumber(out, x);
        }
        const double* sig = r.signalRow(i);
        for (std::size_t k = 0; k < r.signalNames.size(); ++k) { out += ','; appendCsvNumber(out, sig[k]); }
        out += '\n';
    }
    return out;
}

nlohmann::ordered_json summaryJson(const RunResult& r) {
    const ScenarioSpec& s = r.spec;
    const TrackingIndexes& m = r.indexes;
    nlohmann::ordered_json j;
    j["scenario"] = s.name;
    j["scenario_file"] = s.sourceFile;
    j["controller"] = toString(s.controller.type);
    j["trajectory"] = toString(s.trajectory.type);
    j["trajectory_frequency_rad_per_s"] = s.trajectory.frequency_rad_per_s;
    j["Ts_s"] = s.controller.samplePeriod_s;
    j["index_window_s"] = {m.windowStart_s, m.windowEnd_s};
    j["Me_mm"] = m.Me_m * 1e3;
    j["mu_mm"] = m.mu_m * 1e3;
    j["sigma_mm"] = m.sigma_m * 1e3;
    j["u_max_V"] = m.uMax_V;
    j["saturated_fraction"] = m.saturatedFraction;
    j["u_max_run_V"] = r.uMaxRun_V;
    j["integrator"] = toString(s.simulation.integrator);
    j["accuracy"] = s.simulation.accuracy;
    j["bristle_rate_cap_per_s"] = std::isfinite(s.plant.actuator.bristleRateCap_per_s)
                                      ? nlohmann::ordered_json(s.plant.actuator.bristleRateCap_per_s)
                                      : nlohmann::ordered_json("inf");
    j["sim_time_s"] = r.simTime_s;
    j["steps"] = r.stats.steps;
    j["steps_attempted"] = r.stats.stepsAttempted;
    j["realizations"] = r.stats.realizations;
    // The only field that differs between identical runs.
    j["wall_time_s"] = r.stats.wallTime_s;
    return j;
}

std::string summaryTable(const RunResult& r) {
    const TrackingIndexes& m = r.indexes;
    char buf[1024];
    std::snprintf(buf, sizeof buf,
                  "  scenario      %s (%s, %s trajectory)\n"
                  "  window        last period, t = %.3f .. %.3f s\n"
                  "  Me            %.4f mm\n"
                  "  mu            %.4f mm\n"
                  "  sigma         %.4f mm\n"
                  "  peak |u|      %.3f V (whole run %.3f V)\n"
                  "  saturated     %.2f %% of samples\n"
                  "  integrator    %s, accuracy %g: %lld steps, %lld realizations\n"
                  "  time          %.2f s simulated in %.2f s wall (%.1fx real time)\n",
                  r.spec.name.c_str(), toString(r.spec.controller.type), toString(r.spec.trajectory.type),
                  m.windowStart_s, m.windowEnd_s, m.Me_m * 1e3, m.mu_m * 1e3, m.sigma_m * 1e3, m.uMax_V,
                  r.uMaxRun_V, 100.0 * m.saturatedFraction, toString(r.spec.simulation.integrator),
                  r.spec.simulation.accuracy, r.stats.steps, r.stats.realizations, r.simTime_s,
                  r.stats.wallTime_s, r.simTime_s / std::max(r.stats.wallTime_s, 1e-9));
    return buf;
}

namespace {

namespace fs = std::filesystem;

// Temporaries ".NAME.tmpPID" that a killed run (kill -9) left behind: their process is gone.
void removeStaleTemporaries(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    const std::string prefix = "." + name + ".tmp";
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string file = it->path().filename().string();
        if (file.rfind(prefix, 0) != 0) continue;
        const std::string pid = file.substr(prefix.size());
        if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
        if (std::stol(pid) != ::getpid() && ::kill(pid_t(std::stol(pid)), 0) != 0 && errno == ESRCH) {
            std::error_code rm;
            fs::remove(it->path(), rm);
        }
    }
}

} // namespace

void checkReplaceable(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(dir / name, ec);
    if (fs::exists(st) && !fs::is_regular_file(st))
        throw OutputError((dir / name).string() + " is not a regular file, so it cannot be replaced; nothing was written");
}

void prepareOutputDirectory(const fs::path& dir, const std::vector<std::string>& targets) {
    const std::string where = dir.string() + ": cannot write the outputs there: ";
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(dir, ec)) && !fs::exists(dir, ec))
        throw OutputError(where + "it is a symbolic link to " + fs::read_symlink(dir, ec).string() + ", which does not exist");
    fs::create_directories(dir, ec);
    if (ec) throw OutputError(where + ec.message());
    if (!fs::is_directory(dir, ec)) throw OutputError(where + "it is not a directory");
    const fs::path probe = dir / (".hydrosim-write-test" + std::to_string(::getpid()));
    const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
    if (fd < 0) throw OutputError(where + std::strerror(errno));
    const bool ok = ::write(fd, "x", 1) == 1;
    const int writeErrno = errno;
    ::close(fd);
    ::unlink(probe.c_str());
    if (!ok) throw OutputError(where + std::strerror(writeErrno));
    for (const std::string& name : targets) checkReplaceable(dir, name);
}

void writeFilesAtomically(const fs::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
    prepareOutputDirectory(dir);
    // Nothing is written unless every target can be replaced (a folder in a file's place cannot).
    for (const auto& [name, content] : files) {
        checkReplaceable(dir, name);
        removeStaleTemporaries(dir, name);
    }
    std::vector<std::pair<fs::path, fs::path>> written;
    auto removeAll = [&written](bool finalsToo) {
        std::error_code ec;
        for (auto& [tmp, final] : written) {
            fs::remove(tmp, ec);
            if (finalsToo) fs::remove(final, ec);
        }
    };
    for (const auto& [name, content] : files) {
        const fs::path final = dir / name;
        const fs::path tmp = dir / ("." + name + ".tmp" + std::to_string(::getpid()));
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        written.emplace_back(tmp, final);
        f << content;
        f.close();
        if (!f) {
            removeAll(false);
            throw OutputError("cannot write " + final.string() + ": " + std::strerror(errno));
        }
    }
    // The set is all or nothing: if one rename fails, the ones already in place go too, so no mix
    // of this run's files and an earlier run's is left.
    for (auto& [tmp, final] : written) {
        std::error_code ec;
        fs::rename(tmp, final, ec);
        if (ec) {
            removeAll(true);
            throw OutputError("cannot write " + final.string() + ": " + ec.message() + "; none of " + dir.string() +
                              "'s outputs were kept");
        }
    }
}

void writeRunOutputs(const std::filesystem::path& dir, const RunResult& r) {
    writeFilesAtomically(dir, {{"timeseries.csv", timeseriesCsv(r)}, {"summary.json", summaryJson(r).dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n"}});
}

} // namespace hydrosim
