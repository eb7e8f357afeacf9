// Theory's error coefficient C (max_abs_error ≈ C·dtᵖ) against measured runs of every Runge–Kutta method,
// at a step where the error is far above round-off and far below saturation; and the fit's C.
#include "analysis/error_coefficient.hpp"

#include "analysis/comparison.hpp"
#include "analysis/tableau.hpp"
#include "cli/base/tableau_methods.hpp"
#include "methods/registry.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

namespace odesim {
namespace {

/// Every method with a tableau: the built-in Runge–Kutta methods and the library's.
std::vector<AnyMethod> runge_kutta_methods() {
    std::vector<AnyMethod> out;
    for (const AnyMethod& m : all_methods()) {
        if (tableau_of(m)) {
            out.push_back(m);
        }
    }
    for (const TableauRk& t : library_tableaus()) {
        out.emplace_back(t);
    }
    return out;
}

/// The step where theory's error C·dtᵖ is 10⁻⁶ m (about 10⁻⁶ of either scene's size: asymptotic, and 10⁶
/// times the round-off of 10⁶ steps), within T/10⁶ … T/100.
double step_for(double c_m, int p, double t_end_s) {
    return std::clamp(std::pow(1e-6 / c_m, 1.0 / p), t_end_s / 1e6, t_end_s / 100);
}

/// The next Taylor coefficient of R's departure from e^z after the error constant c: r_(p+2) − 1/(p+2)!,
/// r_k = bᵀA^(k−1)·1 (R's series, explicit or not).
double next_error_constant(const Tableau& t, int p) {
    Eigen::VectorXd w = Eigen::VectorXd::Ones(t.stages());
    for (int k = 0; k < p + 1; ++k) {
        w = t.a * w;
    }
    return t.b.dot(w) - 1.0 / std::tgamma(p + 3.0);
}

/// The next order's share of the error, as a factor on the leading term's. After n steps the error is
/// (Rⁿ − e^(nz))·y0 ≈ e^(nz)·n·δ with δ = R(z)·e^(−z) − 1 = c·z^(p+1) + (c' − c)·z^(p+2) + …, c' the next
/// coefficient of R − e^z: so |c + (c' − c)·z|/|c|, at z = iωh on the undamped spring, z = −kh on the
/// cannon. 1 + O(h) for every method (exactly 1 for a symmetric one, whose δ has no even term); far from 1
/// only where c is small beside c' (Tsitouras's pair, whose leading term is made small), and there the two
/// terms are the error.
double next_term_factor(const Tableau& t, int p, std::complex<double> z) {
    const double c = *error_constant(t, p);
    return std::abs(c + (next_error_constant(t, p) - c) * z) / std::abs(c);
}

/// The largest error of `method` on `scene` over [0, t_end_s] at dt_s, states on the grid (no event).
double max_error(const AnyMethod& method, const Spring& spring, double dt_s, double t_end_s) {
    Horizon h;
    h.t_end_s = t_end_s;
    return test::max_error(method, spring, dt_s, h);
}
double max_error(const AnyMethod& method, const Cannon& cannon, double dt_s, double t_end_s) {
    Horizon h;
    h.t_end_s = t_end_s;
    return test::max_error(method, cannon, dt_s, h, false);
}

// The error's leading term c·dtᵖ·t·u^(p+1)(t), largest over the run: on the undamped spring within the
// last half period, below the envelope A·ω·T·|c|·ωᵖ; damped (peak at t = 1/(ζω) = 10 s inside the run),
// critically damped and over-damped (modes −0.39 and −7.6 1/s, the fast one's share of u^(p+1) the larger
// from p = 1 on). The next order's share is taken on the fastest mode (z = h·λ, |λ| = ω but over-damped),
// at a step halved until it is at most 2 % and |z| ≤ 0.1 (the terms after it), as long as the error stays
// 10⁻¹⁰ m above round-off and the steps at most 10⁶: within 3 % for every Runge–Kutta method.
TEST(ErrorCoefficient, SpringIsTheLeadingTermOfTheMeasuredError) {
    const double t_end = 20.0;
    int not_asymptotic = 0;
    int judged = 0;
    for (const double damping : {0.0, 1.0, 2.0 * std::sqrt(75.0), 40.0}) {
        SpringParams params;
        params.damping_kg_per_s = damping;
        const Spring spring(params);
        const double omega2 = params.k_n_per_m / params.mass_kg;
        const double alpha = damping / (2.0 * params.mass_kg);
        const std::complex<double> lambda =
            -alpha - std::sqrt(std::complex<double>(alpha * alpha - omega2, 0.0)); // the fastest mode
        for (const AnyMethod& m : runge_kutta_methods()) {
            SCOPED_TRACE(std::string(info(m).name) + " with damping " + std::to_string(damping));
            const int p = order(*tableau_of(m));
            const std::optional<double> c =
                spring_error_coefficient(spring, t_end, error_constant(*tableau_of(m), p), p);
            ASSERT_TRUE(c.has_value());
            EXPECT_EQ(c, spring_error_coefficient(spring, t_end, m)); // the method's own, the same
            double dt = step_for(*c, p, t_end);
            double two_terms = next_term_factor(*tableau_of(m), p, dt * lambda);
            while ((std::abs(two_terms - 1.0) > 0.02 || std::abs(dt * lambda) > 0.1) && dt / 2 >= t_end / 1e6 &&
                   *c * std::pow(dt / 2, p) > 1e-10) {
                dt /= 2;
                two_terms = next_term_factor(*tableau_of(m), p, dt * lambda);
            }
            if (std::abs(two_terms - 1.0) > 0.1) {
                // The leading term is not the error at any step above round-off: theory's coefficient is the
                // asymptote only (tsitouras5, whose leading term is made small; dopri5 and butcher6 on the
                // critically and over-damped springs, where 10⁻¹⁰ m comes first).
                EXPECT_GE(p, 5);
                ++not_asymptotic;
                continue;
            }
            EXPECT_NEAR(max_error(m, spring, dt, t_end) / (*c * std::pow(dt, p) * two_terms), 1.0, 0.03);
            ++judged;
        }
    }
    EXPECT_LE(not_asymptotic, 5) << "methods whose next term is over 10 % of the leading one";
    EXPECT_GE(judged, 100); // of 4 × 27
}

// The partitioned methods on the undamped spring, from M(h): Verlet's phase error ω·(ωh)²/24 a unit of time
// is its error (within 3 %: from rest, no bounded amplitude error beside it); symplectic Euler's
// first-order error −(ωh/2)·u0·sin(ωt) does not grow, and at dt 10⁻⁴ s its second-order phase error is
// 5·10⁻⁴ of it (within 1 %). Released from the equilibrium with a velocity (u0 = 0) symplectic Euler has no
// first-order error in position: C = 0, its measured error of second order. Damped, theory has none.
TEST(ErrorCoefficient, PartitionedMethodsOnTheUndampedSpring) {
    const double t_end = 20.0;
    const Spring spring{SpringParams{}};
    const std::optional<double> verlet = spring_error_coefficient(spring, t_end, AnyMethod(Verlet{}));
    ASSERT_TRUE(verlet.has_value());
    const double dt_verlet = std::sqrt(1e-6 / *verlet);
    EXPECT_NEAR(max_error(Verlet{}, spring, dt_verlet, t_end) / (*verlet * dt_verlet * dt_verlet), 1.0, 0.03);
    const std::optional<double> euler = spring_error_coefficient(spring, t_end, AnyMethod(SymplecticEuler{}));
    ASSERT_TRUE(euler.has_value());
    EXPECT_NEAR(max_error(SymplecticEuler{}, spring, 1e-4, t_end) / (*euler * 1e-4), 1.0, 0.01);

    SpringParams at_equilibrium;
    at_equilibrium.y0_m = -at_equilibrium.mass_kg * at_equilibrium.gravity_mps2 / at_equilibrium.k_n_per_m;
    at_equilibrium.v0_mps = 2.0;
    const Spring moving(at_equilibrium);
    EXPECT_NEAR(*spring_error_coefficient(moving, t_end, AnyMethod(SymplecticEuler{})), 0.0, 1e-15);
    const double halved = max_error(SymplecticEuler{}, moving, 1e-3, t_end) /
                          max_error(SymplecticEuler{}, moving, 5e-4, t_end); // 2ᵖ, p = 2
    EXPECT_GT(halved, 3.8);
    EXPECT_LT(halved, 4.2);

    SpringParams damped;
    damped.damping_kg_per_s = 1.0;
    for (const AnyMethod& m : {AnyMethod(Verlet{}), AnyMethod(SymplecticEuler{})}) {
        EXPECT_FALSE(spring_error_coefficient(Spring(damped), t_end, m).has_value()) << info(m).name;
        EXPECT_FALSE(cannon_error_coefficient(Cannon(CannonParams{}), m).has_value()) << info(m).name;
    }
}

// On the cannon the leading term is the whole error's, to the next order's k·dt·(a few): within 3 % at
// k·dt ≤ 0.02, drag or not (drag-free, Euler's error is g·t·dt/2 exactly and the methods of order ≥ 2
// have none: C = 0). At k·dt ≤ 0.02 a method of order 5 or 6 on the stiffer shot has an error of round-off's
// size (C·dtᵖ < 3·10⁻¹¹ m, 100 times the round-off of its 2,000 steps): those are not judged, and no method
// of order below 5 is among them.
TEST(ErrorCoefficient, CannonIsTheMeasuredError) {
    int judged = 0;
    for (double drag : {50.0, 0.5, 0.0}) {
        CannonParams params;
        params.drag_kg_per_s = drag;
        params.azimuth_deg = 30.0;
        const Cannon cannon(params);
        const double t_end = cannon.exact_impact_time_s();
        const double k = drag / params.mass_kg;
        for (const AnyMethod& m : runge_kutta_methods()) {
            SCOPED_TRACE(std::string(info(m).name) + " with drag " + std::to_string(drag));
            const int p = order(*tableau_of(m));
            const std::optional<double> c =
                cannon_error_coefficient(cannon, error_constant(*tableau_of(m), p), p);
            ASSERT_TRUE(c.has_value());
            if (drag == 0.0 && p >= 2) {
                EXPECT_EQ(*c, 0.0);
                continue;
            }
            const double dt = k > 0.0 ? std::min(step_for(*c, p, t_end), 0.02 / k) : step_for(*c, p, t_end);
            const double theory_m = *c * std::pow(dt, p) * next_term_factor(*tableau_of(m), p, -k * dt);
            if (theory_m < 3e-11) {
                EXPECT_GE(p, 5);
                continue;
            }
            EXPECT_NEAR(max_error(m, cannon, dt, t_end) / theory_m, 1.0, 0.03);
            ++judged;
        }
    }
    EXPECT_GE(judged, 20); // of 3 × 20 (the drag-free cannon's 18 of order ≥ 2 have C = 0)
}

// The fit is the geometric mean of e/dtᵖ over the estimate's range, and only there.
TEST(ErrorCoefficient, FittedOverTheEstimatesRange) {
    const std::vector<double> dt{0.1, 0.2, 0.4, 0.8};
    const std::vector<double> e{2.0 * 0.01, 8.0 * 0.04, 2.0 * 0.16, 1.0};
    OrderEstimate est;
    est.order = 2.0;
    est.dt_lo_s = 0.1;
    est.dt_hi_s = 0.4;
    // e/dt² = 2, 8, 2 in the range (not 1/0.64 outside it): the geometric mean (2·8·2)^(1/3)
    EXPECT_NEAR(*fitted_error_coefficient(dt, e, est, 2), std::cbrt(32.0), 1e-12);
    EXPECT_FALSE(fitted_error_coefficient(dt, e, OrderEstimate{}, 2).has_value());
}

} // namespace
} // namespace odesim
