// Each method's declared stability (R(z), or the amplification matrix of the partitioned methods) is what
// its step() does on the linear test oscillator; the known stability limits follow from it.
#include "support.hpp"

#include <algorithm>
#include <array>
#include <complex>

namespace odesim::test {
namespace {

/// A spring without gravity is the test oscillator x'' = -ω²·x - γ·x' (m = 1 kg, k = ω², c = γ).
Spring oscillator(double omega2, double gamma) {
    SpringParams p;
    p.mass_kg = 1.0;
    p.k_n_per_m = omega2;
    p.damping_kg_per_s = gamma;
    p.gravity_mps2 = 0.0;
    return Spring(p);
}

/// The matrix that step() applies to (x, v), column by column from the unit states.
template <Method M>
Eigen::Matrix2d measured_amplification(const Spring& s, double h) {
    Eigen::Matrix2d m;
    for (int j = 0; j < 2; ++j) {
        State<1> st;
        st.x(0) = j == 0 ? 1.0 : 0.0;
        st.v(0) = j == 1 ? 1.0 : 0.0;
        M::step(s, st, h);
        m(0, j) = st.x(0);
        m(1, j) = st.v(0);
    }
    return m;
}

/// Roots of λ² + γ·λ + ω² = 0: the eigenvalues of the oscillator's first-order system.
std::array<std::complex<double>, 2> eigenvalues(double omega2, double gamma) {
    const std::complex<double> disc = std::sqrt(std::complex<double>(gamma * gamma - 4 * omega2));
    return {(-gamma + disc) / 2.0, (-gamma - disc) / 2.0};
}

/// The eigenvalues of a 2×2 matrix, roots of μ² - tr·μ + det = 0 (no general eigensolver compiled here).
std::array<std::complex<double>, 2> eigenvalues(const Eigen::Matrix2d& m) {
    const double half_trace = 0.5 * m.trace();
    const std::complex<double> disc =
        std::sqrt(std::complex<double>(half_trace * half_trace - m.determinant()));
    return {half_trace + disc, half_trace - disc};
}

template <Method M>
double spectral_radius(double h, double omega2, double gamma) {
    const auto mu = eigenvalues(measured_amplification<M>(oscillator(omega2, gamma), h));
    return std::max(std::abs(mu[0]), std::abs(mu[1]));
}

template <class M>
class Stability : public ::testing::Test {};
TYPED_TEST_SUITE(Stability, AllMethods);

TYPED_TEST(Stability, DeclaredStabilityIsWhatStepDoes) {
    using M = TypeParam;
    for (double omega2 : {0.5, 3.0, 40.0}) {
        for (double gamma : {0.0, 0.6, 9.0}) {
            for (double h : {0.01, 0.2, 0.7}) {
                const Eigen::Matrix2d m = measured_amplification<M>(oscillator(omega2, gamma), h);
                if constexpr (HasStabilityFunction<M>) {
                    // eigenvalues of the step's matrix are R(h·λ) for the system's eigenvalues λ
                    const auto mu = eigenvalues(m);
                    for (std::complex<double> lambda : eigenvalues(omega2, gamma)) {
                        const std::complex<double> r = M::stability(h * lambda);
                        const double closest = std::min(std::abs(mu[0] - r), std::abs(mu[1] - r));
                        EXPECT_LT(closest, 1e-6 * (1 + std::abs(r)))
                            << M::name << " ω² " << omega2 << " γ " << gamma << " h " << h;
                    }
                } else {
                    EXPECT_LT((m - M::stability_matrix(h, omega2, gamma)).norm(), 1e-12 * (1 + m.norm()))
                        << M::name << " ω² " << omega2 << " γ " << gamma << " h " << h;
                }
            }
        }
    }
}

/// A scene that counts acceleration evaluations.
struct CountingSpring {
    static constexpr int dim = 1;
    using StateType = State<1>;
    Spring spring;
    mutable int calls = 0;
    Vec<1> acceleration(const Vec<1>& x, const Vec<1>& v) const {
        ++calls;
        return spring.acceleration(x, v);
    }
    StateType initial_state() const { return spring.initial_state(); }
    StateType exact(double t) const { return spring.exact(t); }
    Linearisation<1> linearisation() const { return spring.linearisation(); }
};

TYPED_TEST(Stability, StagesCountTheEvaluationsOfOneStep) {
    CountingSpring s{Spring(SpringParams{}), 0};
    State<1> st = s.initial_state();
    TypeParam::step(s, st, 0.01);
    EXPECT_EQ(s.calls, TypeParam::stages) << TypeParam::name;
}

/// Largest x in (0, 10) with |R(x·direction)| ≤ 1 on [0, x], by bisection on the boundary.
template <class M>
double axis_limit(std::complex<double> direction) {
    double lo = 1e-6;
    double hi = 10.0;
    while (hi - lo > 1e-12) {
        const double mid = 0.5 * (lo + hi);
        (std::abs(M::stability(mid * direction)) <= 1.0 ? lo : hi) = mid;
    }
    return lo;
}

TEST(StabilityLimits, RealAndImaginaryAxisLimitsAreTheKnownValues) {
    EXPECT_NEAR(axis_limit<Euler>(-1.0), 2.0, 1e-9);
    EXPECT_NEAR(axis_limit<Midpoint>(-1.0), 2.0, 1e-9);
    EXPECT_NEAR(axis_limit<Heun>(-1.0), 2.0, 1e-9);
    EXPECT_NEAR(axis_limit<Rk4>(-1.0), 2.785293563405282, 1e-9);
    EXPECT_NEAR(axis_limit<Rk4>({0.0, 1.0}), 2.0 * std::sqrt(2.0), 1e-9);
    // Explicit Euler is unstable on the whole imaginary axis.
    EXPECT_GT(std::abs(Euler::stability({0.0, 1e-3})), 1.0);
}

TEST(StabilityLimits, ImplicitMethodsAreAStable) {
    for (double re : {-1e-6, -0.5, -3.0, -1e6}) {
        for (double im : {0.0, 0.7, 40.0, -1e5}) {
            EXPECT_LE(std::abs(BackwardEuler::stability({re, im})), 1.0);
            EXPECT_LE(std::abs(Trapezoid::stability({re, im})), 1.0);
        }
    }
}

TEST(StabilityLimits, SymplecticMethodsAreStableForOmegaDtBelowTwo) {
    const double omega2 = 3.0; // the 5 kg / 15 N/m spring
    const double omega = std::sqrt(omega2);
    for (double wh : {0.1, 1.0, 1.99}) {
        EXPECT_LE(spectral_radius<SymplecticEuler>(wh / omega, omega2, 0.0), 1.0 + 1e-9) << wh;
        EXPECT_LE(spectral_radius<Verlet>(wh / omega, omega2, 0.0), 1.0 + 1e-9) << wh;
    }
    EXPECT_GT(spectral_radius<SymplecticEuler>(2.01 / omega, omega2, 0.0), 1.0);
    EXPECT_GT(spectral_radius<Verlet>(2.01 / omega, omega2, 0.0), 1.0);
    // Undamped, their amplification preserves area: det = 1.
    EXPECT_NEAR(SymplecticEuler::stability_matrix(0.3, omega2, 0.0).determinant(), 1.0, 1e-14);
    EXPECT_NEAR(Verlet::stability_matrix(0.3, omega2, 0.0).determinant(), 1.0, 1e-14);
}

} // namespace
} // namespace odesim::test
