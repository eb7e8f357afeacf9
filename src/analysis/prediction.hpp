// A run's error predicted from the linear theory, by a route independent of the steppers: on an affine
// scene every method's step is an affine map of the state, known from its tableau (R(h·Ĵ)) or, for a
// partitioned method, its one-step matrix M(h). Its powers on the initial state are the numerical states,
// and their distances from the closed form the errors, at every step, without running the method.
#pragma once

#include "analysis/affine_step.hpp"
#include "analysis/exact_path.hpp"
#include "core/integrate.hpp"
#include "core/method.hpp"
#include "core/scene.hpp"
#include "core/step_times.hpp"
#include "core/tableau.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace odesim {

/// A Runge–Kutta method's step from its tableau: R(Z) at the matrix Z = h·Ĵ (its increment R(Z) − I),
///   R(Z) = I + (bᵀ⊗I)·(I − A⊗Z)⁻¹·(1⊗Z),
/// which is what the stages do on a linear system (k = (I − A⊗Z)⁻¹·(1⊗Z)·ŵ, ŵ₁ = ŵ + (bᵀ⊗I)·k): one solve
/// of size 3s. Nothing when I − A⊗Z is singular (h·λ at a pole of R).
std::optional<AffineStep> tableau_step(const Tableau& t, double h, double omega2, double gamma);

/// A partitioned method's step: its one-step matrix M(h) on x'' = −ω²·x − γ·x' and its response to a
/// constant acceleration a0 (forcing_response), both declared by the method.
template <class M>
concept PartitionedAffine = Method<M> && requires(double h) {
    { M::stability_matrix(h, h, h) } -> std::same_as<Eigen::Matrix2d>;
    { M::forcing_response(h, h, h) } -> std::same_as<Eigen::Vector2d>;
};

/// What the theory predicts of a run: the errors the comparison would measure (|x_n − p(t_n)| over the
/// states n ≥ 1 it would see, p the closed form).
struct Prediction {
    double max_abs_error_m = 0.0;
    double final_error_m = 0.0;
    std::int64_t compared = 0; ///< states n ≥ 1 predicted (as Comparison::count)
    Status status = Status::completed;

    /// A state's squared error: the largest and the last are kept squared, their roots taken once at the end
    /// (the same numbers: the square root is monotonic and correctly rounded), so that no root waits in the
    /// loop.
    void observe_squared(double error2_m2) {
        ++compared;
        max_error2_m2_ = std::max(max_error2_m2_, error2_m2);
        final_error2_m2_ = error2_m2;
    }
    Prediction& finished(Status s) {
        status = s;
        max_abs_error_m = std::sqrt(max_error2_m2_);
        final_error_m = std::sqrt(final_error2_m2_);
        return *this;
    }

private:
    double max_error2_m2_ = 0.0;
    double final_error2_m2_ = 0.0;
};

/// The run predicted: `step_of(h, ω², γ)` gives the method's AffineStep for steps of h (or nothing); the
/// horizon, the event and the divergence bound are the run's, and so are its times (t_end for a closed
/// horizon's shortened last step). The numerical states are the powers of the method's map on the initial
/// state, accumulated one step at a time, the exact ones the closed form, as the comparison takes it; the
/// event is located on the predicted states as the run locates it on its own. Nothing when the scene is not
/// isotropic or a step has no map.
template <AffineScene S, class Event, class StepOf>
std::optional<Prediction> predict_run(const S& scene, double dt_s, const Horizon& horizon, const Event& event,
                                      const StepOf& step_of) {
    using St = typename S::StateType;
    const auto lin = scene.linearisation();
    const std::optional<Eigen::Vector2d> rates = isotropic_rates(lin);
    const StepPlan plan = plan_steps(horizon, dt_s);
    const bool shortened = plan.last_step_s > 0.0;
    const std::optional<AffineStep> full = rates ? step_of(dt_s, (*rates)(0), (*rates)(1)) : std::nullopt;
    const std::optional<AffineStep> last =
        shortened && rates ? step_of(plan.last_step_s, (*rates)(0), (*rates)(1)) : full;
    if (!full || !last) {
        return std::nullopt;
    }
    const St s0 = scene.initial_state();
    detail::AxisStates<S::dim> num{.w = {}, .a0 = lin.a0.transpose()};
    num.w << s0.x.transpose(), s0.v.transpose();
    Prediction p;
    const bool closed = std::isfinite(horizon.t_end_s);
    const std::int64_t total = plan.full_steps + (shortened ? 1 : 0);
    const StepTimes times(dt_s);
    ExactPath<S> exact(scene, dt_s); // the closed form along the run, as the comparison takes it
    exact.at(0, 0.0);
    // One predicted step from state n by `map`, a step of h, with exact_next() the closed form at state n +
    // 1: how the predicted run ends there, if it does.
    auto step = [&](std::int64_t n, const AffineStep& map, double h, auto&& exact_next)
                    __attribute__((always_inline))
                        ->std::optional<Status> {
        const St before = num.state();
        num.advance(map);
        const St after = num.state();
        if (!is_bounded(after, horizon.divergence_limit)) {
            return Status::diverged;
        }
        if (event.crossed(before, after)) {
            double t_event = 0.0;
            const St impact = event.locate(scene, before, after, times(n), h, t_event);
            p.observe_squared((impact.x - scene.exact(t_event).x).squaredNorm());
            return Status::landed;
        }
        p.observe_squared((after.x - exact_next().x).squaredNorm());
        return std::nullopt;
    };
    for (std::int64_t n = 0; n < total; ++n) {
        // Up to the path's next anchor (and short of a closed horizon's last state, which may be off the
        // grid) the path advances in this inner loop beside the predicted states, both in registers; the
        // step after it takes the anchor or the last state.
        typename ExactPath<S>::Run run = exact.run_from(n + 1);
        const std::int64_t run_end = std::min(run.end, closed ? total : total + 1);
        for (; n + 1 < run_end; ++n) {
            if (const std::optional<Status> end = step(n, *full, dt_s, [&] { return run.advance(); })) {
                return p.finished(*end);
            }
        }
        exact.resume(run);
        if (n == total) {
            break;
        }
        const bool is_last = shortened && n + 1 == total;
        const double t_s = closed && n + 1 == total ? horizon.t_end_s : times(n + 1);
        if (const std::optional<Status> end =
                step(n, is_last ? *last : *full, is_last ? plan.last_step_s : dt_s,
                     [&]() -> St { return exact.at(n + 1, t_s); })) {
            return p.finished(*end);
        }
    }
    return p.finished(closed ? Status::completed : Status::diverged); // open: out of steps before the event
}

/// The AffineStep of method M (a Runge–Kutta method with a tableau, or a partitioned one), for steps of h.
template <class M>
std::optional<AffineStep> method_step(double h, double omega2, double gamma) {
    if constexpr (PartitionedAffine<M>) {
        return AffineStep{M::stability_matrix(h, omega2, gamma) - Eigen::Matrix2d::Identity(),
                          M::forcing_response(h, omega2, gamma)};
    } else {
        thread_local const Tableau t = M::tableau(); // per thread: a sweep's workers share nothing
        return tableau_step(t, h, omega2, gamma);
    }
}

} // namespace odesim
