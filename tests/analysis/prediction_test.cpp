// The predicted run's maps: a tableau's R(h·Ĵ) keeps the cannon's linear invariant and is R(−k·h) on its
// velocity, and the predicted cannon error is the invariant's closed form (R(−k·h)ⁿ − e^(−k·tₙ))·(v0 − v∞)/k.
#include "analysis/prediction.hpp"

#include "cli/base/tableau_methods.hpp"
#include "methods/registry.hpp"
#include "scenes/cannon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace odesim {
namespace {

/// Every Runge–Kutta method's tableau: the built-ins' and the library's.
std::vector<Tableau> all_tableaus() {
    std::vector<Tableau> out;
    for (const AnyMethod& m : all_methods()) {
        std::visit(
            [&]<class M>(const M&) {
                if constexpr (HasTableau<M>) {
                    out.push_back(M::tableau());
                }
            },
            m);
    }
    for (const TableauRk& t : library_tableaus()) {
        out.push_back(t.tableau());
    }
    return out;
}

// On the cannon's axis (ω = 0, γ = k) a Runge–Kutta step keeps the linear invariant I = x + v/k, which
// grows by h/k per unit acceleration: I ↦ I + (h/k)·a0; and v − v∞ is multiplied by R(−k·h).
TEST(TableauStep, KeepsTheCannonsInvariantAndIsRAtMinusKh) {
    const double k = 25.0;
    for (const Tableau& t : all_tableaus()) {
        for (double h : {1e-3, 0.01, 0.07}) { // up to k·h = 1.75, where Euler is unstable
            SCOPED_TRACE(t.name + " at h " + std::to_string(h));
            const std::optional<AffineStep> s = tableau_step(t, h, 0.0, k);
            ASSERT_TRUE(s.has_value());
            const std::complex<double> r = *stability_function(t, -k * h);
            // Round-off grows with the coefficients' size (Tsitouras's reach 13): 10⁻¹⁴ per unit of Σ|a| +
            // Σ|b| beyond 4 (RK4's 2.5 and Euler's 1 keep 10⁻¹⁴).
            const double size = t.a.cwiseAbs().sum() + t.b.cwiseAbs().sum();
            const double tol = 1e-14 * std::max(1.0, size / 4.0) * std::max(1.0, std::abs(r.real()));
            // the increment k = M − I: M's velocity entry R(−kh), its position entry 1
            EXPECT_NEAR(1.0 + s->k(1, 1), r.real(), tol);
            EXPECT_EQ(s->k(1, 0), 0.0); // the velocity does not see the position
            EXPECT_NEAR(s->k(0, 0), 0.0, 1e-15);
            EXPECT_NEAR(s->k(0, 1) + (1.0 + s->k(1, 1)) / k, 1.0 / k, tol / k);
            EXPECT_NEAR(s->d(0) + s->d(1) / k, h / k, tol * h / k);
        }
    }
}

// A flight of n steps with no event: the velocity error is (R(−k·h)ⁿ − e^(−k·tₙ))·(v0 − v∞), v∞ = g/k, and
// the invariant makes the position error −1/k times it, at every step and every h, stable or not.
TEST(PredictRun, IsTheCannonsInvariantClosedForm) {
    CannonParams p;
    p.azimuth_deg = 20.0;
    const Cannon cannon(p);
    const double k = p.drag_kg_per_s / p.mass_kg;
    const Vec<3> v_inf(0.0, -p.gravity_mps2 / k, 0.0);
    const Vec<3> v0 = cannon.initial_state().v;
    for (const Tableau& t : all_tableaus()) {
        for (double h : {0.004, 0.02, 0.1}) {
            SCOPED_TRACE(t.name + " at h " + std::to_string(h));
            Horizon horizon;
            horizon.t_end_s = 40 * h; // 40 steps, unshortened
            const auto step_of = [&](double hh, double o2, double g) { return tableau_step(t, hh, o2, g); };
            const std::optional<Prediction> pred = predict_run(cannon, h, horizon, NoEvent{}, step_of);
            ASSERT_TRUE(pred.has_value());
            ASSERT_EQ(pred->compared, 40);
            const double r = stability_function(t, -k * h)->real();
            const double expected =
                std::abs(std::pow(r, 40) - std::exp(-k * 40 * h)) * (v0 - v_inf).norm() / k;
            EXPECT_NEAR(pred->final_error_m, expected, 1e-12 * (v0 - v_inf).norm() / k + 1e-9 * expected);
        }
    }
}

} // namespace
} // namespace odesim
