// Every method's measured order of convergence on both scenes equals its declared order.
#include "support.hpp"

namespace odesim::test {
namespace {

template <class M>
class Convergence : public ::testing::Test {};
TYPED_TEST_SUITE(Convergence, AllMethods);

// The drag makes the cannon's trajectory non-polynomial, so no method is exact on it
// (drag-free, every second-order method reproduces the parabola to round-off).
TYPED_TEST(Convergence, CannonWithDragMatchesDeclaredOrder) {
    // dt from 0.04/k down by 8, k = drag/mass: asymptotic for every method, above round-off for RK4.
    for (double drag : {2.0, 50.0}) {
        CannonParams p;
        p.drag_kg_per_s = drag;
        const Cannon cannon(p);
        const double dt_hi = 0.04 * p.mass_kg / drag;
        std::vector<double> dts;
        std::vector<double> errs;
        for (double dt = dt_hi; dt > dt_hi / 10; dt /= 2) {
            dts.push_back(dt);
            errs.push_back(cannon_max_error<TypeParam>(cannon, dt));
        }
        EXPECT_NEAR(loglog_slope(dts, errs), TypeParam::order, 0.15) << TypeParam::name << " drag " << drag;
    }
}

TYPED_TEST(Convergence, SpringMatchesDeclaredOrder) {
    for (double damping : {0.0, 3.0}) {
        SpringParams p;
        p.damping_kg_per_s = damping;
        const Spring spring(p);
        std::vector<double> dts;
        std::vector<double> errs;
        for (double dt = 2e-2; dt > 1.5e-3; dt /= 2) {
            dts.push_back(dt);
            errs.push_back(spring_max_error<TypeParam>(spring, dt, 10.0));
        }
        EXPECT_NEAR(loglog_slope(dts, errs), TypeParam::order, 0.15)
            << TypeParam::name << " damping " << damping;
    }
}

} // namespace
} // namespace odesim::test
