// Ground impact: the Hermite-located impact row, and the drag-free flight landing where the closed form says.
#include "core/hermite.hpp"
#include "support.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace odesim::test {
namespace {

/// Keeps the last two states the loop reports, and their times.
struct LastTwo {
    State<3> before;
    State<3> last;
    double t_before = 0;
    double t_last = 0;
    void operator()(std::int64_t /*n*/, double t_s, const State<3>& s) {
        before = last;
        t_before = t_last;
        last = s;
        t_last = t_s;
    }
    void finish(std::int64_t, double, const State<3>&) {}
};

TEST(Hermite, IsExactForCubics) {
    // p(t) = 2 - t + 3t² - t³ on [0.5, 0.9], p' = -1 + 6t - 3t²
    auto p = [](double t) { return 2 - t + 3 * t * t - t * t * t; };
    auto dp = [](double t) { return -1 + 6 * t - 3 * t * t; };
    const double t0 = 0.5;
    const double h = 0.4;
    for (double s : {0.0, 0.25, 0.6, 1.0}) {
        EXPECT_NEAR(hermite(p(t0), dp(t0), p(t0 + h), dp(t0 + h), h, s), p(t0 + s * h), 1e-14);
    }
}

TEST(Hermite, QuinticIsExactForQuinticsAndSixthOrderOnASine) {
    // p(t) = 1 + 2t − t² + 0.5t³ − 2t⁴ + t⁵ on [0.5, 0.9]
    auto p = [](double t) { return 1 + t * (2 + t * (-1 + t * (0.5 + t * (-2 + t)))); };
    auto dp = [](double t) { return 2 + t * (-2 + t * (1.5 + t * (-8 + 5 * t))); };
    auto ddp = [](double t) { return -2 + t * (3 + t * (-24 + 20 * t)); };
    const double t0 = 0.5;
    const double h = 0.4;
    for (double s : {0.0, 0.25, 0.6, 1.0}) {
        EXPECT_NEAR(quintic_hermite(p(t0), dp(t0), ddp(t0), p(t0 + h), dp(t0 + h), ddp(t0 + h), h, s),
                    p(t0 + s * h), 1e-14);
    }
    // sin on steps of h: the error at mid-step is sin⁽⁶⁾(ξ)/720·h⁶/64, within h⁶/46080 and above a third
    // of it (|sin ξ| near 1 around t = 1.5); halving h divides it by about 2⁶.
    auto mid_error = [](double step) {
        const double a = 1.5 - step / 2;
        const double b = a + step;
        return std::abs(quintic_hermite(std::sin(a), std::cos(a), -std::sin(a), std::sin(b), std::cos(b),
                                        -std::sin(b), step, 0.5) -
                        std::sin(1.5));
    };
    for (double step : {0.4, 0.2}) {
        EXPECT_LE(mid_error(step), std::pow(step, 6) / 46080);
        EXPECT_GE(mid_error(step), std::pow(step, 6) / 46080 / 3);
    }
    EXPECT_NEAR(mid_error(0.4) / mid_error(0.2), 64.0, 2.0);
}

// The impact's root on descending arcs of every steepness, from just above the ground to high up: the
// returned s is a sign change at adjacent doubles (the height above 0 one double below, at or below 0 on
// it), within 4 doubles of the one bisection to adjacent doubles finds (where the computed cubic is only
// round-off, several doubles in a row may change its sign: either is a root), in at most 14 evaluations
// (5 to 11 but one) where the arc meets the ground at a slant, against bisection's 53 to 86. Near a
// tangent touch (a nanometre up, no vertical speed) Newton's method converges only linearly, and the
// halving steps take over: there it takes 13 to 24, still fewer than bisection.
TEST(GroundImpact, TheRootIsASignChangeAtAdjacentDoublesInAFewEvaluations) {
    int cases = 0;
    int slanted = 0;
    int slanted_evaluations = 0;
    for (double y0 : {1e-9, 1e-3, 0.3, 2.0, 40.0}) {
        for (double dy0 : {-30.0, -1.0, 0.0, 0.5, 8.0}) {
            for (double h : {1e-4, 0.01, 0.3}) {
                const double dy1 = dy0 - 9.81 * h - 2.0 * y0 / h; // steeper at the end: it lands
                const double y1 = y0 + 0.5 * (dy0 + dy1) * h;
                if (!(y1 <= 0.0)) {
                    continue;
                }
                int evaluations = 0;
                auto height = [&](double s) {
                    ++evaluations;
                    return std::pair{hermite(y0, dy0, y1, dy1, h, s), hermite_slope(y0, dy0, y1, dy1, h, s)};
                };
                const double s = GroundImpact::first_at_or_below(height);
                const int newton = evaluations;
                EXPECT_LE(height(s).first, 0.0);
                EXPECT_GT(height(std::nextafter(s, 0.0)).first, 0.0);
                evaluations = 0;
                double lo = 0.0;
                double hi = 1.0;
                for (double mid = 0.5; mid > lo && mid < hi; mid = 0.5 * (lo + hi)) {
                    (height(mid).first > 0.0 ? lo : hi) = mid;
                }
                const int bisection = evaluations;
                const double ulp = std::nextafter(hi, 2.0) - hi;
                EXPECT_LE(std::abs(s - hi), 4 * ulp) << y0 << " " << dy0 << " " << h;
                const bool tangent = y0 < 1e-6 && dy0 == 0.0;
                EXPECT_LE(newton, tangent ? bisection : 14) << y0 << " " << dy0 << " " << h;
                slanted_evaluations += tangent ? 0 : newton;
                slanted += tangent ? 0 : 1;
                EXPECT_GE(bisection, 50);
                ++cases;
            }
        }
    }
    EXPECT_GE(cases, 40);
    EXPECT_LE(slanted_evaluations, 8 * slanted); // 7.4 on average
}

TEST(GroundImpact, ImpactRowIsOnTheGroundInsideTheLastStep) {
    for (double drag : {0.0, 0.3, 50.0}) {
        CannonParams p;
        p.drag_kg_per_s = drag;
        p.azimuth_deg = 25.0;
        const Cannon cannon(p);
        LastTwo rec;
        const double dt = 0.05;
        const Outcome out = integrate<Midpoint>(cannon, dt, Horizon{}, GroundImpact{}, rec);
        ASSERT_EQ(out.status, Status::landed);
        EXPECT_EQ(rec.last.x.y(), 0.0);
        EXPECT_GT(rec.t_last, rec.t_before);
        EXPECT_LE(rec.t_last, rec.t_before + dt);
        EXPECT_GT(rec.before.x.y(), 0.0);
        // x and z only grow along this flight (azimuth 25°): the impact is beyond the last step above ground
        // and within one step's travel of it
        for (int axis : {0, 2}) {
            EXPECT_GE(rec.last.x(axis), rec.before.x(axis));
            EXPECT_LE(rec.last.x(axis) - rec.before.x(axis), dt * cannon.muzzle_speed_mps());
        }
        EXPECT_LT(rec.last.v.y(), 0.0);
        EXPECT_EQ(out.t_end_s, rec.t_last);
        EXPECT_EQ(out.rhs_evals, out.steps * Midpoint::stages + GroundImpact::evaluations);
    }
}

TEST(GroundImpact, DragFreeRk4LandsWhereTheClosedFormSays) {
    // Without drag the trajectory is a parabola: RK4 (and the cubic Hermite) reproduce it exactly,
    // so what remains is round-off.
    CannonParams p;
    p.drag_kg_per_s = 0.0;
    p.azimuth_deg = 40.0;
    const Cannon cannon(p);
    for (double dt : {0.01, 0.05, 0.1, 0.37}) {
        LastTwo rec;
        integrate<Rk4>(cannon, dt, Horizon{}, GroundImpact{}, rec);
        const double t_exact = cannon.exact_impact_time_s();
        const State<3> exact = cannon.exact(t_exact);
        EXPECT_NEAR(rec.t_last, t_exact, 1e-13 * t_exact) << dt;
        EXPECT_LT((rec.last.x - exact.x).norm(), 1e-12 * exact.x.norm()) << dt;
        EXPECT_LT((rec.last.v - exact.v).norm(), 1e-12 * exact.v.norm()) << dt;
    }
}

TEST(GroundImpact, FirstStepBelowGroundIsLocatedAfterTheMuzzle) {
    // A step longer than the whole flight: y_1 < 0 from y_0 = 0; the impact is the root after t = 0.
    CannonParams p;
    p.drag_kg_per_s = 0.0;
    const Cannon cannon(p);
    LastTwo rec;
    const Outcome out = integrate<Rk4>(cannon, 10.0, Horizon{}, GroundImpact{}, rec);
    ASSERT_EQ(out.status, Status::landed);
    EXPECT_EQ(out.steps, 1);
    EXPECT_NEAR(rec.t_last, cannon.exact_impact_time_s(), 1e-12);
}

TEST(GroundImpact, ImpactLocationConvergesAtTheMethodsOrder) {
    CannonParams p;
    p.drag_kg_per_s = 2.0; // at 50 kg/s the range saturates at vx0·m/b and the impact error vanishes
    const Cannon cannon(p);
    const State<3> exact = cannon.exact(cannon.exact_impact_time_s());
    auto impact_error = [&](double dt) {
        LastTwo rec;
        integrate<Rk4>(cannon, dt, Horizon{}, GroundImpact{}, rec);
        return (rec.last.x - exact.x).norm();
    };
    EXPECT_NEAR(
        loglog_slope({0.04, 0.02, 0.01}, {impact_error(0.04), impact_error(0.02), impact_error(0.01)}), 4.0,
        0.3);
}

} // namespace
} // namespace odesim::test
