// Convergence order estimation: the fit over the asymptotic range, and a refusal without one.
#include "analysis/convergence.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace odesim {
namespace {

std::vector<double> halvings(double hi, int n) {
    std::vector<double> dt;
    for (int i = 0; i < n; ++i) {
        dt.push_back(hi / std::pow(2.0, i));
    }
    return dt;
}

TEST(EstimateOrder, RecoversAPowerLaw) {
    const std::vector<double> dt = halvings(0.1, 8);
    std::vector<double> err;
    for (double h : dt) {
        err.push_back(3.0 * std::pow(h, 2.0));
    }
    const OrderEstimate e = estimate_order(dt, err, 1e-15, 1.0);
    ASSERT_TRUE(e.order.has_value());
    EXPECT_NEAR(*e.order, 2.0, 1e-12);
    EXPECT_NEAR(e.r2, 1.0, 1e-12);
    EXPECT_EQ(e.points, 8);
    EXPECT_EQ(e.dt_lo_s, dt.back());
    EXPECT_EQ(e.dt_hi_s, dt.front());
}

TEST(EstimateOrder, LeavesOutRoundOffAndSaturation) {
    // saturated at large dt, a round-off plateau at small dt, fourth order between
    const std::vector<double> dt = halvings(1.0, 14);
    std::vector<double> err;
    for (double h : dt) {
        err.push_back(std::min(0.5, std::max(1e-13, 0.2 * std::pow(h, 4.0))));
    }
    const OrderEstimate e = estimate_order(dt, err, 1e-12, 0.1);
    ASSERT_TRUE(e.order.has_value());
    EXPECT_NEAR(*e.order, 4.0, 1e-9);
    EXPECT_GT(e.dt_lo_s, 1e-3); // the plateau is not in the fit
    EXPECT_LT(e.dt_hi_s, 1.0);  // nor the saturated step
}

TEST(EstimateOrder, LeavesOutDivergedRuns) {
    std::vector<double> dt = halvings(0.1, 6);
    std::vector<double> err;
    for (double h : dt) {
        err.push_back(h);
    }
    err[0] = std::numeric_limits<double>::quiet_NaN();
    const OrderEstimate e = estimate_order(dt, err, 1e-15, 1.0);
    ASSERT_TRUE(e.order.has_value());
    EXPECT_NEAR(*e.order, 1.0, 1e-12);
    EXPECT_EQ(e.points, 5);
}

TEST(EstimateOrder, RefusesWithoutAnAsymptoticRange) {
    const std::vector<double> dt = halvings(0.1, 6);
    const std::vector<double> roundoff(dt.size(), 1e-14); // an exact method: every error is round-off
    const OrderEstimate flat = estimate_order(dt, roundoff, 1e-12, 1.0);
    EXPECT_FALSE(flat.order.has_value());
    EXPECT_NE(flat.note.find("no asymptotic range"), std::string::npos);

    std::vector<double> zigzag; // errors that never settle on a slope
    for (std::size_t i = 0; i < dt.size(); ++i) {
        zigzag.push_back(i % 2 == 0 ? 1e-3 : 1e-6);
    }
    const OrderEstimate noisy = estimate_order(dt, zigzag, 1e-12, 1.0);
    EXPECT_FALSE(noisy.order.has_value());
}

// Truncation C·dt⁴ meeting round-off that grows as the steps' count, ε·n: the floor is the step of the
// smallest error, in any order of the steps; a range still falling at its smallest step has none.
TEST(ErrorFloor, IsWhereTheErrorStopsFalling) {
    std::vector<double> dt = halvings(0.1, 14);
    std::vector<double> err;
    for (double h : dt) {
        err.push_back(8.0 * std::pow(h, 4.0) + 1e-16 * 20.0 / h);
    }
    const auto smallest = std::min_element(err.begin(), err.end()) - err.begin();
    ASSERT_GT(smallest, 0);
    ASSERT_LT(smallest, 13); // the minimum inside the range: falling before it, rising after
    std::reverse(dt.begin(), dt.end());
    std::reverse(err.begin(), err.end());
    const std::optional<ErrorFloor> f = error_floor(dt, err);
    ASSERT_TRUE(f.has_value());
    EXPECT_EQ(f->dt_s, dt[static_cast<std::size_t>(13 - smallest)]);
    EXPECT_EQ(f->error, err[static_cast<std::size_t>(13 - smallest)]);

    std::vector<double> falling;
    for (double h : dt) {
        falling.push_back(h * h);
    }
    falling.back() = std::numeric_limits<double>::quiet_NaN(); // a diverged run at the largest step
    EXPECT_FALSE(error_floor(dt, falling).has_value());
    const std::vector<double> level(dt.size(), 1e-16); // level from the start: the largest step
    EXPECT_EQ(error_floor(dt, level)->dt_s, 0.1);
}

// Errors C·rtol^0.9 over seven tolerances, one beneath its own round-off floor, one of a diverged run and
// one saturated: the fit takes the other four, all of them, whatever their local slopes' spread.
TEST(FitTolerance, FitsEveryPointBetweenItsFloorAndTheCeiling) {
    const std::vector<double> rtol{1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10};
    std::vector<double> err;
    for (double r : rtol) {
        err.push_back(3.0 * std::pow(r, 0.9));
    }
    std::vector<double> floor(rtol.size(), 1e-12);
    floor[6] = 1.0; // 1e-10's error is below its floor
    err[2] = std::numeric_limits<double>::quiet_NaN();
    err[0] = 2.0;  // above the ceiling
    err[4] *= 1.5; // off the line: the fit is a least-squares slope, not the neighbours'
    const ToleranceFit fit = fit_tolerance(rtol, err, floor, 1.0);
    ASSERT_TRUE(fit.slope.has_value());
    EXPECT_EQ(fit.used, (std::vector<std::size_t>{1, 3, 4, 5}));
    EXPECT_EQ(fit.rtol_lo, 1e-9);
    EXPECT_EQ(fit.rtol_hi, 1e-5);
    // the line through the four points, by hand: x = log rtol, y = log e
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i : fit.used) {
        sx += std::log(rtol[i]);
        sy += std::log(err[i]);
        sxx += std::log(rtol[i]) * std::log(rtol[i]);
        sxy += std::log(rtol[i]) * std::log(err[i]);
    }
    EXPECT_NEAR(*fit.slope, (4 * sxy - sx * sy) / (4 * sxx - sx * sx), 1e-12);
    EXPECT_GT(std::abs(*fit.slope - 0.9), 1e-3); // the point off the line moved it
    EXPECT_LT(fit.r2, 1.0);
}

TEST(FitTolerance, NeedsThreePoints) {
    const std::vector<double> rtol{1e-4, 1e-6, 1e-8};
    const std::vector<double> err{1e-4, 1e-6, 1e-15};
    const std::vector<double> floor(3, 1e-12);
    const ToleranceFit fit = fit_tolerance(rtol, err, floor, 1.0);
    EXPECT_FALSE(fit.slope.has_value());
    EXPECT_TRUE(fit.used.empty());
    EXPECT_NE(fit.note.find("fewer than 3"), std::string::npos);
}

} // namespace
} // namespace odesim
