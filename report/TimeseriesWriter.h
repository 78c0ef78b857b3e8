#pragma once
// timeseries.csv written as the run goes (a RowSink): the header at the first row, then each row
// in the format of timeseriesCsv (report/OutputFiles.h), byte for byte. Rows are copied in batches
// to a writer thread that formats and writes them, so the simulation does not wait for number
// formatting or the disk, and memory stays the same whatever the run's duration (two batches).
// It writes into an OutputSet's staging folder, which makes the file visible only with the rest
// of the set.
#include <hydrosim/run/RowSink.h>

#include <atomic>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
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
    // Writes what is left and closes the file; throws OutputError if any write failed.
    void close();
    // Why a write failed ("cannot write FILE: No space left on device"); empty if none did.
    // Valid after close() or once row() has returned false.
    std::string error() const;

private:
    struct Batch {
        std::vector<SampleRecord> rows;
        std::vector<double> signals;   // signalCount_ per row
    };
    void handOff();
    void writerLoop();
    bool writeAll(const std::string& text);
    void stopWriter();

    std::filesystem::path file_;
    int fd_ = -1;
    std::size_t signalCount_ = 0;
    Batch filling_, writing_;
    std::thread writer_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    bool pending_ = false, stop_ = false;
    std::atomic<bool> failed_{false};
    std::string error_;
};

} // namespace hydrosim
