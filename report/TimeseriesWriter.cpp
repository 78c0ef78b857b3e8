#include <hydrosim/report/TimeseriesWriter.h>

#include <hydrosim/report/OutputFiles.h>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace hydrosim {

namespace {
constexpr std::size_t kBufferBytes = 1 << 20;
}

TimeseriesWriter::TimeseriesWriter(std::filesystem::path file) : file_(std::move(file)) {
    fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) throw OutputError("cannot write " + file_.string() + ": " + std::strerror(errno));
    buffer_.reserve(kBufferBytes + 4096);
}

TimeseriesWriter::~TimeseriesWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void TimeseriesWriter::begin(const std::vector<std::string>& signalNames, double, double) {
    signalCount_ = signalNames.size();
    buffer_ = timeseriesHeader(signalNames);
}

bool TimeseriesWriter::row(const SampleRecord& r, const double* signals) {
    if (!error_.empty()) return false;
    appendTimeseriesRow(buffer_, r, signals, signalCount_);
    return buffer_.size() < kBufferBytes || flush();
}

bool TimeseriesWriter::flush() {
    const char* p = buffer_.data();
    std::size_t left = buffer_.size();
    while (left > 0) {
        const ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            error_ = "cannot write " + file_.string() + ": " + std::strerror(n < 0 ? errno : EIO);
            return false;
        }
        p += n;
        left -= std::size_t(n);
    }
    buffer_.clear();
    return true;
}

void TimeseriesWriter::close() {
    if (fd_ < 0) return;
    if (error_.empty()) flush();
    if (::close(fd_) != 0 && error_.empty()) error_ = "cannot write " + file_.string() + ": " + std::strerror(errno);
    fd_ = -1;
    if (!error_.empty()) throw OutputError(error_);
}

} // namespace hydrosim
