// Stability limits from theory: the stability functions on the scenes' eigenvalues. (The measurements are
// tested as `odesim stability` computes them, through its compiled loops: tests/cli/stability_limits_test.)
#include "analysis/stability.hpp"

#include "support.hpp"

#include <cmath>

namespace odesim::test {
namespace {

Spring spring(double mass, double k, double damping) {
    SpringParams p;
    p.mass_kg = mass;
    p.k_n_per_m = k;
    p.damping_kg_per_s = damping;
    return Spring(p);
}

TEST(Eigenvalues, OfTheScenesAreTheRootsOfTheirCharacteristicPolynomials) {
    const Spring s = spring(5, 15, 0);
    for (std::complex<double> l : eigenvalues(s.linearisation())) {
        EXPECT_NEAR(l.real(), 0.0, 1e-12);
        EXPECT_NEAR(std::abs(l.imag()), std::sqrt(3.0), 1e-12);
    }
    const Cannon c{CannonParams{}}; // 50 kg/s on 2 kg: λ = 0 (×3) and -25 (×3)
    int zeros = 0;
    for (std::complex<double> l : eigenvalues(c.linearisation())) {
        zeros += std::abs(l) < 1e-12 ? 1 : 0;
        EXPECT_TRUE(std::abs(l) < 1e-12 || std::abs(l + 25.0) < 1e-9) << l;
    }
    EXPECT_EQ(zeros, 3);
}

TEST(Eigenvalues, OfAnAxisAgreeWithEigensSolverAndKeepASmallRootsDigits) {
    // Underdamped, critically damped, overdamped, undamped and the cannon's (ω² = 0): the closed form
    // against Eigen's solver on [[0, 1], [−ω², −γ]], to a few ulps of the larger root.
    const double cases[][2] = {{3.0, 0.6}, {4.0, 4.0}, {2.0, 5.0}, {3.0, 0.0}, {0.0, 25.0}};
    for (const auto& [omega2, gamma] : cases) {
        Eigen::MatrixXd j(2, 2);
        j << 0.0, 1.0, -omega2, -gamma;
        std::vector<std::complex<double>> solver = eigenvalues(j);
        const std::array<std::complex<double>, 2> closed = axis_modes(omega2, gamma);
        const double scale = std::max(std::abs(solver[0]), std::abs(solver[1]));
        for (std::complex<double> mode : closed) {
            const double nearest = std::min(std::abs(mode - solver[0]), std::abs(mode - solver[1]));
            EXPECT_LE(nearest, 1e-14 * scale) << omega2 << " " << gamma << " " << mode;
            // a root of the characteristic polynomial
            EXPECT_LE(std::abs(mode * mode + gamma * mode + omega2), 1e-13 * (scale * scale + 1.0));
        }
    }
    EXPECT_EQ(axis_modes(0.0, 25.0)[1], std::complex<double>(0.0, 0.0));
    // +0, not −0: the cannon's zero mode, the free fall's two and the undamped spring's real parts
    EXPECT_FALSE(std::signbit(axis_modes(0.0, 25.0)[1].real()));
    for (std::complex<double> mode : axis_modes(0.0, 0.0)) {
        EXPECT_EQ(mode, std::complex<double>(0.0, 0.0));
        EXPECT_FALSE(std::signbit(mode.real()));
    }
    for (std::complex<double> mode : axis_modes(3.0, 0.0)) {
        EXPECT_FALSE(std::signbit(mode.real()));
        EXPECT_EQ(std::abs(mode.imag()), std::sqrt(3.0));
    }
    // ω² ≪ γ²: the small root −ω²/γ − ω⁴/γ³ − …, to an ulp or two, where −γ/2 + √(γ²/4 − ω²) keeps none
    const double omega2 = 1e-12, gamma = 1.0;
    const double small = axis_modes(omega2, gamma)[1].real();
    EXPECT_NEAR(small, -omega2 / gamma - omega2 * omega2 / (gamma * gamma * gamma), 4e-16 * omega2);
}

TEST(TheoryLimit, MatchesTheClosedForms) {
    const Cannon cannon{CannonParams{}};
    const Linearisation<3> lc = cannon.linearisation();
    const double k = 25.0; // b/m
    EXPECT_EQ(theory_limit<Euler>(lc, 1 / k).kind, StabilityKind::finite);
    EXPECT_NEAR(theory_limit<Euler>(lc, 1 / k).dt_max_s, 2.0 / k, 1e-9);
    EXPECT_NEAR(theory_limit<Rk4>(lc, 1 / k).dt_max_s, 2.785293563405282 / k, 1e-9);
    EXPECT_NEAR(theory_limit<SymplecticEuler>(lc, 1 / k).dt_max_s, 2.0 / k, 1e-9);
    EXPECT_EQ(theory_limit<BackwardEuler>(lc, 1 / k).kind, StabilityKind::unconditional);

    const Linearisation<1> ls = spring(5, 15, 0).linearisation();
    const double w = std::sqrt(3.0);
    EXPECT_EQ(theory_limit<Euler>(ls, 1 / w).kind, StabilityKind::none);
    EXPECT_EQ(theory_limit<Midpoint>(ls, 1 / w).kind, StabilityKind::none);
    EXPECT_NEAR(theory_limit<Rk4>(ls, 1 / w).dt_max_s, 2 * std::sqrt(2.0) / w, 1e-9);
    EXPECT_NEAR(theory_limit<SymplecticEuler>(ls, 1 / w).dt_max_s, 2 / w, 1e-9);
    EXPECT_NEAR(theory_limit<Verlet>(ls, 1 / w).dt_max_s, 2 / w, 1e-9);
    EXPECT_EQ(theory_limit<Trapezoid>(ls, 1 / w).kind, StabilityKind::unconditional);

    // Damped, explicit Euler has a finite limit: |1 + hλ| ≤ 1 ⇔ h ≤ -2·Re λ / |λ|² = c/k.
    const Linearisation<1> ld = spring(5, 15, 3).linearisation();
    EXPECT_NEAR(theory_limit<Euler>(ld, 1 / w).dt_max_s, 3.0 / 15.0, 1e-9);
}

/// |a - b| in units in the last place of b.
double ulps(double a, double b) {
    return std::abs(a - b) / (std::nextafter(std::abs(b), INFINITY) - std::abs(b));
}

// Where the limit has a closed form, it is found to an ulp or two: no tolerance on a real mode (the root of
// |R| = 1 itself), a few ulps only where |R| ≡ 1 over an interval (the imaginary axis), and a bisection to
// adjacent doubles.
TEST(TheoryLimit, ExactToAFewUlps) {
    const Linearisation<3> lc = Cannon{CannonParams{}}.linearisation(); // k = 25 /s
    EXPECT_EQ(theory_limit<Euler>(lc, 0.04).dt_max_s, 0.08);            // 2/k, as printed: 0.08
    EXPECT_EQ(theory_limit<Midpoint>(lc, 0.04).dt_max_s, 0.08);
    EXPECT_EQ(theory_limit<Heun>(lc, 0.04).dt_max_s, 0.08);
    EXPECT_EQ(theory_limit<SymplecticEuler>(lc, 0.04).dt_max_s,
              0.08); // through its matrix, zero mode left out
    // RK4's R(x) > 0 on the real axis; |R| = 1 again where R(x) = 1, the real root of
    // 1 + x/2 + x²/6 + x³/24 = 0, by Newton in long double: x = -2.785293563405282...
    long double x = -2.8L;
    for (int i = 0; i < 50; ++i) {
        x -= (1 + x / 2 + x * x / 6 + x * x * x / 24) / (0.5L + x / 3 + x * x / 8);
    }
    EXPECT_LE(ulps(theory_limit<Rk4>(lc, 0.04).dt_max_s, static_cast<double>(-x / 25.0L)), 4.0);
    // The springs' imaginary modes: 2/ω for the symplectic methods, 2√2/ω for RK4.
    for (const auto& [m, k] : {std::pair{5.0, 15.0}, std::pair{10.0, 20.0}}) {
        const Linearisation<1> ls = spring(m, k, 0).linearisation();
        const long double w = std::sqrt(static_cast<long double>(k) / static_cast<long double>(m));
        EXPECT_LE(ulps(theory_limit<SymplecticEuler>(ls, 0.5).dt_max_s, static_cast<double>(2 / w)), 4.0)
            << m;
        EXPECT_LE(ulps(theory_limit<Verlet>(ls, 0.5).dt_max_s, static_cast<double>(2 / w)), 4.0) << m;
        EXPECT_LE(ulps(theory_limit<Rk4>(ls, 0.5).dt_max_s, static_cast<double>(2 * std::sqrt(2.0L) / w)),
                  4.0)
            << m;
    }
}

} // namespace
} // namespace odesim::test
