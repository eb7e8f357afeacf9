// The benchmark's ratio table: a reporter that passes every run on to Google Benchmark's own display
// reporter, keeps each benchmark's real time per unit of work, and prints the ratios from them.
#pragma once

#include <benchmark/benchmark.h>

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace odesim::bench {

/// The median of `values` (the mean of the middle two for an even count); values must not be empty.
double median(std::vector<double> values);

/// Name of the user counter holding the units of work (steps or rows) one iteration does.
inline constexpr const char* units_counter = "units_per_iter";

/// One ratio of the table: ours ÷ the fastest of its references that ran, each in real time per unit of
/// work, with an optional target (the ratio must be at most this).
struct RatioSpec {
    std::string_view label;
    std::string_view ours;                    ///< benchmark name
    std::vector<std::string_view> references; ///< benchmark names; the fastest is the reference
    std::optional<double> target;
};

/// Forwards every call to `display` (the reporter --benchmark_format asks for, console by default) and
/// records, per benchmark, the real time per unit of work: the median over repetitions when several ran,
/// from the aggregates when only those are shown.
class RatioReporter : public benchmark::BenchmarkReporter {
public:
    explicit RatioReporter(benchmark::BenchmarkReporter* display) : display_(display) {}

    bool ReportContext(const Context& context) override;
    void ReportRuns(const std::vector<Run>& runs) override;
    void Finalize() override { display_->Finalize(); }

    /// True once benchmarks have run (not with --benchmark_list_tests, nor when the filter matched none).
    bool ran() const { return ran_; }

    /// The display reporter's own stream for the console format; stderr for json and csv, which keep
    /// stdout machine-readable.
    std::ostream& table_stream() const;

    /// Nanoseconds per unit of work of a benchmark of this run, or nothing when it did not run.
    std::optional<double> ns_per_unit(std::string_view name) const;

    /// The table: one line per ratio, "met", "missed by X %" or why it could not be computed.
    void print_table(std::ostream& out, const std::vector<RatioSpec>& ratios) const;

private:
    struct Times {
        std::vector<double> repetitions_ns; ///< one per repetition
        std::optional<double> median_ns;    ///< the "median" aggregate
        std::optional<double> mean_ns;      ///< the "mean" aggregate
        bool failed = false;                ///< SkipWithError
    };

    benchmark::BenchmarkReporter* display_;
    std::map<std::string, Times, std::less<>> times_;
    bool ran_ = false;
};

} // namespace odesim::bench
