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

} // namespace
} // namespace odesim
