// A run's measurement: the timing of a long run reruns only its first steps.
#include "cli/scenes/measure_loops.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace odesim::cli {
namespace {

TEST(TimingHorizon, AShortRunIsTimedWhole) {
    Horizon closed;
    closed.t_end_s = 20.0;
    const Horizon timed = timing_horizon(closed, 2000, 0.01);
    EXPECT_EQ(timed.t_end_s, 20.0);
    EXPECT_EQ(timed.max_steps, closed.max_steps);
    const Horizon open; // a flight: it ends at its event
    EXPECT_EQ(timing_horizon(open, timing_steps_max, 1e-5).max_steps, open.max_steps);
}

TEST(TimingHorizon, ALongRunIsTimedOnItsFirstSteps) {
    Horizon closed;
    closed.t_end_s = 90.0;
    const Horizon timed = timing_horizon(closed, 900'000'000, 1e-7);
    const StepPlan plan = plan_steps(timed, 1e-7);
    EXPECT_EQ(plan.full_steps, timing_steps_max);
    EXPECT_EQ(plan.last_step_s, 0.0);

    const Horizon open;
    const Horizon flight = timing_horizon(open, 2'900'000, 1e-6);
    EXPECT_EQ(flight.t_end_s, std::numeric_limits<double>::infinity());
    EXPECT_EQ(plan_steps(flight, 1e-6).full_steps, timing_steps_max);
}

} // namespace
} // namespace odesim::cli
