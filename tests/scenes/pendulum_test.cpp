// A scene that is not affine: its closed form is right, the methods that need only Scene run on it at
// their declared orders, and the methods that use the linearisation refuse it at compile time.
#include "scenes/pendulum.hpp"

#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace odesim::test {
namespace {

static_assert(Scene<Pendulum>);
static_assert(!AffineScene<Pendulum>, "the pendulum gives no linearisation");
// The methods that solve with the linearisation require an AffineScene: on the pendulum they do not compile.
static_assert(!MethodFor<BackwardEuler, Pendulum>);
static_assert(!MethodFor<Trapezoid, Pendulum>);
static_assert(!MethodFor<Verlet, Pendulum>);
static_assert(MethodFor<Rk4, Pendulum> && MethodFor<Euler, Pendulum> && MethodFor<SymplecticEuler, Pendulum>);

TEST(Pendulum, ExactSolutionStartsAtRestAtTheta0) {
    const Pendulum p{1.3, 2.0};
    const State<1> s0 = p.exact(0.0);
    EXPECT_NEAR(s0.x(0), 2.0, 1e-14);
    EXPECT_NEAR(s0.v(0), 0.0, 1e-14);
}

TEST(Pendulum, ExactSolutionSatisfiesTheOde) {
    const Pendulum p{1.3, 2.0};
    const double h = 1e-4;
    for (double t : {0.3, 1.7, 4.1, 9.5}) {
        const State<1> s = p.exact(t);
        // θ' by central differences of θ; θ'' by central differences of θ'.
        const double dtheta = (p.exact(t + h).x(0) - p.exact(t - h).x(0)) / (2 * h);
        const double ddtheta = (p.exact(t + h).v(0) - p.exact(t - h).v(0)) / (2 * h);
        EXPECT_NEAR(dtheta, s.v(0), 1e-7) << "t = " << t;
        EXPECT_NEAR(ddtheta, p.acceleration(s.x, s.v)(0), 1e-7) << "t = " << t;
    }
}

TEST(Pendulum, EnergyOfTheExactSolutionIsConstant) {
    const Pendulum p{1.3, 2.0};
    auto energy = [&](const State<1>& s) {
        return 0.5 * s.v(0) * s.v(0) - p.omega0_per_s * p.omega0_per_s * std::cos(s.x(0));
    };
    const double e0 = energy(p.exact(0.0));
    for (double t = 0.0; t < 20.0; t += 0.37) {
        EXPECT_NEAR(energy(p.exact(t)), e0, 1e-12) << "t = " << t;
    }
}

template <class M>
class PendulumMethod : public ::testing::Test {};
TYPED_TEST_SUITE(PendulumMethod, AllMethods);

/// Every method of the registry that accepts the pendulum converges on it at its declared order (the
/// largest error over 5 s at N = 200, 400, 800, 1600 steps, in the asymptotic range of every method); one
/// that refuses it runs on the affine scenes.
TYPED_TEST(PendulumMethod, RunsAtItsDeclaredOrderOrRequiresAnAffineScene) {
    using M = TypeParam;
    if constexpr (MethodFor<M, Pendulum>) {
        const Pendulum p{1.0, 1.0};
        const double t_end = 5.0;
        std::vector<double> dt;
        std::vector<double> err;
        for (int n : {200, 400, 800, 1600}) {
            Horizon h;
            h.t_end_s = t_end;
            Comparison<Pendulum> c(p);
            const Outcome out = integrate<M>(p, t_end / n, h, NoEvent{}, c);
            ASSERT_EQ(out.status, Status::completed);
            dt.push_back(t_end / n);
            err.push_back(c.max_error_m());
        }
        EXPECT_NEAR(loglog_slope(dt, err), M::order, 0.15) << M::name;
    } else {
        static_assert(MethodFor<M, Spring> && MethodFor<M, Cannon>, "runs on the affine scenes");
        EXPECT_TRUE(M::implicit || M::symplectic) << M::name << " refuses a scene that is not affine";
    }
}

} // namespace
} // namespace odesim::test
