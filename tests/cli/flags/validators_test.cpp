// Flag validators: what they accept, and that every refusal quotes the value and says what is allowed.
#include "cli/flags/validators.hpp"

#include <gtest/gtest.h>

namespace odesim::cli {
namespace {

std::string check(const Check& v, std::string text) {
    return v(std::move(text));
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
    const Check elevation = number_in({0.0, 90.0, true, false});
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
    const Check every = integer_at_least(1);
    EXPECT_EQ(check(every, "1"), "");
    EXPECT_EQ(check(every, "1000"), "");
    for (const char* bad : {"0", "-1", "1.5", "1e3", "", "ten", "99999999999999999999999"}) {
        EXPECT_NE(check(every, bad), "") << bad;
    }
}

TEST(MethodName, KnowsTheRegistryAndStoresTheMethod) {
    AnyMethod m = Euler{};
    EXPECT_EQ(check(method_name(m), "rk4"), "");
    EXPECT_TRUE(std::holds_alternative<Rk4>(m));
    EXPECT_EQ(check(method_name(m), "symplectic-euler"), "");
    EXPECT_TRUE(std::holds_alternative<SymplecticEuler>(m));
    const std::string msg = check(method_name(m), "rk5");
    EXPECT_NE(msg.find("'rk5'"), std::string::npos);
    EXPECT_NE(msg.find(std::string(method_infos.back().name)), std::string::npos) << "lists the methods";
    EXPECT_TRUE(std::holds_alternative<SymplecticEuler>(m)) << "a refused name stores nothing";
}

TEST(MethodWithStabilityFunction, TheRegistrysMethodsWithRAndNoOthers) {
    for (const MethodInfo& info : method_infos) {
        std::optional<AnyMethod> m;
        const std::string msg = check(method_with_stability_function(m), std::string(info.name));
        EXPECT_EQ(msg.empty(), info.has_stability_function) << info.name << ": " << msg;
        EXPECT_EQ(m.has_value(), info.has_stability_function) << info.name;
    }
}

TEST(MethodList, AllIsTheRegistryInOrderAndNamesAreStoredAsGiven) {
    std::vector<AnyMethod> methods;
    EXPECT_EQ(check(method_list(methods), "all"), "");
    ASSERT_EQ(methods.size(), method_infos.size());
    for (std::size_t i = 0; i < methods.size(); ++i) {
        EXPECT_EQ(methods[i].index(), i);
    }
    EXPECT_EQ(check(method_list(methods), "rk4,euler"), "");
    ASSERT_EQ(methods.size(), 2u);
    EXPECT_TRUE(std::holds_alternative<Rk4>(methods[0]));
    EXPECT_TRUE(std::holds_alternative<Euler>(methods[1]));
    EXPECT_NE(check(method_list(methods), "rk4,rk4").find("twice"), std::string::npos);
    EXPECT_NE(check(method_list(methods), "rk4,rk5").find("'rk5'"), std::string::npos);
    EXPECT_EQ(methods.size(), 2u) << "a refused list stores nothing";
}

TEST(DtList, DistinctStepsStoredInTheOrderGiven) {
    std::vector<double> steps;
    EXPECT_EQ(check(dt_list(steps), "0.01,0.05,0.1"), "");
    EXPECT_EQ(steps, (std::vector<double>{0.01, 0.05, 0.1}));
    EXPECT_EQ(check(dt_list(steps), "0.1,0.01,0.05"), "");
    EXPECT_EQ(steps, (std::vector<double>{0.1, 0.01, 0.05}));
    for (const char* bad : {"0.01,0.01", "0.1,0.05,0.1", "0", "-1", "x", "0.01,", ""}) {
        EXPECT_NE(check(dt_list(steps), bad), "") << bad;
    }
}

// Generated values are decimals a person would write: 12 significant digits, round-off zeros exact.
TEST(GeneratedValues, RoundedTo12SignificantDigits) {
    std::vector<double> steps;
    EXPECT_EQ(check(dt_range(steps), "1e-4:0.1:13"), "");
    ASSERT_EQ(steps.size(), 13u);
    EXPECT_EQ(steps[4], 0.001); // 1e-4·1000^(4/12): 0.0010000000000000002 before rounding
    EXPECT_EQ(steps[8], 0.01);  // 0.009999999999999998 before rounding
    EXPECT_EQ(steps[1], 0.000177827941004);
    std::vector<double> grid;
    EXPECT_EQ(check(linear_grid(grid), "-5:1:121"), "");
    ASSERT_EQ(grid.size(), 121u);
    EXPECT_EQ(grid[99], -0.05); // -0.04999999999999982 before rounding
    EXPECT_EQ(grid[100], 0.0);
    EXPECT_EQ(check(linear_grid(grid), "-0.3:0.3:7"), "");
    EXPECT_EQ(grid[3], 0.0); // -0.3 + 0.6·3/6, 5.6e-17 before
    EXPECT_EQ(grid[1], -0.2);
    EXPECT_EQ(to_12_digits(1.0 / 3.0), 0.333333333333);
}

TEST(DtRange, LogSpacedWithExactEnds) {
    std::vector<double> steps;
    EXPECT_EQ(check(dt_range(steps), "1e-4:0.1:4"), "");
    ASSERT_EQ(steps.size(), 4u);
    EXPECT_EQ(steps.front(), 1e-4);
    EXPECT_EQ(steps.back(), 0.1);
    EXPECT_NEAR(steps[1], 1e-3, 1e-15);
    for (const char* bad : {"0:1:3", "1:0.1:3", "1e-4:0.1:1", "1e-4:2e6:3", "a:b:c"}) {
        EXPECT_NE(check(dt_range(steps), bad), "") << bad;
    }
}

TEST(LinearGrid, EvenlySpacedWithBothEnds) {
    std::vector<double> values;
    EXPECT_EQ(check(linear_grid(values), "-1:1:5"), "");
    EXPECT_EQ(values, (std::vector<double>{-1.0, -0.5, 0.0, 0.5, 1.0}));
    EXPECT_EQ(linear_grid_values("-1:1:5"), values);
    EXPECT_NE(check(linear_grid(values), "1:-1:5"), "");
}

TEST(PointXz, TwoFiniteNumbers) {
    EXPECT_EQ(parse_point_xz("120,-35"), (PointXz{120.0, -35.0}));
    std::optional<PointXz> stored;
    EXPECT_EQ(check(point_xz(stored), "120,-35"), "");
    EXPECT_EQ(stored, (PointXz{120.0, -35.0}));
    for (const char* bad : {"1", "1,", ",2", "a,b", "1,2,3", "nan,1", "1;2", ""}) {
        EXPECT_FALSE(parse_point_xz(bad).has_value()) << bad;
        EXPECT_NE(check(point_xz(stored), bad), "") << bad;
    }
}

} // namespace
} // namespace odesim::cli
