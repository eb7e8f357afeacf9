// A run's error predicted from the linear theory, by a route independent of the steppers: on an affine
// scene every method's step is an affine map of the state, known from its tableau (R(h·Ĵ)) or, for a
// partitioned method, its one-step matrix M(h). Its powers on the initial state are the numerical states,
// and their distances from the closed form the errors, at every step, without running the method.
#pragma once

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

/// One step of h on one axis of an isotropic affine scene, x'' = −ω²·x − γ·x' + a0, as an affine map of
/// w = (x, v): w ↦ w + k·w + d·a0, its increment kept apart from the identity (k = M − I) so that the
/// states can be summed as a run sums them, without the digits of I + k that k would lose.
struct AffineStep {
    Eigen::Matrix2d k;
    Eigen::Vector2d d;
};

/// The augmented system ŵ = (x, v, 1), ŵ' = Ĵ·ŵ with Ĵ = [[0, 1, 0], [−ω², −γ, 1], [0, 0, 0]] (a0 = 1):
/// homogeneous, so that a Runge–Kutta step is exactly ŵ ↦ R(h·Ĵ)·ŵ, the forcing included.
Eigen::Matrix3d augmented_generator(double omega2, double gamma);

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

    void observe(double error_m) {
        ++compared;
        max_abs_error_m = std::max(max_abs_error_m, error_m);
        final_error_m = error_m;
    }
};

/// The rates (ω², γ) of an isotropic linearisation, Ax = −ω²·I and Av = −γ·I, as both scenes' are; nothing
/// for another.
template <int D>
std::optional<Eigen::Vector2d> isotropic_rates(const Linearisation<D>& lin) {
    const bool isotropic =
        lin.dadx == lin.dadx(0, 0) * Mat<D>::Identity() && lin.dadv == lin.dadv(0, 0) * Mat<D>::Identity();
    return isotropic ? std::optional<Eigen::Vector2d>({-lin.dadx(0, 0), -lin.dadv(0, 0)}) : std::nullopt;
}

namespace detail {
/// The predicted numerical state, one column (x_i, v_i) per axis, advanced by an AffineStep: its increment
/// added with Kahan's compensated summation (c the part rounded away, carried to the next step), so that
/// the prediction's own round-off does not grow with the steps and stays below a run's.
template <int D>
struct AxisStates {
    Eigen::Matrix<double, 2, D> w;
    Eigen::Matrix<double, 1, D> a0;
    Eigen::Matrix<double, 2, D> c = Eigen::Matrix<double, 2, D>::Zero();

    void advance(const AffineStep& step) {
        const Eigen::Matrix<double, 2, D> y = step.k * w + step.d * a0 - c;
        const Eigen::Matrix<double, 2, D> t = w + y;
        c = (t - w) - y;
        w = t;
    }
    State<D> state() const {
        State<D> s;
        s.x = w.row(0).transpose();
        s.v = w.row(1).transpose();
        return s;
    }
};
} // namespace detail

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
    for (std::int64_t n = 0; n < total; ++n) {
        const bool is_last = shortened && n + 1 == total;
        const St before = num.state();
        num.advance(is_last ? *last : *full);
        const St after = num.state();
        if (!is_bounded(after, horizon.divergence_limit)) {
            p.status = Status::diverged;
            return p;
        }
        if (event.crossed(before, after)) {
            double t_event = 0.0;
            const St impact =
                event.locate(scene, before, after, times(n), is_last ? plan.last_step_s : dt_s, t_event);
            p.observe((impact.x - scene.exact(t_event).x).norm());
            p.status = Status::landed;
            return p;
        }
        const double t_s = closed && n + 1 == total ? horizon.t_end_s : times(n + 1);
        p.observe((after.x - scene.exact(t_s).x).norm());
    }
    if (!closed) {
        p.status = Status::diverged; // out of steps before the event
    }
    return p;
}

/// The AffineStep of method M (a Runge–Kutta method with a tableau, or a partitioned one), for steps of h.
template <class M>
std::optional<AffineStep> method_step(double h, double omega2, double gamma) {
    if constexpr (PartitionedAffine<M>) {
        return AffineStep{M::stability_matrix(h, omega2, gamma) - Eigen::Matrix2d::Identity(),
                          M::forcing_response(h, omega2, gamma)};
    } else {
        static const Tableau t = M::tableau();
        return tableau_step(t, h, omega2, gamma);
    }
}

} // namespace odesim
