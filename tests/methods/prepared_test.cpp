// Prepared steps: the loop's stepper (the implicit methods and Verlet factor their matrix once per run,
// and once more for a shortened last step) gives what stepping with M::step, which factors at every
// step, gives, to round-off.
#include "support.hpp"

#include <algorithm>

namespace odesim::test {
namespace {

static_assert(PreparedMethodFor<BackwardEuler, Cannon> && PreparedMethodFor<BackwardEuler, Spring>);
static_assert(PreparedMethodFor<Trapezoid, Cannon> && PreparedMethodFor<Trapezoid, Spring>);
static_assert(PreparedMethodFor<Verlet, Cannon> && PreparedMethodFor<Verlet, Spring>);
static_assert(!PreparedMethodFor<Rk4, Cannon>, "an explicit method has nothing to prepare");

/// The final state of the loop, as its observer sees it.
template <Scene S>
struct Last {
    typename S::StateType state;
    void operator()(std::int64_t /*n*/, double /*t_s*/, const typename S::StateType& s) { state = s; }
    void finish(std::int64_t /*n*/, double /*t_s*/, const typename S::StateType& s) { state = s; }
};

/// Largest |a - b| over x and v, relative to the largest |b| (at least 1).
template <class St>
double relative_difference(const St& a, const St& b) {
    const double scale = std::max({1.0, b.x.cwiseAbs().maxCoeff(), b.v.cwiseAbs().maxCoeff()});
    return std::max((a.x - b.x).cwiseAbs().maxCoeff(), (a.v - b.v).cwiseAbs().maxCoeff()) / scale;
}

/// The loop over [0, t_end] against M::step called step by step on the same plan.
template <Method M, Scene S>
void loop_matches_step_by_step(const S& scene, double dt_s, double t_end_s) {
    Horizon horizon;
    horizon.t_end_s = t_end_s;
    Last<S> last;
    const Outcome out = integrate<M>(scene, dt_s, horizon, NoEvent{}, last);
    ASSERT_EQ(out.status, Status::completed);

    const StepPlan plan = plan_steps(horizon, dt_s);
    typename S::StateType s = scene.initial_state();
    for (std::int64_t n = 0; n < plan.full_steps; ++n) {
        M::step(scene, s, dt_s);
    }
    if (plan.last_step_s > 0.0) {
        M::step(scene, s, plan.last_step_s);
    }
    EXPECT_LE(relative_difference(last.state, s), 1e-12) << M::name << " dt " << dt_s << " t_end " << t_end_s;
}

template <class M>
class Prepared : public ::testing::Test {};
TYPED_TEST_SUITE(Prepared, AllMethods);

TYPED_TEST(Prepared, TheCannonsLoopIsStepByStepToRoundOff) {
    // 1.5 s of the default flight (it lands after about 3.6 s), with and without a shortened last step
    const Cannon cannon{CannonParams{}};
    loop_matches_step_by_step<TypeParam>(cannon, 0.01, 1.5);
    loop_matches_step_by_step<TypeParam>(cannon, 0.007, 1.5);
}

TYPED_TEST(Prepared, TheSpringsLoopIsStepByStepToRoundOff) {
    SpringParams damped;
    damped.damping_kg_per_s = 2.0;
    for (const SpringParams& p : {SpringParams{}, damped}) {
        const Spring spring(p);
        loop_matches_step_by_step<TypeParam>(spring, 0.01, 10.0);
        loop_matches_step_by_step<TypeParam>(spring, 0.07, 10.0); // 142 steps of 0.07 s, then 0.06 s
    }
}

} // namespace
} // namespace odesim::test
