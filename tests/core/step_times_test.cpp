// t_n is the double nearest the decimal n·dt: printed, it is that decimal.
#include "core/step_times.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>

namespace odesim {
namespace {

/// The decimal n·d·10^-e written out exactly ("35", 2 -> "0.35").
std::string decimal(std::int64_t n_times_d, int e) {
    std::string digits = std::to_string(n_times_d);
    if (e == 0) {
        return digits;
    }
    if (static_cast<int>(digits.size()) <= e) {
        digits.insert(0, static_cast<std::size_t>(e) - digits.size() + 1, '0');
    }
    digits.insert(digits.size() - static_cast<std::size_t>(e), ".");
    return digits;
}

/// Significant digits of a number as fmt prints it ("3.5e-07" -> 2, "0.35" -> 2, "350" -> 2).
int significant_digits(const std::string& text) {
    std::string mantissa = text.substr(0, text.find('e'));
    std::string digits;
    for (char c : mantissa) {
        if (c >= '0' && c <= '9') {
            digits += c;
        }
    }
    const std::size_t first = digits.find_first_not_of('0');
    if (first == std::string::npos) {
        return 0;
    }
    digits = digits.substr(first);
    if (mantissa.find('.') == std::string::npos) {
        digits = digits.substr(0, digits.find_last_not_of('0') + 1);
    }
    return static_cast<int>(digits.size());
}

struct Decimal {
    const char* text;
    std::int64_t d;
    int e;
};

// For steps given as decimals and n up to 10^9: t_n is the double strtod gives for the decimal n·dt (the
// nearest), and fmt's shortest form of it has no more digits than that decimal.
TEST(StepTimes, EachTimeIsTheNearestDoubleToTheDecimal) {
    const Decimal steps[] = {{"0.01", 1, 2},  {"0.07", 7, 2},     {"0.001", 1, 3},    {"0.025", 25, 3},
                             {"1e-06", 1, 6}, {"0.3", 3, 1},      {"2.5e-05", 25, 6}, {"0.02", 2, 2},
                             {"0.5", 5, 1},   {"0.0123", 123, 4}, {"2", 2, 0},        {"0.1", 1, 1}};
    std::mt19937_64 random(20261215);
    std::uniform_int_distribution<std::int64_t> any_n(0, 1'000'000'000);
    for (const Decimal& step : steps) {
        const double dt = std::strtod(step.text, nullptr);
        const StepTimes times(dt);
        ASSERT_EQ(times.digits(), step.d) << step.text;
        std::vector<std::int64_t> ns{0, 1, 2, 3, 5, 7, 35, 57, 100, 285, 999'999'999, 1'000'000'000};
        for (int i = 0; i < 2000; ++i) {
            ns.push_back(any_n(random));
        }
        for (std::int64_t n : ns) {
            const std::string exact = decimal(n * step.d, step.e);
            const double t = times(n);
            ASSERT_EQ(t, std::strtod(exact.c_str(), nullptr)) << step.text << " n=" << n << " " << exact;
            ASSERT_LE(significant_digits(fmt::format("{}", t)), significant_digits(exact))
                << step.text << " n=" << n << ": " << fmt::format("{}", t) << " for " << exact;
        }
    }
    // The report's examples: n·dt in binary would print 0.35000000000000003 and 0.5700000000000001.
    EXPECT_EQ(fmt::format("{}", StepTimes(0.01)(35)), "0.35");
    EXPECT_EQ(fmt::format("{}", StepTimes(0.01)(57)), "0.57");
    EXPECT_EQ(fmt::format("{}", StepTimes(0.07)(285)), "19.95");
}

TEST(StepTimes, AStepNoShortDecimalGivesTakesNTimesDt) {
    // 17 significant digits at 10^-7: 23 decimal places, more than the exact path takes.
    const double dt = 1.2345678901234567e-7;
    const StepTimes times(dt);
    EXPECT_EQ(times.digits(), 0);
    EXPECT_EQ(times(3000), 3000.0 * dt);
    // A 16-place decimal is still one: 1/3 prints as 0.3333333333333333, and its multiples are exact.
    const StepTimes thirds(1.0 / 3.0);
    EXPECT_EQ(thirds.digits(), 3333333333333333);
    EXPECT_EQ(thirds(2), std::strtod("0.6666666666666666", nullptr));
}

} // namespace
} // namespace odesim
