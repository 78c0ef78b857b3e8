#pragma once
// timeseries.csv written as the run goes (a RowSink): the header at the first row, then each row
// in the format of timeseriesCsv (report/OutputFiles.h), byte for byte, through a 1 MiB buffer,
// so memory stays the same whatever the run's duration. It writes into an OutputSet's staging
// folder, which makes the file visible only with the rest of the set.
#include <hydrosim/run/RowSink.h>

#include <filesystem>
#include <string>
#include <vector>

namespace hydrosim {

class TimeseriesWriter : public RowSink {
public:
    // Creates (or truncates) file; throws OutputError if it cannot.
    explicit TimeseriesWriter(std::filesystem::path file);
    ~TimeseriesWriter() override;
    TimeseriesWriter(const TimeseriesWriter&) = delete;
    TimeseriesWriter& operator=(const TimeseriesWriter&) = delete;

    void begin(const std::vector<std::string>& signalNames, double firstRow_s, double lastRow_s) override;
    // False once a write has failed (error() says why); the run then stops.
    bool row(const SampleRecord& r, const double* signals) override;
    // Writes what is buffered and closes the file; throws OutputError if any write failed.
    void close();
    // Why a write failed ("cannot write FILE: No space left on device"); empty if none did.
    const std::string& error() const { return error_; }

private:
    bool flush();

    std::filesystem::path file_;
    int fd_ = -1;
    std::size_t signalCount_ = 0;
    std::string buffer_;
    std::string error_;
};

} // namespace hydrosim
