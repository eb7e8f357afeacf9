// Timing of the integration alone: repeated runs after a warm-up, median nanoseconds per step.
#pragma once

#include "core/integrate.hpp"

#include <cstdint>
#include <functional>

namespace odesim {

/// Where timed runs leave a result, so that the compiler must compute it.
inline thread_local volatile double timing_sink = 0.0; // per thread: a sweep times runs on several

/// Times `run_once` (a callable that integrates once, without output, and returns its step count; called
/// through std::function, which costs one indirect call a run: compiled once, in timing.cpp).
/// Runs are grouped into batches of at least min_total_s / 20 (within [0.1 ms, 1 ms]; the batch size is
/// found during the warm-up), and batches are repeated until at least `min_total_s` has been measured
/// and at least 5 batches; the result is the median over batches of nanoseconds per step. A single run
/// that already takes min_total_s is timed once, as it is: a long run is not repeated five times.
double median_ns_per_step(const std::function<std::int64_t()>& run_once, double min_total_s = 0.02);

/// The seed report's efficiency protocol, as `odesim timing` runs it: three warm-up runs of `once`, then
/// runs until at least min_time_s has been measured and at least 10 runs, each timed alone to the whole
/// nanosecond; their fastest, median and slowest, in microseconds, and how the last run ended.
struct RepeatedTiming {
    std::int64_t repeats = 0;
    double min_us = 0.0;
    double median_us = 0.0;
    double max_us = 0.0;
    Outcome last;
};
RepeatedTiming time_repeated(const std::function<Outcome()>& once, double min_time_s);

} // namespace odesim
