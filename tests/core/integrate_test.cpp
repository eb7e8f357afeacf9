// The time loop: integer step counts, the last step landing on t_end, divergence as a result.
#include "support.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace odesim::test {
namespace {

/// Records every (n, t) the loop reports, and the finish() call.
struct Recorder {
    std::vector<std::int64_t> n;
    std::vector<double> t;
    std::vector<State<1>> states;
    std::int64_t finish_n = -1;
    double finish_t = -1;
    void operator()(std::int64_t step, double t_s, const State<1>& s) {
        n.push_back(step);
        t.push_back(t_s);
        states.push_back(s);
    }
    void finish(std::int64_t step, double t_s, const State<1>& /*s*/) {
        finish_n = step;
        finish_t = t_s;
    }
};

Horizon until(double t_end_s) {
    Horizon h;
    h.t_end_s = t_end_s;
    return h;
}

TEST(PlanSteps, DividingStepTakesNoExtraStep) {
    const StepPlan p = plan_steps(until(20.0), 0.01); // 20/0.01 is 2000 only to round-off
    EXPECT_EQ(p.full_steps, 2000);
    EXPECT_EQ(p.last_step_s, 0.0);
}

TEST(PlanSteps, NonDividingStepEndsWithAShorterStep) {
    const StepPlan p = plan_steps(until(20.0), 0.03);
    EXPECT_EQ(p.full_steps, 666);
    EXPECT_NEAR(p.last_step_s, 20.0 - 666 * 0.03, 1e-12);
    EXPECT_GT(p.last_step_s, 0.0);
}

TEST(Integrate, TimesComeFromTheStepCountAndTheLastIsTEnd) {
    const Spring spring{SpringParams{}};
    Recorder rec;
    const Outcome out = integrate<Rk4>(spring, 0.03, until(20.0), NoEvent{}, rec);
    EXPECT_EQ(out.status, Status::completed);
    EXPECT_EQ(out.steps, 667);
    EXPECT_EQ(out.rhs_evals, 667 * 4);
    ASSERT_EQ(rec.t.size(), 668u);
    for (std::size_t i = 0; i + 1 < rec.t.size(); ++i) {
        EXPECT_EQ(rec.n[i], static_cast<std::int64_t>(i));
        // The double nearest the decimal n·0.03 (no accumulated sum, no binary noise such as
        // 0.09 -> 0.09000000000000001): (3n)/100, correctly rounded.
        EXPECT_EQ(rec.t[i], static_cast<double>(3 * i) / 100.0);
    }
    EXPECT_EQ(rec.t.back(), 20.0);
    EXPECT_EQ(rec.finish_n, 667);
    EXPECT_EQ(rec.finish_t, 20.0);
    EXPECT_EQ(out.t_end_s, 20.0);
}

TEST(Integrate, ShortLastStepKeepsTheMethodsAccuracy) {
    // RK4 over 20 s with a remainder step: the final error is as small as the trajectory's.
    const Spring spring{SpringParams{}};
    Comparison<Spring> cmp(spring);
    integrate<Rk4>(spring, 0.03, until(20.0), NoEvent{}, cmp);
    EXPECT_LT(cmp.error_m(), 1e-5);
}

TEST(Integrate, DividingStepEndsExactlyAtTEnd) {
    const Spring spring{SpringParams{}};
    Recorder rec;
    integrate<Euler>(spring, 0.1, until(3.0), NoEvent{}, rec); // 3/0.1 = 29.999999999999996
    EXPECT_EQ(rec.n.back(), 30);
    EXPECT_EQ(rec.t.back(), 3.0);
}

TEST(Integrate, DivergenceEndsTheRunBeforeAnUnboundedState) {
    // Explicit Euler grows every step on an undamped spring: |R| = √(1 + ω²h²).
    const Spring spring{SpringParams{}};
    Horizon h = until(1e6);
    h.divergence_limit = 1e6;
    Recorder rec;
    const Outcome out = integrate<Euler>(spring, 1.0, h, NoEvent{}, rec);
    EXPECT_EQ(out.status, Status::diverged);
    EXPECT_LT(out.steps, 1000);
    EXPECT_EQ(static_cast<std::int64_t>(rec.states.size()), out.steps); // the unbounded state is not observed
    for (const State<1>& s : rec.states) {
        EXPECT_TRUE(is_bounded(s, 1e6));
    }
    EXPECT_EQ(rec.finish_n, out.steps - 1);
    EXPECT_EQ(rec.finish_t, static_cast<double>(out.steps - 1) * 1.0);
}

TEST(Integrate, NonFiniteStatesCountAsUnbounded) {
    State<1> s;
    s.x(0) = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(is_bounded(s, 1e100));
    s.x(0) = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(is_bounded(s, 1e100));
    s.x(0) = 1.0;
    EXPECT_TRUE(is_bounded(s, 1e100));
}

/// Each of the 2·D components of a state, alone out of bounds, fails the check, in either sign, at the
/// limit itself and when not finite; just below the limit passes.
template <int D>
void expect_every_component_checked() {
    constexpr double limit = 1e6;
    const double below = std::nextafter(limit, 0.0);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 2 * D; ++i) {
        for (const double bad : {limit, -limit, 2 * limit, nan, inf, -inf}) {
            State<D> s;
            for (int j = 0; j < D; ++j) {
                s.x(j) = (j % 2 == 0 ? 1.0 : -1.0) * (j + 1);
                s.v(j) = (j % 2 == 0 ? -1.0 : 1.0) * (j + 1 + D);
            }
            (i < D ? s.x(i) : s.v(i - D)) = bad;
            EXPECT_FALSE(is_bounded(s, limit)) << "D = " << D << ", component " << i << " = " << bad;
            (i < D ? s.x(i) : s.v(i - D)) = i % 2 == 0 ? below : -below;
            EXPECT_TRUE(is_bounded(s, limit)) << "D = " << D << ", component " << i;
        }
    }
}

TEST(Integrate, EveryComponentIsCheckedAgainstTheLimit) {
    // The check compares the components in pairs, within x and within v, and for an odd D the last x and
    // the last v each with itself (just below the limit, their doubled sum fails the quick test and the
    // comparisons decide): the spring's 1D state, a 2D one (no odd pair) and the cannon's 3D one.
    expect_every_component_checked<1>();
    expect_every_component_checked<2>();
    expect_every_component_checked<3>();
}

TEST(Integrate, OpenHorizonWithoutItsEventRunsOutOfSteps) {
    const Spring spring{SpringParams{}};
    Horizon h;
    h.max_steps = 50;
    Recorder rec;
    const Outcome out = integrate<Rk4>(spring, 0.01, h, NoEvent{}, rec);
    EXPECT_EQ(out.status, Status::diverged);
    EXPECT_TRUE(out.out_of_steps);
    EXPECT_EQ(out.steps, 50);
    EXPECT_EQ(rec.finish_n, 50);
}

} // namespace
} // namespace odesim::test
