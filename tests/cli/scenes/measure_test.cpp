// A run's measurement: the timing of a long run reruns only its first steps; its predicted errors are its
// measured ones to round-off.
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/spring_setup.hpp"
#include "cli/base/tableau_methods.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace odesim::cli {
namespace {

TEST(TimingHorizon, AShortRunIsTimedWhole) {
    Horizon closed;
    closed.t_end_s = 20.0;
    const Horizon timed = timing_horizon(closed, 2000, 0.01);
    EXPECT_EQ(timed.t_end_s, 20.0);
    EXPECT_EQ(timed.max_steps, closed.max_steps);
    const Horizon open; // a flight: it ends at its event
    EXPECT_EQ(timing_horizon(open, timing_steps_max, 1e-5).max_steps, open.max_steps);
}

TEST(TimingHorizon, ALongRunIsTimedOnItsFirstSteps) {
    Horizon closed;
    closed.t_end_s = 90.0;
    const Horizon timed = timing_horizon(closed, 900'000'000, 1e-7);
    const StepPlan plan = plan_steps(timed, 1e-7);
    EXPECT_EQ(plan.full_steps, timing_steps_max);
    EXPECT_EQ(plan.last_step_s, 0.0);

    const Horizon open;
    const Horizon flight = timing_horizon(open, 2'900'000, 1e-6);
    EXPECT_EQ(flight.t_end_s, std::numeric_limits<double>::infinity());
    EXPECT_EQ(plan_steps(flight, 1e-6).full_steps, timing_steps_max);
}

/// The errors the linear theory predicts against those a run measures, for every built-in and library
/// method at steps from 1e-4 s to past every stability limit. Both are e_n = |x_n − p(t_n)| against the
/// same closed form, so they differ only by the round-off of their numerical states: one computed by the
/// method's step(), the other as the powers of its one-step map. Each step adds a few ulps of its largest
/// intermediate term to either: the state, or the terms of R(z) and the stages, which grow as e^(h·ρ) with
/// ρ = ω + γ ≥ |λ| bounding the eigenvalues, and the position moves by up to h·|v0| within a step (the impact
/// is interpolated inside the one that crosses). The map carries both errors as it carries the state, so
/// after n steps they differ by at most a small multiple of n·ε·e^(h·ρ)·(the largest exact position + the
/// largest error + h·|v0|).
template <class Setup>
void expect_predicted_as_measured(const Setup& setup, const std::vector<double>& steps,
                                  bool exact_above_first_order = false) {
    using S = typename Setup::SceneType;
    std::vector<AnyMethod> methods = all_methods();
    for (const TableauRk& t : library_tableaus()) {
        methods.emplace_back(t);
    }
    const auto rates = isotropic_rates(setup.scene.linearisation());
    ASSERT_TRUE(rates.has_value());
    const double rho = std::sqrt((*rates)(0)) + (*rates)(1);
    const double v0 = setup.scene.initial_state().v.norm();
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (const AnyMethod& method : methods) {
        int resolved = 0;
        for (double dt : steps) {
            Comparison<S> c(setup.scene);
            RunOutput<S> none;
            const Measured m = measure(setup, method, dt, 1'000'000'000, c, none, 0.0, 10.0, Predict::yes);
            SCOPED_TRACE(std::string(info(method).name) + " at dt " + std::to_string(dt));
            ASSERT_TRUE(m.prediction.has_value());
            const Prediction& p = *m.prediction;
            EXPECT_EQ(p.status, m.outcome.status);
            ASSERT_EQ(p.compared, c.count());
            const double size_m = std::exp(dt * rho) * (c.max_exact_norm_m() + c.max_error_m() + dt * v0);
            const double unit = static_cast<double>(m.outcome.steps) * eps * size_m;
            EXPECT_LE(std::abs(p.max_abs_error_m - c.max_error_m()), 4.0 * unit);
            EXPECT_LE(std::abs(p.final_error_m - c.error_m()), 4.0 * unit);
            resolved += c.max_error_m() > 1e6 * unit; // truncation, not round-off: the agreement is a check
        }
        // drag-free, the methods of order >= 2 integrate the parabola exactly: round-off only
        EXPECT_TRUE(resolved > 0 || (exact_above_first_order && info(method).order >= 2))
            << info(method).name;
    }
}

/// 1e-4 s to `top`, three steps a decade (log-spaced).
std::vector<double> step_grid(double top_s) {
    std::vector<double> steps;
    for (double dt = 1e-4; dt <= top_s; dt *= std::cbrt(10.0)) {
        steps.push_back(dt);
    }
    return steps;
}

CannonSetup cannon_with_drag(double drag_kg_per_s) {
    CannonSetup::Flags f;
    f.drag_kg_per_s = drag_kg_per_s;
    f.azimuth_deg = 30.0; // every axis moves
    return CannonSetup(f);
}

SpringSetup spring_with_damping(double damping_kg_per_s) {
    SpringSetup::Flags f;
    f.damping_kg_per_s = damping_kg_per_s;
    f.y0_m = 0.5;
    f.duration_s = 10.0;
    return SpringSetup(f);
}

// Euler's limit on the cannon is 2/k = 0.08 s (k = 25/s), RK4's 0.11 s; the flight lasts 0.77 s.
TEST(Predicted, AsMeasuredOnTheCannonWithDrag) {
    expect_predicted_as_measured(cannon_with_drag(50.0), step_grid(0.5));
}

TEST(Predicted, AsMeasuredOnTheCannonWithoutDrag) {
    expect_predicted_as_measured(cannon_with_drag(0.0), step_grid(1.0), true);
}

// ω = √3/s: the explicit methods' limits on the undamped spring are at most 2.83/ω = 1.6 s.
TEST(Predicted, AsMeasuredOnTheUndampedSpring) {
    expect_predicted_as_measured(spring_with_damping(0.0), step_grid(4.0));
}

TEST(Predicted, AsMeasuredOnTheDampedSpring) {
    expect_predicted_as_measured(spring_with_damping(5.0), step_grid(4.0));
}

// c = 2·√(k·m): the double eigenvalue −ω, where M(h) is a Jordan block in the limit.
TEST(Predicted, AsMeasuredOnTheCriticallyDampedSpring) {
    expect_predicted_as_measured(spring_with_damping(2.0 * std::sqrt(15.0 * 5.0)), step_grid(4.0));
}

} // namespace
} // namespace odesim::cli
