// The closed form along a run (ExactPath), advanced by the exact flow of one step: against the closed forms
// in long double, as close as the scenes' closed form evaluated anew, within 10⁻¹⁴ of the state, at every
// state of long runs on both scenes, drag-free and damped included.
#include "analysis/exact_path.hpp"

#include "core/step_times.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace odesim {
namespace {

/// The closed forms again, in long double (64-bit significands): a reference for both the path and the
/// scenes' own closed forms, whose round-off grows with the phase ω·t or the decay k·t they evaluate.
struct Reference {
    long double x, v;
};

/// The spring about its equilibrium: u = e^(−αt)·(u0·C + (v0 + α·u0)·S), v = e^(−αt)·(v0·C − (α·(v0 + α·u0) +
/// D·u0)·S), with C' = −D·S, S' = C (cos and sin/√D, 1 and t, or cosh and sinh/√−D).
Reference spring_reference(const SpringParams& p, long double t) {
    const long double m = p.mass_kg, k = p.k_n_per_m, c = p.damping_kg_per_s, g = p.gravity_mps2;
    const long double y_eq = -m * g / k;
    const long double u0 = p.y0_m - y_eq, v0 = p.v0_mps;
    const long double alpha = c / (2 * m);
    const long double d = k / m - alpha * alpha;
    long double cc = 1, ss = t;
    if (d > 1e-12L * k / m) {
        const long double w = std::sqrt(d);
        cc = std::cos(w * t);
        ss = std::sin(w * t) / w;
    } else if (d < -1e-12L * k / m) {
        const long double w = std::sqrt(-d);
        cc = std::cosh(w * t);
        ss = std::sinh(w * t) / w;
    }
    const long double decay = std::exp(-alpha * t), b = v0 + alpha * u0;
    return {y_eq + decay * (u0 * cc + b * ss), decay * (v0 * cc - (alpha * b + d * u0) * ss)};
}

/// One axis of the cannon: v = v0·e^(−kt) + a·(1 − e^(−kt))/k, x = v0·(1 − e^(−kt))/k + a·(t − (1 −
/// e^(−kt))/k)/k.
Reference cannon_axis_reference(long double v0, long double a, long double k, long double t) {
    if (k == 0) {
        return {v0 * t + a * t * t / 2, v0 + a * t};
    }
    const long double f = -std::expm1(-k * t) / k; // (1 − e^(−kt))/k
    return {v0 * f + a * (t - f) / k, v0 * std::exp(-k * t) + a * f};
}

/// Largest distance from the reference over the run, of positions and velocities each over the largest the
/// reference reaches, for the path and for the scene's closed form evaluated at every state.
struct Distances {
    double path = 0.0;
    double closed_form = 0.0;
    /// The rounding of the time itself, ρ·t·ε at the last state (ρ = √ω² + γ): t_n is a double, and the state
    /// the path reaches in n steps of h from an anchor is at the anchor's time plus n·h, not at t_n rounded.
    double time_rounding = 0.0;
};

/// Follows `steps` states of dt on the scene, comparing every `check_every`-th (just before an anchor when
/// they coincide) and the last with the reference.
template <AffineScene S, class Ref>
Distances distances(const S& scene, const Ref& reference, double dt_s, std::int64_t steps,
                    std::int64_t check_every) {
    ExactPath<S> path(scene, dt_s);
    EXPECT_GT(path.anchor_every(), 1) << "the path would evaluate the closed form at every state";
    const StepTimes times(dt_s);
    double path_x = 0.0, path_v = 0.0, closed_x = 0.0, closed_v = 0.0, max_x = 0.0, max_v = 0.0;
    std::int64_t advanced = 0;
    for (std::int64_t n = 0; n <= steps; ++n) {
        const double t = times(n);
        const typename S::StateType& p = path.at(n, t);
        advanced += path.closed_form() ? 0 : 1;
        if (n % check_every == check_every - 1 || n == steps) {
            const typename S::StateType e = scene.exact(t);
            double dx_path = 0.0, dv_path = 0.0, dx_closed = 0.0, dv_closed = 0.0, nx = 0.0, nv = 0.0;
            for (int i = 0; i < S::dim; ++i) {
                const Reference r = reference(i, static_cast<long double>(t));
                const auto sq = [](long double a) { return static_cast<double>(a * a); };
                dx_path += sq(p.x(i) - r.x);
                dv_path += sq(p.v(i) - r.v);
                dx_closed += sq(e.x(i) - r.x);
                dv_closed += sq(e.v(i) - r.v);
                nx += sq(r.x);
                nv += sq(r.v);
            }
            max_x = std::max(max_x, std::sqrt(nx));
            max_v = std::max(max_v, std::sqrt(nv));
            path_x = std::max(path_x, std::sqrt(dx_path));
            path_v = std::max(path_v, std::sqrt(dv_path));
            closed_x = std::max(closed_x, std::sqrt(dx_closed));
            closed_v = std::max(closed_v, std::sqrt(dv_closed));
        }
    }
    EXPECT_GT(advanced, steps / 2);
    const auto lin = scene.linearisation();
    const double rho = std::sqrt(std::abs(lin.dadx(0, 0))) + std::abs(lin.dadv(0, 0));
    return {std::max(path_x / max_x, path_v / max_v), std::max(closed_x / max_x, closed_v / max_v),
            rho * times(steps) * std::numeric_limits<double>::epsilon()};
}

/// The path is as close to the reference as the closed form itself is, but for the time's rounding, within
/// 10⁻¹⁴.
void expect_as_close_as_the_closed_form(const Distances& d) {
    EXPECT_LT(d.path, d.closed_form + d.time_rounding + 1e-14)
        << "closed form itself: " << d.closed_form << ", the time's rounding: " << d.time_rounding;
}

TEST(ExactPath, MatchesTheClosedFormOnLongCannonFlights) {
    for (double drag : {0.0, 1.0, 50.0}) {
        for (double dt : {1e-6, 1e-4, 0.01}) {
            SCOPED_TRACE("drag " + std::to_string(drag) + " at dt " + std::to_string(dt));
            CannonParams p;
            p.drag_kg_per_s = drag;
            p.azimuth_deg = 30.0;
            const Cannon cannon(p);
            const Vec<3> v0 = cannon.initial_state().v;
            const auto reference = [&](int i, long double t) {
                return cannon_axis_reference(v0(i), i == 1 ? -p.gravity_mps2 : 0.0, drag / p.mass_kg, t);
            };
            // 2·10⁵ states, or 100 s of flight (far below the ground: the closed form is defined there too)
            const auto steps = static_cast<std::int64_t>(std::min(2e5, 100.0 / dt));
            expect_as_close_as_the_closed_form(distances(cannon, reference, dt, steps, 5));
        }
    }
}

TEST(ExactPath, MatchesTheClosedFormOnLongSpringRuns) {
    const double critical = 2.0 * std::sqrt(15.0 * 5.0);
    for (double damping : {0.0, 3.0, critical, 40.0}) {
        for (double dt : {1e-5, 1e-3, 0.05}) {
            SCOPED_TRACE("damping " + std::to_string(damping) + " at dt " + std::to_string(dt));
            SpringParams p;
            p.damping_kg_per_s = damping;
            p.y0_m = 0.5;
            p.v0_mps = -1.0;
            const Spring spring(p);
            const auto steps = static_cast<std::int64_t>(std::min(2e5, 200.0 / dt));
            const auto reference = [&](int, long double t) { return spring_reference(p, t); };
            expect_as_close_as_the_closed_form(distances(spring, reference, dt, steps, 5));
        }
    }
}

// A stiff spring (ω·dt = 0.32 with ω² = 10¹⁵ s⁻²): the flow is computed in balanced units, so that its
// round-off is that of its modes, not of ω²·h in metres and seconds.
TEST(ExactPath, MatchesTheClosedFormOnAStiffSpring) {
    SpringParams p;
    p.mass_kg = 1e-6;
    p.k_n_per_m = 1e9;
    const Spring spring(p);
    const auto reference = [&](int, long double t) { return spring_reference(p, t); };
    expect_as_close_as_the_closed_form(distances(spring, reference, 1e-8, 200'000, 5));
}

// 10⁸ states of the undamped spring (10 s at dt 10⁻⁷ s), checked at every 4099th state and the last: the
// anchors keep the path's error from growing with the run.
TEST(ExactPath, StaysWithinTenToTheMinusFourteenOverAHundredMillionSteps) {
    SpringParams p;
    p.y0_m = 1.0;
    const Spring spring(p);
    const auto reference = [&](int, long double t) { return spring_reference(p, t); };
    expect_as_close_as_the_closed_form(distances(spring, reference, 1e-7, 100'000'000, 4099));
}

// Off the grid (an event's time, a shortened last step) the closed form itself is used, and the path
// resumes only at the next state on the grid.
TEST(ExactPath, IsTheClosedFormOffTheGridAndAtAnchors) {
    const Spring spring(SpringParams{});
    const double dt = 0.01;
    ExactPath<Spring> path(spring, dt);
    const std::int64_t every = path.anchor_every();
    ASSERT_GT(every, 8);
    const StepTimes times(dt);
    for (std::int64_t n = 0; n <= 2 * every + 3; ++n) {
        path.at(n, times(n));
        EXPECT_EQ(path.closed_form(), n % every == 0) << "state " << n;
    }
    const std::int64_t n = 2 * every + 4;
    const double off = times(n) - 0.3 * dt;
    const Spring::StateType s = path.at(n, off);
    EXPECT_TRUE(path.closed_form());
    EXPECT_EQ(s.x, spring.exact(off).x);
    path.at(n + 1, times(n + 1)); // after an off-grid state: anchored again
    EXPECT_TRUE(path.closed_form());
    path.at(n + 2, times(n + 2));
    EXPECT_FALSE(path.closed_form());
}

} // namespace
} // namespace odesim
