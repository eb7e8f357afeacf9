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

} // namespace
} // namespace odesim::test
