// Timing of the integration alone: repeated runs after a warm-up, median nanoseconds per step.
#pragma once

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

} // namespace odesim
