// median_ns_per_step: it runs the integration in batches until it has measured long enough, and a run that
// is already long enough is timed once.
#include "analysis/timing.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

namespace odesim {
namespace {

TEST(MedianNsPerStep, RepeatsShortRunsInBatchesAndReportsPerStep) {
    int runs = 0;
    const double ns = median_ns_per_step(
        [&] {
            ++runs;
            volatile double x = 0.0;
            for (int i = 0; i < 1000; ++i) {
                x = x + 1.0;
            }
            return std::int64_t{1000};
        },
        0.002);
    EXPECT_GT(runs, 5) << "at least 5 batches after the warm-up";
    EXPECT_GT(ns, 0.0);
    EXPECT_LT(ns, 1e6) << "per step, not per run";
}

TEST(MedianNsPerStep, ALongRunIsTimedOnce) {
    int runs = 0;
    const double ns = median_ns_per_step(
        [&] {
            ++runs;
            std::this_thread::sleep_for(std::chrono::milliseconds(3));
            return std::int64_t{1};
        },
        0.002);
    EXPECT_EQ(runs, 1);
    EXPECT_GE(ns, 3e6);
}

TEST(MedianNsPerStep, NoStepsGiveZero) {
    EXPECT_EQ(median_ns_per_step([] { return std::int64_t{0}; }, 1e-4), 0.0);
}

// The seed's protocol: three warm-up runs, then at least 10 timed ones and at least the time asked for.
TEST(TimeRepeated, WarmsUpThenRepeatsAtLeastTenTimes) {
    int runs = 0;
    const RepeatedTiming t = time_repeated(
        [&] {
            ++runs;
            Outcome o;
            o.steps = 7;
            return o;
        },
        0.0);
    EXPECT_EQ(t.repeats, 10);
    EXPECT_EQ(runs, 13) << "3 warm-up runs and 10 timed";
    EXPECT_LE(t.min_us, t.median_us);
    EXPECT_LE(t.median_us, t.max_us);
    EXPECT_EQ(t.last.steps, 7);
    int slow = 0;
    const RepeatedTiming u = time_repeated(
        [&] {
            ++slow;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            return Outcome{};
        },
        0.03);
    EXPECT_GE(u.repeats, 10);
    EXPECT_GE(u.min_us, 2000.0) << "each run timed alone, in microseconds";
    EXPECT_GE(static_cast<double>(u.repeats) * u.max_us, 30000.0) << "at least the time asked for";
}

} // namespace
} // namespace odesim
