// The analysis of a Butcher tableau against what is known of classic methods: their order, stage order,
// A- and L-stability and the stable intervals on the axes (R(z) itself: tests/core/tableau_test.cpp).
#include "analysis/tableau.hpp"

#include "analysis/stability.hpp"
#include "io/tableau_file.hpp"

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
const Tableau heun = make("heun", {{0, 0}, {1, 0}}, {0.5, 0.5});
const Tableau ralston = make("ralston", {{0, 0}, {2.0 / 3, 0}}, {0.25, 0.75});
const Tableau implicit_midpoint = make("implicit-midpoint", {{0.5}}, {1});
const Tableau ralston3 =
    make("ralston3", {{0, 0, 0}, {0.5, 0, 0}, {0, 0.75, 0}}, {2.0 / 9, 1.0 / 3, 4.0 / 9});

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

/// The error constant c and the principal error norm A^(p+1) of a tableau at its order, to 1e-14.
void expect_constants(const Tableau& t, double c, double norm) {
    SCOPED_TRACE(t.name);
    const TableauAnalysis a = analyse(t);
    ASSERT_TRUE(a.error_constant && a.principal_error_norm);
    EXPECT_NEAR(*a.error_constant, c, 1e-14);
    EXPECT_NEAR(*a.principal_error_norm, norm, 1e-14);
}

// Published values: c from R(z)'s Taylor series (Euler 1 + z: r₂ = 0; the trapezoid's (1 + z/2)/(1 − z/2):
// r₃ = 1/4), the norms as NodePy's principal_error_norm gives them (Euler 1/2; midpoint √17/24, Heun
// √5/12, Ralston 1/6, the minimum over the two-stage family; Kutta's third order √2/24; RK4 √1745/2880).
TEST(TableauErrorConstants, PublishedValues) {
    expect_constants(euler, -0.5, 0.5);
    expect_constants(midpoint, -1.0 / 6, std::sqrt(17.0) / 24);
    expect_constants(heun, -1.0 / 6, std::sqrt(5.0) / 12);
    expect_constants(ralston, -1.0 / 6, 1.0 / 6);
    expect_constants(kutta3, -1.0 / 24, std::sqrt(2.0) / 24);
    expect_constants(rk4, -1.0 / 120, std::sqrt(1745.0) / 2880);
    expect_constants(trapezoid, 1.0 / 12, std::sqrt(2.0) / 12);
}

// Derived here, tree by tree: e(t) = (bᵀΦ(t) − 1/γ(t))/σ(t) over the trees of order p + 1.
// Backward Euler (p = 1): the one tree [τ], bᵀc = 1: e = 1/2; R = 1/(1 − z): r₂ = 1, c = 1/2.
// Implicit midpoint (p = 2): [[τ]] bᵀAc = 1/4, e = 1/12; [τ,τ] bᵀc² = 1/4, e = (1/4 − 1/3)/2 = −1/24:
//   √(1/144 + 1/576) = √5/24; R = (1 + z/2)/(1 − z/2), c = 1/12.
// SSPRK3 (p = 3), c = (0, 1, 1/2), Ac = (0, 0, 1/4): [τ³] bᵀc³ = 1/4, e = 0; [[τ],τ] bᵀ(c·Ac) = 1/12,
//   e = −1/24; [[τ,τ]] bᵀAc² = 1/6, e = (1/6 − 1/12)/2 = 1/24; [[[τ]]] bᵀA²c = 0, e = −1/24: √3/24, c =
//   −1/24.
// Ralston's third order (p = 3), c = (0, 1/2, 3/4), Ac = (0, 0, 3/8): [τ³] bᵀc³ = 11/48,
//   e = (11/48 − 1/4)/6 = −1/288; [[τ],τ] bᵀ(c·Ac) = 1/8, e = 0; [[τ,τ]] bᵀAc² = 1/12, e = 0;
//   [[[τ]]] bᵀA²c = 0, e = −1/24: √(1/576 + 1/82944) = √145/288, c = −1/24.
TEST(TableauErrorConstants, OwnDerivations) {
    expect_constants(backward_euler, 0.5, 0.5);
    expect_constants(implicit_midpoint, 1.0 / 12, std::sqrt(5.0) / 24);
    expect_constants(ssprk3, -1.0 / 24, std::sqrt(3.0) / 24);
    expect_constants(ralston3, -1.0 / 24, std::sqrt(145.0) / 288);
}

