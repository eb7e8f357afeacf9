// Timing of the integration alone: repeated runs after a warm-up, median nanoseconds per step.
#include "analysis/timing.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

namespace odesim {

double median_ns_per_step(const std::function<std::int64_t()>& run_once, double min_total_s) {
    using clock = std::chrono::steady_clock;
    auto time_batch = [&](std::int64_t runs, std::int64_t& steps) {
        steps = 0;
        const auto start = clock::now();
        for (std::int64_t i = 0; i < runs; ++i) {
            steps += run_once();
        }
        return std::chrono::duration<double>(clock::now() - start).count();
    };
    auto per_step_ns = [](double seconds, std::int64_t steps) {
        return steps > 0 ? seconds * 1e9 / static_cast<double>(steps) : 0.0;
    };
    const double batch_s = std::clamp(min_total_s / 20.0, 1e-4, 1e-3);
    std::int64_t steps = 0;
    std::int64_t batch = 1;
    double seconds = time_batch(batch, steps);
    if (seconds >= min_total_s) {
        return per_step_ns(seconds, steps);
    }
    while (seconds < batch_s && batch < (std::int64_t{1} << 40)) {
        batch *= 2; // warm-up, and the batch size that reaches batch_s
        seconds = time_batch(batch, steps);
    }
    std::vector<double> ns_per_step;
    double total_s = 0.0;
    while (total_s < min_total_s || ns_per_step.size() < 5) {
        seconds = time_batch(batch, steps);
        total_s += seconds;
        ns_per_step.push_back(per_step_ns(seconds, steps));
    }
    const auto mid = ns_per_step.begin() + static_cast<std::ptrdiff_t>(ns_per_step.size() / 2);
    std::nth_element(ns_per_step.begin(), mid, ns_per_step.end());
    return *mid;
}

RepeatedTiming time_repeated(const std::function<Outcome()>& once, double min_time_s) {
    for (int i = 0; i < 3; ++i) {
        once(); // warm-up
    }
    using clock = std::chrono::steady_clock;
    RepeatedTiming t;
    std::vector<double> us; // one figure per timed run
    double total_s = 0.0;
    while (total_s < min_time_s || us.size() < 10) {
        const auto start = clock::now();
        t.last = once();
        // whole nanoseconds to microseconds: 2155 ns prints as 2.155, not 2.1550000000000002
        const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - start);
        total_s += static_cast<double>(ns.count()) * 1e-9;
        us.push_back(static_cast<double>(ns.count()) / 1e3);
    }
    std::sort(us.begin(), us.end());
    t.repeats = static_cast<std::int64_t>(us.size());
    t.min_us = us.front();
    t.median_us = us[us.size() / 2];
    t.max_us = us.back();
    return t;
}

} // namespace odesim
