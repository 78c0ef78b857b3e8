// SPDX-License-Identifier: Apache-2.0
#include <hydrosim/report/OutputSet.h>

#include <hydrosim/report/OutputFiles.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <set>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hydrosim {

namespace fs = std::filesystem;

namespace {

bool contains(const std::vector<std::string>& names, const std::string& n) {
    return std::find(names.begin(), names.end(), n) != names.end();
}

// Siblings ".NAME.tmpPID" and ".NAME.oldPID" that a killed command left: their process is gone.
void removeStaleSiblings(const fs::path& parent, const std::string& name) {
    std::error_code ec;
    for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string file = it->path().filename().string();
        for (const char* kind : {".tmp", ".old"}) {
            const std::string prefix = "." + name + kind;
            if (file.rfind(prefix, 0) != 0) continue;
            const std::string pid = file.substr(prefix.size());
            if (pid.empty() || pid.size() > 10 || pid.find_first_not_of("0123456789") != std::string::npos) continue;
            const long long p = std::stoll(pid);
            if (p != ::getpid() && ::kill(pid_t(p), 0) != 0 && errno == ESRCH) {
                std::error_code rm;
                fs::remove_all(it->path(), rm);
            }
        }
    }
}

// What in an existing output folder is not the command's own; empty if nothing.
std::string foreignEntry(const fs::path& dir, const OutputNames& own) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        const fs::file_status st = it->symlink_status(ec);
        if (contains(own.files, name)) {
            if (!fs::is_regular_file(st)) return name + " is not a regular file, so it cannot be replaced";
        } else if (contains(own.folders, name)) {
            if (!fs::is_directory(st)) return name + " is not a folder, so it cannot be replaced";
            for (fs::directory_iterator sub(it->path(), ec); !ec && sub != end; sub.increment(ec)) {
                const std::string inner = sub->path().filename().string();
                if (!contains(own.folderFiles, inner) || !fs::is_regular_file(sub->symlink_status(ec)))
                    return name + "/" + inner + " is not one of hydrosim's outputs";
            }
        } else {
            return name + " is not one of hydrosim's outputs";
        }
    }
    if (ec) return "its entries cannot be read (" + ec.message() + ")";
    return "";
}

// The staging folders not yet committed or removed, for abandonOutputSets. Never destroyed: a
// watchdog may reach them while static destructors run.
std::mutex& liveMutex() {
    static std::mutex* m = new std::mutex;
    return *m;
}
std::set<fs::path>& liveStaging() {
    static std::set<fs::path>* s = new std::set<fs::path>;
    return *s;
}
int committedSets = 0; // by this process, under liveMutex

} // namespace

AbandonedOutputs abandonOutputSets() {
    liveMutex().lock(); // kept: the process ends right after
    AbandonedOutputs a;
    a.committed = committedSets;
    for (const fs::path& p : liveStaging()) {
        std::error_code ec;
        // A writer thread may still be adding a file; a few tries empty the folder after it.
        for (int i = 0; i < 5 && fs::exists(p, ec); ++i) fs::remove_all(p, ec);
        ++a.removed;
    }
    return a;
}

std::string abandonedOutputsInWords(const AbandonedOutputs& a) {
    if (a.committed == 0) return "no outputs written";
    const std::string inPlace = a.committed == 1 ? "the outputs already in place are complete and stay"
                                                 : "the output sets already in place are complete and stay";
    return a.removed == 0 ? inPlace : inPlace + "; those not yet in place are not written";
}

