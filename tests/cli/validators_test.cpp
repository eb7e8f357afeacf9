// Flag validators: what they accept, and that every refusal quotes the value and says what is allowed.
#include "cli/validators.hpp"

#include <gtest/gtest.h>

namespace odesim::cli {
namespace {

std::string check(const CLI::Validator& v, std::string text) {
    return v(text);
}

// One-sided intervals (every flag now has both bounds, but Interval and describe() take either alone).
constexpr Interval positive{0.0, std::nullopt, true, false};      // (0, ∞)
constexpr Interval non_negative{0.0, std::nullopt, false, false}; // [0, ∞)

TEST(ParseFinite, AcceptsPlainNumbersOnly) {
    EXPECT_EQ(parse_finite("0.01"), 0.01);
    EXPECT_EQ(parse_finite("-3"), -3.0);
    EXPECT_EQ(parse_finite("+2.5e-3"), 2.5e-3);
    for (const char* bad :
         {"", " ", "abc", "1x", "nan", "NaN", "inf", "-inf", "1e999", "0x10", "1,5", "--1"}) {
        EXPECT_FALSE(parse_finite(bad).has_value()) << bad;
    }
}

TEST(NumberIn, ChecksTheIntervalAndItsOpenEnds) {
    const CLI::Validator elevation = number_in({0.0, 90.0, true, false});
    EXPECT_EQ(check(elevation, "90"), "");
    EXPECT_EQ(check(elevation, "1e-9"), "");
    EXPECT_NE(check(elevation, "0"), "");
    EXPECT_NE(check(elevation, "90.0001"), "");
    EXPECT_EQ(check(number_in(non_negative), "0"), "");
    EXPECT_NE(check(number_in(positive), "0"), "");
}

TEST(NumberIn, MessageQuotesTheValueAndWhatIsAllowed) {
    const std::string msg = check(number_in(positive), "nan");
    EXPECT_NE(msg.find("'nan'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("allowed: a finite number > 0"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos);
}

TEST(IntegerAtLeast, WholeNumbersOnly) {
    const CLI::Validator every = integer_at_least(1);
    EXPECT_EQ(check(every, "1"), "");
    EXPECT_EQ(check(every, "1000"), "");
    for (const char* bad : {"0", "-1", "1.5", "1e3", "", "ten", "99999999999999999999999"}) {
        EXPECT_NE(check(every, bad), "") << bad;
    }
}

TEST(MethodName, KnowsTheRegistry) {
    EXPECT_EQ(check(method_name(), "rk4"), "");
    EXPECT_EQ(check(method_name(), "symplectic-euler"), "");
    const std::string msg = check(method_name(), "rk5");
    EXPECT_NE(msg.find("'rk5'"), std::string::npos);
    EXPECT_NE(msg.find("trapezoid"), std::string::npos);
}

TEST(PointXz, TwoFiniteNumbers) {
    EXPECT_EQ(parse_point_xz("120,-35"), (std::array<double, 2>{120.0, -35.0}));
    for (const char* bad : {"1", "1,", ",2", "a,b", "1,2,3", "nan,1", "1;2", ""}) {
        EXPECT_FALSE(parse_point_xz(bad).has_value()) << bad;
        EXPECT_NE(check(point_xz(), bad), "") << bad;
    }
}

} // namespace
} // namespace odesim::cli
