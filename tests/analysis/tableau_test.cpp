// The analysis of a Butcher tableau against what is known of classic methods: their order, stage order,
// A- and L-stability and the stable intervals on the axes (R(z) itself: tests/core/tableau_test.cpp).
#include "analysis/tableau.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <initializer_list>
#include <vector>

namespace odesim {
namespace {

/// A tableau from its rows, c the row sums of a (as a file without c gets).
Tableau make(const char* name, std::initializer_list<std::initializer_list<double>> a,
             std::initializer_list<double> b) {
    return make_tableau(name, "", a, b);
}

const double r3 = std::sqrt(3.0);
const double r15 = std::sqrt(15.0);

const Tableau euler = make("euler", {{0}}, {1});
const Tableau backward_euler = make("backward-euler", {{1}}, {1});
const Tableau midpoint = make("midpoint", {{0, 0}, {0.5, 0}}, {0, 1});
const Tableau trapezoid = make("trapezoid", {{0, 0}, {0.5, 0.5}}, {0.5, 0.5});
const Tableau kutta3 = make("kutta3", {{0, 0, 0}, {0.5, 0, 0}, {-1, 2, 0}}, {1.0 / 6, 2.0 / 3, 1.0 / 6});
const Tableau ssprk3 = make("ssprk3", {{0, 0, 0}, {1, 0, 0}, {0.25, 0.25, 0}}, {1.0 / 6, 1.0 / 6, 2.0 / 3});
const Tableau rk4 = make("rk4", {{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1, 0}},
                         {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6});
const Tableau rk38 = make("rk38", {{0, 0, 0, 0}, {1.0 / 3, 0, 0, 0}, {-1.0 / 3, 1, 0, 0}, {1, -1, 1, 0}},
                          {0.125, 0.375, 0.375, 0.125});
const Tableau gauss4 = make("gauss-legendre-4", {{0.25, 0.25 - r3 / 6}, {0.25 + r3 / 6, 0.25}}, {0.5, 0.5});
const Tableau gauss6 = make("gauss-legendre-6",
                            {{5.0 / 36, 2.0 / 9 - r15 / 15, 5.0 / 36 - r15 / 30},
                             {5.0 / 36 + r15 / 24, 2.0 / 9, 5.0 / 36 - r15 / 24},
                             {5.0 / 36 + r15 / 30, 2.0 / 9 + r15 / 15, 5.0 / 36}},
                            {5.0 / 18, 4.0 / 9, 5.0 / 18});
const Tableau radau3 = make("radau-iia-3", {{5.0 / 12, -1.0 / 12}, {0.75, 0.25}}, {0.75, 0.25});

TEST(RootedTrees, OneOneTwoFourNineTwenty) {
    EXPECT_EQ(rooted_tree_counts(), (std::vector<std::size_t>{1, 1, 2, 4, 9, 20}));
}

TEST(TableauOrder, ClassicMethodsHaveTheirKnownOrder) {
    EXPECT_EQ(order(euler), 1);
    EXPECT_EQ(order(backward_euler), 1);
    EXPECT_EQ(order(midpoint), 2);
    EXPECT_EQ(order(trapezoid), 2);
    EXPECT_EQ(order(kutta3), 3);
    EXPECT_EQ(order(ssprk3), 3);
    EXPECT_EQ(order(rk4), 4);
    EXPECT_EQ(order(rk38), 4);
    EXPECT_EQ(order(gauss4), 4);
    EXPECT_EQ(order(radau3), 3);
    EXPECT_EQ(order(gauss6), 6); // every condition up to the 20 trees of order 6
    // Not consistent: Σb ≠ 1.
    EXPECT_EQ(order(make("half", {{0}}, {0.5})), 0);
    // Two of RK4's weights moved by 10⁻⁶, their sum kept: Σb, b·c and b·c² are unchanged (c2 = c3), but
    // b·A·c = 1/6, the condition of the third-order tree [[τ]], breaks.
    Tableau off = rk4;
    off.b(1) += 1e-6;
    off.b(2) -= 1e-6;
    EXPECT_EQ(order(off), 2);
}

TEST(TableauOrder, StageOrder) {
    EXPECT_EQ(stage_order(rk4), 1);
    EXPECT_EQ(stage_order(gauss4), 2);
    EXPECT_EQ(stage_order(gauss6), 3);
    EXPECT_EQ(stage_order(radau3), 2);
    EXPECT_EQ(stage_order(backward_euler), 1);
}

TEST(TableauStability, KnownLimitsAndStability) {
    const TableauStability e = stability(euler);
    EXPECT_NEAR(*e.real_axis_limit, 2.0, 1e-9);
    EXPECT_EQ(*e.imag_axis_limit, 0.0);
    EXPECT_FALSE(e.a_stable);
    for (const Tableau* t : {&kutta3, &ssprk3}) {
        const TableauStability s = stability(*t);
        EXPECT_NEAR(*s.real_axis_limit, 2.5127453266, 1e-8) << t->name;
        EXPECT_NEAR(*s.imag_axis_limit, r3, 1e-9) << t->name;
        EXPECT_FALSE(s.a_stable) << t->name;
    }
    for (const Tableau* t : {&rk4, &rk38}) {
        const TableauStability s = stability(*t);
        EXPECT_NEAR(*s.real_axis_limit, 2.7852935634, 1e-8) << t->name;
        EXPECT_NEAR(*s.imag_axis_limit, 2.0 * std::sqrt(2.0), 1e-9) << t->name;
    }
    const TableauStability m = stability(midpoint);
    EXPECT_EQ(*m.imag_axis_limit, 0.0); // |R(iy)|² = 1 + y⁴/4
    for (const Tableau* t : {&gauss4, &gauss6, &trapezoid}) {
        const TableauStability s = stability(*t);
        EXPECT_TRUE(s.a_stable) << t->name;
        EXPECT_FALSE(s.l_stable) << t->name; // |R(∞)| = 1
        EXPECT_FALSE(s.real_axis_limit.has_value()) << t->name;
        EXPECT_FALSE(s.imag_axis_limit.has_value()) << t->name;
    }
    for (const Tableau* t : {&radau3, &backward_euler}) {
        const TableauStability s = stability(*t);
        EXPECT_TRUE(s.a_stable) << t->name;
        EXPECT_TRUE(s.l_stable) << t->name;
    }
}

} // namespace
} // namespace odesim
