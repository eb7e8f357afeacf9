// FixedPower against std::pow, to the bounds fixed_power.hpp states: every exponent the controllers use
// (|p| ≤ 1/4) and the ends of ±1/2, over the whole range of x it takes, its table's ends and the
// significand's, and outside the range (infinity, a NaN, a negative x).
#include "core/fixed_power.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace odesim {
namespace {

TEST(FixedPower, MatchesStdPowToItsStatedAccuracyOverItsRange) {
    std::vector<double> exponents{-0.5, 0.5, 0.25};
    for (int k = 2; k <= 9; ++k) { // Controller::gains: k = q + 1
        exponents.push_back(-1.0 / (2.0 * k));
        exponents.push_back(-0.85 / (2.0 * k));
        exponents.push_back(0.1 / k);
    }
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> log2_x(FixedPower::min_exponent, FixedPower::max_exponent + 1);
    for (const double p : exponents) {
        const FixedPower power(p);
        double worst = 0.0;
        auto check = [&](double x) {
            const double exact = std::pow(x, p);
            worst = std::max(worst, std::abs(power(x) - exact) / exact);
        };
        for (int i = 0; i < 20000; ++i) {
            check(std::exp2(log2_x(random)));
        }
        for (int e = FixedPower::min_exponent; e <= FixedPower::max_exponent; ++e) {
            check(std::ldexp(1.0, e));                      // m = 1: t = −1
            check(std::ldexp(std::nextafter(2.0, 0.0), e)); // m just below 2: t → 1
            check(std::ldexp(1.5, e));                      // t = 0
        }
        EXPECT_LT(worst, std::abs(p) <= 0.25 ? 1.5e-7 : 5e-7) << "p = " << p; // fixed_power.hpp's bounds
        // Outside the range, the nearer end's value.
        EXPECT_EQ(power(1e-300), power(std::ldexp(1.0, FixedPower::min_exponent))) << p;
        EXPECT_EQ(power(1e300), power(std::nextafter(std::ldexp(1.0, FixedPower::max_exponent + 1), 0.0)))
            << p;
        // Infinity at the upper end; a NaN and a negative x at the lower, so that the table is never read
        // outside.
        EXPECT_EQ(power(std::numeric_limits<double>::infinity()), power(1e300)) << p;
        EXPECT_EQ(power(std::numeric_limits<double>::quiet_NaN()), power(1e-300)) << p;
        EXPECT_EQ(power(-1.0), power(1e-300)) << p;
    }
}

TEST(FixedPower, TheZerothPowerIsExactlyOne) {
    const FixedPower one(0.0);
    for (const double x : {1e-30, 0.3, 1.0, 7.0, 1e30}) {
        EXPECT_EQ(one(x), 1.0);
    }
}

} // namespace
} // namespace odesim
