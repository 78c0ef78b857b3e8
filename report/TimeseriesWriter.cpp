#include <hydrosim/report/TimeseriesWriter.h>

#include <hydrosim/report/OutputFiles.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace hydrosim {

namespace {
constexpr std::size_t kBatchRows = 4096;   // about 1 MB of records, 0.8 MB of text
}

TimeseriesWriter::TimeseriesWriter(std::filesystem::path file) : file_(std::move(file)) {
    fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot write " + file_.string() + ": " + std::strerror(errno));
}

TimeseriesWriter::~TimeseriesWriter() {
    stopWriter();
    if (fd_ >= 0) ::close(fd_);
}

void TimeseriesWriter::begin(const std::vector<std::string>& signalNames, double, double) {
    signalCount_ = signalNames.size();
    for (Batch* b : {&filling_, &writing_}) {
        b->rows.reserve(kBatchRows);
        b->signals.reserve(kBatchRows * signalCount_);
    }
    if (!writeAll(timeseriesHeader(signalNames))) return;
    writer_ = std::thread([this] { writerLoop(); });
}

bool TimeseriesWriter::row(const SampleRecord& r, const double* signals) {
    if (failed_.load(std::memory_order_acquire)) return false;
    filling_.rows.push_back(r);
    filling_.signals.insert(filling_.signals.end(), signals, signals + signalCount_);
    if (filling_.rows.size() == kBatchRows) handOff();
    return true;
}

// The writer owns writing_ while pending_; the caller waits for it to finish the previous batch.
void TimeseriesWriter::handOff() {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return !pending_; });
    std::swap(filling_, writing_);
    filling_.rows.clear();
    filling_.signals.clear();
    pending_ = true;
    changed_.notify_all();
}

void TimeseriesWriter::writerLoop() {
    std::string text;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(mutex_);
            changed_.wait(lock, [this] { return pending_ || stop_; });
            if (!pending_) return;
        }
        text.clear();
        for (std::size_t i = 0; i < writing_.rows.size(); ++i)
            appendTimeseriesRow(text, writing_.rows[i], writing_.signals.data() + i * signalCount_, signalCount_);
        const bool ok = failed_.load(std::memory_order_acquire) || writeAll(text);
        std::lock_guard<std::mutex> lock(mutex_);
        pending_ = false;
        changed_.notify_all();
        if (!ok) return;
    }
}

bool TimeseriesWriter::writeAll(const std::string& text) {
    const char* p = text.data();
    std::size_t left = text.size();
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int e = n < 0 ? errno : EIO;
            std::lock_guard<std::mutex> lock(mutex_);
            error_ = "cannot write " + file_.string() + ": " + std::strerror(e);
            failed_.store(true, std::memory_order_release);
            return false;
        }
        p += n;
        left -= std::size_t(n);
    }
    return true;
}

void TimeseriesWriter::stopWriter() {
    if (!writer_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
        changed_.notify_all();
    }
    writer_.join();
}

void TimeseriesWriter::close() {
    if (fd_ < 0) return;
    if (!filling_.rows.empty() && writer_.joinable() && !failed_.load()) handOff();
    stopWriter();
    if (::close(fd_) != 0 && !failed_.load()) {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = "cannot write " + file_.string() + ": " + std::strerror(errno);
        failed_.store(true);
    }
    fd_ = -1;
    if (failed_.load()) throw OutputError(error());
}

std::string TimeseriesWriter::error() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return error_;
}

} // namespace hydrosim