OutputSet::OutputSet(const fs::path& dir, OutputNames own) : dir_(dir) {
    const std::string where = dir.string() + ": cannot write the outputs there: ";
    std::error_code ec;
    const fs::file_status link = fs::symlink_status(dir, ec);
    if (fs::is_symlink(link)) {
        if (!fs::exists(dir, ec))
            throw OutputError(where + "it is a symbolic link to " + fs::read_symlink(dir, ec).string() +
                              ", which does not exist");
        // The link stays; the folder it points to is the one replaced.
        final_ = fs::canonical(dir, ec);
        if (ec) throw OutputError(where + ec.message());
    } else {
        final_ = fs::absolute(dir, ec).lexically_normal();
        if (ec) throw OutputError(where + ec.message());
        if (final_.has_filename() == false) final_ = final_.parent_path();
    }
    const fs::path parent = final_.parent_path();
    const std::string name = final_.filename().string();
    if (name.empty() || name == "." || name == ".." || parent == final_)
        throw OutputError(where + "it has no parent folder to write beside (use a folder of its own)");
    fs::create_directories(parent, ec);
    if (ec) throw OutputError(where + ec.message());
    const fs::file_status st = fs::status(final_, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st)) throw OutputError(where + std::strerror(ENOTDIR));
        if (::access(final_.c_str(), W_OK) != 0) throw OutputError(where + std::strerror(errno));
        const std::string foreign = foreignEntry(final_, own);
        if (!foreign.empty())
            throw OutputError(where + foreign +
                              " (the folder is replaced as a whole, so it may hold only hydrosim's "
                              "outputs; choose a new or empty one); nothing was written");
    }
    removeStaleSiblings(parent, name);
    staging_ = parent / ("." + name + ".tmp" + std::to_string(::getpid()));
    fs::remove_all(staging_, ec);
    {
        const std::lock_guard<std::mutex> lock(liveMutex());
        if (::mkdir(staging_.c_str(), 0755) != 0) throw OutputError(where + std::strerror(errno));
        liveStaging().insert(staging_);
    }
    for (const std::string& f : own.folders) {
        if (fs::create_directory(staging_ / f, ec); !ec) continue;
        const std::string why = ec.message();
        const std::lock_guard<std::mutex> lock(liveMutex());
        fs::remove_all(staging_, ec);
        liveStaging().erase(staging_);
        throw OutputError(where + why);
    }
}

OutputSet::~OutputSet() {
    if (committed_ || staging_.empty()) return;
    const std::lock_guard<std::mutex> lock(liveMutex());
    std::error_code ec;
    fs::remove_all(staging_, ec);
    liveStaging().erase(staging_);
}

void OutputSet::commit() {
    const std::string what = "cannot put the outputs in " + dir_.string() + ": ";
    // Under the lock, so that abandonOutputSets finds the set either staged or in place.
    const std::lock_guard<std::mutex> lock(liveMutex());

    // Into place if there is no folder yet, or an empty one.
    if (::rename(staging_.c_str(), final_.c_str()) == 0) {
        committed_ = true;
        ++committedSets;
        liveStaging().erase(staging_);
        return;
    }
    if (errno != EEXIST && errno != ENOTEMPTY) throw OutputError(what + std::strerror(errno));
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, final_.c_str(), RENAME_EXCHANGE) == 0) {
        committed_ = true;
        ++committedSets;
        liveStaging().erase(staging_); // staging_ now holds the previous set
        std::error_code ec;
        fs::remove_all(staging_, ec);
        return;
    }
    if (errno != EINVAL && errno != ENOSYS) throw OutputError(what + std::strerror(errno));
    // A file system without the exchange: two renames, with the previous set set aside between them.
    const fs::path old =
        final_.parent_path() / ("." + final_.filename().string() + ".old" + std::to_string(::getpid()));
    if (::rename(final_.c_str(), old.c_str()) != 0) throw OutputError(what + std::strerror(errno));
    if (::rename(staging_.c_str(), final_.c_str()) != 0) {
        const int e = errno;
        ::rename(old.c_str(), final_.c_str());
        throw OutputError(what + std::strerror(e));
    }
    committed_ = true;
    ++committedSets;
    liveStaging().erase(staging_);
    std::error_code ec;
    fs::remove_all(old, ec);
}

} // namespace hydrosim
