// Theory's error coefficient C (max_abs_error ≈ C·dtᵖ) against measured runs of every Runge–Kutta method,
// at a step where the error is far above round-off and far below saturation; and the fit's C.
#include "analysis/error_coefficient.hpp"

#include "analysis/comparison.hpp"
#include "analysis/tableau.hpp"
#include "analysis/tableau_methods.hpp"
#include "methods/registry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
template <class S>
double max_error(const AnyMethod& method, const S& scene, double dt_s, double t_end_s) {
    Comparison<S> c(scene);
    Horizon h;
    h.t_end_s = t_end_s;
    integrate(method, scene, dt_s, h, NoEvent{}, c);
    return c.max_error_m();
}

// The envelope of the error grows linearly to A·ω·T·|c|·ωᵖ·dtᵖ; the largest error over the run lies on
// it within the last half period (P = 3.63 s of T = 20 s): between 1 − P/(2T) = 0.91 of it and it, to
// the next order's few percent.
TEST(ErrorCoefficient, UndampedSpringIsTheEnvelopeOfTheMeasuredError) {
    const Spring spring{SpringParams{}};
    const double t_end = 20.0;
    int not_asymptotic = 0;
    for (const AnyMethod& m : runge_kutta_methods()) {
        SCOPED_TRACE(std::string(info(m).name));
        const int p = order(*tableau_of(m));
        const std::optional<double> c =
            spring_error_coefficient(spring, t_end, error_constant(*tableau_of(m), p), p);
        ASSERT_TRUE(c.has_value());
        const double omega = std::sqrt(SpringParams{}.k_n_per_m / SpringParams{}.mass_kg);
        const double dt = step_for(*c, p, t_end);
        const double two_terms = next_term_factor(*tableau_of(m), p, {0.0, omega * dt});
        if (std::abs(two_terms - 1.0) > 0.1) {
            // The leading term is not the error at any step above round-off (Tsitouras's pair): theory's
            // coefficient is the asymptote only, which the order study's fit approaches from above.
            ++not_asymptotic;
            continue;
        }
        const double ratio = max_error(m, spring, dt, t_end) / (*c * std::pow(dt, p) * two_terms);
        EXPECT_GT(ratio, 0.9);
        EXPECT_LT(ratio, 1.03);
    }
    EXPECT_LE(not_asymptotic, 1) << "methods whose next term is over 10 % of the leading one";
    SpringParams damped;
    damped.damping_kg_per_s = 1.0;
    EXPECT_FALSE(spring_error_coefficient(Spring(damped), t_end, -0.5, 1).has_value());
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
