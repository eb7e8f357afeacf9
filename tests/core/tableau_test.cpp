// A tableau built from its rows, its kind from the shape of A, and its stability function R(z) against
// the closed forms of classic methods.
#include "core/tableau.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

namespace odesim {
namespace {

TEST(MakeTableau, RowsWeightsAndNodesAsTheRowSums) {
    const Tableau t = make_tableau("ralston3", "Ralston's third order",
                                   {{0, 0, 0}, {0.5, 0, 0}, {0, 0.75, 0}}, {2.0 / 9, 1.0 / 3, 4.0 / 9});
    EXPECT_EQ(t.name, "ralston3");
    EXPECT_EQ(t.summary, "Ralston's third order");
    ASSERT_EQ(t.stages(), 3);
    EXPECT_EQ(t.a(2, 1), 0.75);
    EXPECT_EQ(t.a(1, 0), 0.5);
    EXPECT_EQ(t.b(2), 4.0 / 9);
    EXPECT_EQ(t.c(0), 0.0);
    EXPECT_EQ(t.c(1), 0.5);
    EXPECT_EQ(t.c(2), 0.75);
}

TEST(TableauKind, FromTheShapeOfA) {
    EXPECT_EQ(kind(make_tableau("heun", "", {{0, 0}, {1, 0}}, {0.5, 0.5})), TableauKind::explicit_);
    EXPECT_EQ(kind(make_tableau("sdirk", "", {{0.3, 0}, {0.4, 0.3}}, {0.5, 0.5})),
              TableauKind::diagonally_implicit);
    EXPECT_EQ(kind(make_tableau("full", "", {{0.25, -0.1}, {0.6, 0.25}}, {0.5, 0.5})), TableauKind::implicit);
    EXPECT_STREQ(to_string(TableauKind::diagonally_implicit), "diagonally-implicit");
}

TEST(TableauStabilityFunction, EqualsTheClosedForms) {
    const Tableau heun = make_tableau("heun", "", {{0, 0}, {1, 0}}, {0.5, 0.5});
    const Tableau backward_euler = make_tableau("backward-euler", "", {{1}}, {1});
    const double r3 = std::sqrt(3.0);
    const Tableau gauss4 =
        make_tableau("gauss4", "", {{0.25, 0.25 - r3 / 6}, {0.25 + r3 / 6, 0.25}}, {0.5, 0.5});
    for (const std::complex<double> z : {std::complex<double>(-0.7, 1.1), std::complex<double>(0.4, -1.5),
                                         std::complex<double>(-3.0, 0.0)}) {
        EXPECT_LT(std::abs(*stability_function(heun, z) - (1.0 + z + z * z / 2.0)), 1e-14);
        EXPECT_LT(std::abs(*stability_function(backward_euler, z) - 1.0 / (1.0 - z)), 1e-14);
        const std::complex<double> pade22 = (1.0 + z / 2.0 + z * z / 12.0) / (1.0 - z / 2.0 + z * z / 12.0);
        EXPECT_LT(std::abs(*stability_function(gauss4, z) - pade22), 1e-13);
    }
    EXPECT_FALSE(stability_function(backward_euler, 1.0).has_value()); // its pole, z = 1
}

} // namespace
} // namespace odesim
