// Comparison with the closed form: the error statistics a summary reports.
#include "support.hpp"

namespace odesim::test {
namespace {

TEST(Comparison, ExactStatesHaveNoError) {
    const Spring spring{SpringParams{}};
    Comparison<Spring> cmp(spring);
    for (std::int64_t n = 0; n <= 10; ++n) {
        const double t = 0.5 * static_cast<double>(n);
        cmp(n, t, spring.exact(t));
    }
    EXPECT_EQ(cmp.count(), 10);
    EXPECT_EQ(cmp.max_error_m(), 0.0);
    EXPECT_EQ(cmp.rms_error_m(), 0.0);
    EXPECT_EQ(cmp.max_energy_error_j(), 0.0);
}

TEST(Comparison, StatisticsSkipTheInitialStateAndFollowTheirDefinitions) {
    const Spring spring{SpringParams{}};
    Comparison<Spring> cmp(spring);
    // errors 0 (n = 0, not counted), then 0.1, 0.3
    const double errs[] = {0.5, 0.1, 0.3};
    for (std::int64_t n = 0; n < 3; ++n) {
        const double t = static_cast<double>(n);
        State<1> s = spring.exact(t);
        s.x(0) += n == 0 ? 0.0 : errs[n];
        cmp(n, t, s);
    }
    EXPECT_EQ(cmp.count(), 2);
    EXPECT_DOUBLE_EQ(cmp.max_error_m(), 0.3);
    EXPECT_DOUBLE_EQ(cmp.mean_error_m(), 0.2);
    EXPECT_DOUBLE_EQ(cmp.rms_error_m(), std::sqrt((0.01 + 0.09) / 2));
    EXPECT_DOUBLE_EQ(cmp.error_m(), 0.3);
    // relative to |p(t_n)| at each state
    const double rel = (0.1 / std::abs(spring.exact(1.0).x(0)) + 0.3 / std::abs(spring.exact(2.0).x(0))) / 2;
    EXPECT_DOUBLE_EQ(cmp.mean_relative_error(), rel);
    EXPECT_DOUBLE_EQ(cmp.max_exact_norm_m(), std::abs(spring.exact(2.0).x(0)));
}

TEST(Comparison, EnergyErrorUsesTheExactSolutionsEnergyAtThatTime) {
    SpringParams p;
    p.damping_kg_per_s = 2.0; // the exact energy decays: compare with E(p(t)), not E(0)
    const Spring spring(p);
    Comparison<Spring> cmp(spring);
    State<1> s = spring.exact(3.0);
    cmp(0, 0.0, spring.exact(0.0));
    cmp(1, 3.0, s);
    EXPECT_EQ(cmp.max_energy_error_j(), 0.0);
    s.v(0) += 1.0;
    cmp(2, 3.0, s);
    EXPECT_NEAR(cmp.max_energy_error_j(), std::abs(spring.energy_j(s) - spring.energy_j(spring.exact(3.0))),
                1e-12);
}

/// The comparison as a time loop's observer, state by state.
template <Scene S>
struct EachState {
    Comparison<S>& c;
    void operator()(std::int64_t n, double t_s, const typename S::StateType& s) { c(n, t_s, s); }
    void finish(std::int64_t n, double t_s, const typename S::StateType& s) { c.finish(n, t_s, s); }
};

/// The same, taking stretches of the grid's states in the loop's registers (core/integrate.hpp's
/// QuietObserver), and counting the states it took so.
template <Scene S>
struct InStretches : EachState<S> {
    std::int64_t* quiet_states;
    struct Quiet {
        typename Comparison<S>::Stretch comparison;
        std::int64_t end;
        std::int64_t taken = 0;
        void operator()(std::int64_t n, const typename S::StateType& s) {
            comparison(n, s);
            ++taken;
        }
    };
    Quiet quiet_from(std::int64_t n) const {
        const auto stretch = this->c.stretch_from(n);
        return {stretch, stretch.end()};
    }
    void resume(const Quiet& q, const typename S::StateType& last) {
        this->c.resume(q.comparison, last);
        *quiet_states += q.taken;
    }
};

template <Scene S>
void expect_same_statistics(const Comparison<S>& a, const Comparison<S>& b) {
    EXPECT_EQ(a.count(), b.count());
    EXPECT_EQ(a.max_error_m(), b.max_error_m());
    EXPECT_EQ(a.mean_error_m(), b.mean_error_m());
    EXPECT_EQ(a.rms_error_m(), b.rms_error_m());
    EXPECT_EQ(a.error_m(), b.error_m());
    EXPECT_EQ(a.mean_relative_error(), b.mean_relative_error());
    EXPECT_EQ(a.max_exact_norm_m(), b.max_exact_norm_m());
    EXPECT_EQ(a.max_energy_error_j(), b.max_energy_error_j());
    EXPECT_EQ(a.max_position_m(), b.max_position_m());
    EXPECT_EQ(a.final_state().x, b.final_state().x);
    EXPECT_EQ(a.exact().x, b.exact().x);
}

/// Measured in stretches or state by state, a run's statistics are the same bits: on the cannon to its
/// ground impact (the event's state off the grid) and on the damped spring to a t_end that dt does not
/// divide (a shortened last step), both with the closed form advanced along the run and anchored.
TEST(Comparison, StretchesInTheLoopsRegistersMeasureWhatEachStateDoes) {
    {
        CannonParams p;
        p.drag_kg_per_s = 5.0;
        const Cannon cannon(p);
        Comparison<Cannon> each(cannon);
        Comparison<Cannon> stretched(cannon);
        each.follow_steps(1e-3);
        stretched.follow_steps(1e-3);
        std::int64_t quiet = 0;
        EachState<Cannon> a{each};
        InStretches<Cannon> b{{stretched}, &quiet};
        const Outcome ra = integrate<Rk4>(cannon, 1e-3, Horizon{}, GroundImpact{}, a);
        const Outcome rb = integrate<Rk4>(cannon, 1e-3, Horizon{}, GroundImpact{}, b);
        EXPECT_EQ(ra.status, Status::landed);
        EXPECT_EQ(ra.steps, rb.steps);
        EXPECT_EQ(ra.t_end_s, rb.t_end_s);
        expect_same_statistics(each, stretched);
        EXPECT_GT(quiet, ra.steps * 9 / 10); // nearly every state taken in a stretch
    }
    {
        SpringParams p;
        p.damping_kg_per_s = 1.0;
        const Spring spring(p);
        Horizon h;
        h.t_end_s = 7.3;
        Comparison<Spring> each(spring);
        Comparison<Spring> stretched(spring);
        each.follow_steps(0.007);
        stretched.follow_steps(0.007);
        std::int64_t quiet = 0;
        EachState<Spring> a{each};
        InStretches<Spring> b{{stretched}, &quiet};
        const Outcome ra = integrate<Heun>(spring, 0.007, h, NoEvent{}, a);
        const Outcome rb = integrate<Heun>(spring, 0.007, h, NoEvent{}, b);
        EXPECT_EQ(ra.steps, rb.steps);
        EXPECT_EQ(rb.t_end_s, 7.3);
        expect_same_statistics(each, stretched);
        EXPECT_GT(each.max_energy_error_j(), 0.0);
        EXPECT_GT(quiet, ra.steps * 9 / 10);
        EXPECT_LT(quiet, ra.steps); // the anchors and the last state are not
    }
}

} // namespace
} // namespace odesim::test