// A sixth-order method's norm comes from the trees of order 7, listed beyond the conditions checked;
// Gauss–Legendre 6's c is that of the (3, 3) Padé approximant, (3!)²/(6!·7!).
TEST(TableauErrorConstants, SixthOrderFromTheOrderSevenTrees) {
    const TableauAnalysis a = analyse(gauss6);
    ASSERT_TRUE(a.error_constant && a.principal_error_norm);
    EXPECT_NEAR(*a.error_constant, 36.0 / (720.0 * 5040.0), 1e-15);
    EXPECT_GT(*a.principal_error_norm, std::abs(*a.error_constant)); // the tall tree is one of 48
    EXPECT_FALSE(principal_error_norm(gauss6, 7).has_value());
    EXPECT_FALSE(error_constant(gauss6, 0).has_value());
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

// Methods whose |R(iy)| is exactly 1 on the whole imaginary axis (implicit midpoint, the trapezoid, Gauss–
// Legendre 4 and 6), each written as tableau files in several algebraically equal forms whose coefficients
// differ in their last bits: every form is A-stable and not L-stable, with no stable limit on either axis.
// (|R(iy)| computed is 1 to a few ulps; the analysis allows radius_tolerance, 8 ulps, there.)
TEST(TableauStability, UnitModulusOnTheImaginaryAxisSurvivesRounding) {
    struct Form {
        const char* a;
        const char* b;
    };
    const std::vector<Form> forms{
        // implicit midpoint (Gauss–Legendre 2)
        {R"t([["1/2"]])t", R"t([1])t"},
        {R"t([["0.5"]])t", R"t(["0.3*3 + 0.1"])t"},
        {R"t([["1 - 1/3 - 1/6"]])t", R"t(["3/3"])t"},
        {R"t([["sqrt(1/4)"]])t", R"t([1])t"},
        {R"t([["0.1*5"]])t", R"t(["(1/7)*7"])t"},
        // the trapezoid (Lobatto IIIA, two stages: A singular)
        {R"t([[0, 0], ["1/2", "1/2"]])t", R"t(["1/2", "1/2"])t"},
        {R"t([[0, 0], ["0.1*5", "1 - 0.5"]])t", R"t(["0.7 - 0.2", "0.25*2"])t"},
        {R"t([[0, 0], ["1/3 + 1/6", "2/4"]])t", R"t(["1/3 + 1/6", "sqrt(0.25)"])t"},
        // Gauss–Legendre 4
        {R"t([["1/4", "1/4 - sqrt(3)/6"], ["1/4 + sqrt(3)/6", "1/4"]])t", R"t(["1/2", "1/2"])t"},
        {R"t([["0.25", "(3 - 2*sqrt(3))/12"], ["(3 + 2*sqrt(3))/12", "0.25"]])t", R"t(["0.5", "0.5"])t"},
        {R"t([["1/4", "1/4 - 1/(2*sqrt(3))"], ["1/4 + 1/(2*sqrt(3))", "1/4"]])t", R"t(["1/2", "1/2"])t"},
        {R"t([["1/4", "1/4 - sqrt(1/12)"], ["1/4 + sqrt(1/12)", "1/4"]])t", R"t(["1 - 1/2", "1/2"])t"},
        // Gauss–Legendre 6, as the library writes it and with sqrt(15) spelt otherwise
        {R"t([["5/36", "2/9 - sqrt(15)/15", "5/36 - sqrt(15)/30"],
             ["5/36 + sqrt(15)/24", "2/9", "5/36 - sqrt(15)/24"],
             ["5/36 + sqrt(15)/30", "2/9 + sqrt(15)/15", "5/36"]])t",
         R"t(["5/18", "4/9", "5/18"])t"},
        {R"t([["5/36", "2/9 - 1/sqrt(15)", "5/36 - sqrt(15/900)"],
             ["5/36 + sqrt(15/576)", "8/36", "5/36 - sqrt(15)/24"],
             ["5/36 + sqrt(60)/60", "2/9 + sqrt(15)/15", "(1/6)*(5/6)"]])t",
         R"t(["10/36", "(2/3)*(2/3)", "5/18"])t"},
    };
    for (const Form& f : forms) {
        const std::string text =
            std::string("[tableau]\nname = \"form\"\na = ") + f.a + "\nb = " + f.b + "\n";
        const Tableau t = parse_tableau_file(text, "form").tableau;
        const TableauStability st = stability(t);
        EXPECT_TRUE(st.a_stable) << f.a;
        EXPECT_FALSE(st.l_stable) << f.a;
        EXPECT_FALSE(st.real_axis_limit.has_value()) << f.a << ": " << *st.real_axis_limit;
        EXPECT_FALSE(st.imag_axis_limit.has_value()) << f.a << ": " << *st.imag_axis_limit;
        for (double y : {1e-3, 0.5, 10.0, 1e3, 1e6}) {
            EXPECT_NEAR(std::abs(*stability_function(t, {0.0, y})), 1.0, radius_tolerance)
                << f.a << " at " << y;
        }
    }
}

} // namespace
} // namespace odesim
