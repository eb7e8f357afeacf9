// Fire control: the two arcs against the textbook closed form, the maximum range, powder solves.
#include "analysis/fire_control.hpp"

#include "support.hpp"

#include <cmath>
#include <numbers>

namespace odesim::test {
namespace {

constexpr double deg = 180.0 / std::numbers::pi;

RangeOf exact_range_of_elevation(CannonParams p) {
    return [p](double el) mutable {
        p.elevation_deg = el;
        return exact_landing(p).range_m();
    };
}

TEST(FireControl, DragFreeArcsAreTheTextbookOnesAndSymmetricAbout45) {
    CannonParams p;
    p.drag_kg_per_s = 0.0;
    const double v = Cannon(p).muzzle_speed_mps();
    const RangeOf range = exact_range_of_elevation(p);
    const Maximum best = maximise(range, 1e-6, 90.0);
    EXPECT_NEAR(best.at, 45.0, 1e-4);
    EXPECT_NEAR(best.range_m, v * v / 9.81, 1e-9);
    for (double target : {5.0, 20.0, 40.0}) {
        // R = v²·sin(2θ)/g: θ_low = asin(g·R/v²)/2, θ_high = 90° - θ_low
        const double low = 0.5 * std::asin(9.81 * target / (v * v)) * deg;
        const std::optional<double> lo = solve(range, target, 1e-6, best.at);
        const std::optional<double> hi = solve(range, target, best.at, 90.0);
        ASSERT_TRUE(lo && hi);
        EXPECT_NEAR(*lo, low, 1e-9);
        EXPECT_NEAR(*hi, 90.0 - low, 1e-9);
        EXPECT_NEAR(*lo + *hi, 90.0, 1e-9);
    }
}

TEST(FireControl, WithDragTheMaximumRangeIsBelow45) {
    for (double drag : {0.1, 2.0, 50.0}) {
        CannonParams p;
        p.drag_kg_per_s = drag;
        const Maximum best = maximise(exact_range_of_elevation(p), 1e-6, 90.0);
        EXPECT_LT(best.at, 45.0) << drag;
        EXPECT_GT(best.at, 0.0) << drag;
    }
}

TEST(FireControl, SimulatedSolutionsLandOnTheTarget) {
    CannonParams p;
    p.drag_kg_per_s = 0.1;
    const RangeOf simulated = [p](double el) mutable {
        p.elevation_deg = el;
        return simulated_landing<Rk4>(p, 0.01, 1'000'000).range_m();
    };
    const Maximum best = maximise(simulated, 1e-6, 90.0);
    for (double target : {3.0, 25.0}) {
        for (auto bracket : {std::pair{1e-6, best.at}, std::pair{best.at, 90.0}}) {
            const std::optional<double> el = solve(simulated, target, bracket.first, bracket.second);
            ASSERT_TRUE(el);
            EXPECT_NEAR(simulated(*el), target, 1e-9 * target);
        }
    }
    EXPECT_FALSE(solve(simulated, best.range_m * 1.01, 1e-6, best.at)); // beyond reach: no sign change
}

TEST(FireControl, MorePowderReachesFurther) {
    CannonParams p;
    p.drag_kg_per_s = 2.0;
    const RangeOf by_powder = [p](double kg) mutable {
        p.powder_kg = kg;
        return exact_landing(p).range_m();
    };
    EXPECT_LT(by_powder(1.0), by_powder(2.0));
    const std::optional<double> kg = solve(by_powder, 10.0, 1e-6, 100.0);
    ASSERT_TRUE(kg);
    EXPECT_NEAR(by_powder(*kg), 10.0, 1e-9);
}

} // namespace
} // namespace odesim::test
