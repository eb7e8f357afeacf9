// Step-size control for embedded pairs: the error norm, the I and PI controllers, the starting step, and
// the adaptive time loop, which serves a pair's stepper (methods/tableau_rk.hpp's PairStepper: explicit on
// any scene, diagonally implicit on an affine one), with the same event and observers as the fixed-step loop.
#pragma once

#include "core/fixed_power.hpp"
#include "core/integrate.hpp"
#include "core/method.hpp"
#include "core/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace odesim {

/// What a step's error is measured against: component i of the state is allowed atol + rtol·|y_i|.
struct Tolerance {
    double rtol = 1e-6;
    double atol = 1e-9;
};

/// The square of the error norm of a step from y0 to y1 with error estimate err: the mean over the 2·dim
/// components of (err_i / (atol + rtol·max(|y0_i|, |y1_i|)))². The loop compares it with 1 and takes its
/// power (Controller::Gains), so that no square root lies between a step and the next step's size (nor a
/// division: the mean is a product with 1/(2·dim)).
template <int D>
double squared_error_norm(const State<D>& err, const State<D>& y0, const State<D>& y1, const Tolerance& tol) {
    const Vec<D> sx = tol.atol + tol.rtol * y0.x.cwiseAbs().cwiseMax(y1.x.cwiseAbs()).array();
    const Vec<D> sv = tol.atol + tol.rtol * y0.v.cwiseAbs().cwiseMax(y1.v.cwiseAbs()).array();
    const double sum = err.x.cwiseQuotient(sx).squaredNorm() + err.v.cwiseQuotient(sv).squaredNorm();
    constexpr double mean = 1.0 / (2.0 * D);
    return sum * mean;
}

/// The error norm of a step from y0 to y1 with error estimate err: the RMS over the 2·dim components of
/// err_i / (atol + rtol·max(|y0_i|, |y1_i|)). A step is accepted when it is at most 1.
template <int D>
double error_norm(const State<D>& err, const State<D>& y0, const State<D>& y1, const Tolerance& tol) {
    return std::sqrt(squared_error_norm(err, y0, y1, tol));
}

enum class ControllerKind { i, pi };

constexpr const char* to_string(ControllerKind k) {
    return k == ControllerKind::i ? "i" : "pi";
}

/// The step-size controller: the factor the next step is the last one's. With k = q + 1, q the lower of
/// the pair's two orders (the estimate is O(h^k)) and err the error norm:
///   I:  safety · err^(−1/k)
///   PI: safety · err^(−0.85/k) · err_prev^(0.2/k)   (the stabilised controller of Hairer & Wanner's
///       DOPRI5 code, err^(−(1/k − 0.75β))·err_prev^β with its β = 0.04 at k = 5, written per 1/k for any
///       pair; Hairer, Nørsett & Wanner Vol. I, II.4; err_prev the last accepted step's norm). A run at a
///       steady error settles where the factor is 1, err = safety^(k/0.65) ≈ 0.44 at k = 5: Gustafsson's
///       gains 0.7/k and 0.4/k settle at 0.17, and took a third more steps than the I controller on the
///       cannon
/// limited to [shrink_min, grow_max], and to at most 1 right after a rejected step.
struct Controller {
    ControllerKind kind = ControllerKind::pi;
    int q = 1;
    double safety = 0.9;
    double grow_max = 5.0;
    double shrink_min = 0.2;

    /// What the loop needs of the controller, worked out once per run (Controller::gains).
    struct Gains {
        const FixedPower* of_error = nullptr;    ///< (err²)^(−1/(2k)) (I) or (err²)^(−0.85/(2k)) (PI)
        const FixedPower* of_previous = nullptr; ///< (err_prev²)^(0.1/k) (PI), 1 (I)
        double safety = 0.9;
        double shrink_min = 0.2;
        double grow_max = 5.0;

        /// The factor, from e2 = err² (taken at least 10⁻²⁰: an exact step may grow by grow_max, no more)
        /// and memory = memory_of the last accepted step's err² (safety before any):
        ///   of_error(err²)·memory = err^(−0.85/k)·safety·err_prev^(0.2/k)   (PI),
        /// so that only a power (FixedPower: a polynomial and a load, no library call), a multiplication
        /// and the limits lie between a step's error and the next step's size.
        double factor(double e2, double memory, bool after_rejection) const {
            return std::clamp((*of_error)(std::max(e2, 1e-20)) * memory, shrink_min,
                              after_rejection ? 1.0 : grow_max);
        }
        /// The memory the next factor takes of an accepted step's e2 = err²: err_prev at least 10⁻⁴.
        double memory_of(double e2) const { return safety * (*of_previous)(std::max(e2, 1e-8)); }
    };

    Gains gains() const {
        const double k = q + 1.0;
        const bool pi = kind == ControllerKind::pi;
        return {&FixedPower::of((pi ? -0.85 : -1.0) / (2.0 * k)), &FixedPower::of(pi ? 0.1 / k : 0.0), safety,
                shrink_min, grow_max};
    }
};

/// The starting step of Hairer, Nørsett & Wanner, Vol. I, II.4 ("Automatic step size control", the
/// algorithm after (4.14)), for a method of order p, in the norm of error_norm with y1 = y0 (sc_i = atol +
/// rtol·|y0_i|): d0 = ‖y0‖, d1 = ‖f(y0)‖, h0 = 0.01·d0/d1 (10⁻⁶ when either is below 10⁻⁵); one Euler step
/// of h0 and d2 = ‖f(y1) − f(y0)‖/h0; h1 = (0.01/max(d1, d2))^(1/(p+1)) (max(10⁻⁶, h0·10⁻³) when both are
/// at most 10⁻¹⁵); the step is min(100·h0, h1). Costs two evaluations. Out of line: the flattened loop
/// (adaptive_loop) calls it once a run.
template <Scene S>
[[gnu::noinline]] double starting_step(const S& scene, const typename S::StateType& y0, int p,
                                       const Tolerance& tol) {
    using St = typename S::StateType;
    const St f0 = derivative(scene, y0);
    const double d0 = error_norm(y0, y0, y0, tol);
    const double d1 = error_norm(f0, y0, y0, tol);
    const double h0 = d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1;
    St y1 = y0;
    y1.x += h0 * f0.x;
    y1.v += h0 * f0.v;
    St df = derivative(scene, y1);
    df.x -= f0.x;
    df.v -= f0.v;
    const double d2 = error_norm(df, y0, y0, tol) / h0;
    const double h1 = std::max(d1, d2) <= 1e-15 ? std::max(1e-6, h0 * 1e-3)
                                                : std::pow(0.01 / std::max(d1, d2), 1.0 / (p + 1.0));
    return std::min(100.0 * h0, h1);
}

/// How an adaptive run steps: its tolerance and controller, its first step (the starting step's when 0),
/// and the bounds of its steps. A step the controller wants below dt_min fails the run.
struct AdaptivePlan {
    Tolerance tol;
    Controller controller;
    int order = 1; ///< the order of the solution stepped (for the starting step)
    double dt0_s = 0.0;
    double dt_min_s = 0.0;
    double dt_max_s = std::numeric_limits<double>::infinity();
};

/// What an adaptive run did, beyond its Outcome (whose steps are the accepted steps).
struct AdaptiveStats {
    std::int64_t accepted = 0;
    std::int64_t rejected = 0;
    double dt_min_s = std::numeric_limits<double>::infinity(); ///< over the accepted steps
    double dt_max_s = 0.0;
    double dt_sum_s = 0.0;
    bool step_too_small = false; ///< ended as diverged: the controller asked for a step below dt_min
    double dt_mean_s() const { return accepted > 0 ? dt_sum_s / static_cast<double>(accepted) : 0.0; }
};

/// The adaptive time loop's state between steps (integrate_adaptive): the state and its time, the next
/// step to try, the controller's memory, and what the run has counted.
template <Scene S, class Stepper, class Event, class Observer>
class AdaptiveRun {
public:
    using St = typename S::StateType;

    AdaptiveRun(const S& scene, const Stepper& stepper, int stages, const AdaptivePlan& plan,
                const Horizon& horizon, const Event& event, Observer& observer, AdaptiveStats& stats)
        : scene_(scene), stepper_(stepper), stages_(stages), plan_(plan), horizon_(horizon), event_(event),
          observer_(observer), stats_(stats), gains_(plan.controller.gains()), s_(scene.initial_state()) {
        shown_ = s_;
        observer_(std::int64_t{0}, 0.0, shown_);
        memory_ = gains_.safety;
        h_ = plan.dt0_s > 0.0 ? plan.dt0_s : starting_step(scene, s_, plan.order, plan.tol);
        out_.rhs_evals += plan.dt0_s > 0.0 ? 0 : 2;
        h_ = std::min(h_, plan.dt_max_s);
    }

    /// Tries one step; false once the run has ended (the horizon, the event, divergence, a step too small).
    bool attempt() {
        if (h_ < plan_.dt_min_s || !(h_ > 0.0)) {
            stats_.step_too_small = true;
            out_.status = Status::diverged;
            return false;
        }
        const bool last = closed() && t_ + h_ >= horizon_.t_end_s * (1.0 - 1e-12);
        const double step = last ? horizon_.t_end_s - t_ : h_;
        if (!f_known_) {
            f_ = derivative(scene_, s_);
            ++out_.rhs_evals;
            f_known_ = true;
        }
        St next = s_;
        St err;
        St f_next;
        stepper_.step(scene_, step, next, f_, err, f_next);
        out_.rhs_evals += stages_ - 1;
        const double e2 = squared_error_norm(err, s_, next, plan_.tol);
        if (!(e2 <= 1.0)) { // rejected (a NaN norm too): a smaller step
            ++stats_.rejected;
            h_ = step * (std::isfinite(e2) ? gains_.factor(e2, memory_, true) : gains_.shrink_min);
            after_rejection_ = true;
            return true;
        }
        if (!is_bounded(next, horizon_.divergence_limit)) [[unlikely]] {
            out_.status = Status::diverged;
            t_unbounded_ = t_ + step;
            return false;
        }
        return accept(next, f_next, step, e2, last);
    }

    /// As the fixed-step loop reports it: a diverged run's steps and time are its first unbounded state's,
    /// which no observer sees; a run out of steps is diverged.
    Outcome finish() {
        const bool unbounded = t_unbounded_ >= 0.0;
        out_.steps = stats_.accepted + (unbounded ? 1 : 0);
        out_.t_end_s = unbounded ? t_unbounded_ : t_;
        if (!ended_ && out_.status != Status::diverged) {
            out_.status = Status::diverged;
            out_.out_of_steps = true;
        }
        shown_ = s_;
        observer_.finish(stats_.accepted, t_, shown_);
        return out_;
    }

private:
    bool closed() const { return std::isfinite(horizon_.t_end_s); }

    /// An accepted step to `next` (f_next its derivative, if the stepper is first-same-as-last): counted,
    /// the event located inside it if it crossed, observed, and the next step chosen. False when it ended
    /// the run.
    [[gnu::always_inline]] bool accept(const St& next, const St& f_next, double step, double e2, bool last) {
        ++stats_.accepted;
        stats_.dt_min_s = std::min(stats_.dt_min_s, step);
        stats_.dt_max_s = std::max(stats_.dt_max_s, step);
        stats_.dt_sum_s += step;
        if (event_.crossed(s_, next)) [[unlikely]] {
            const St start = s_;
            shown_ = next;
            double t_event = 0.0;
            s_ = event_.locate(scene_, start, shown_, t_, step, t_event);
            out_.rhs_evals += Event::evaluations;
            out_.status = Status::landed;
            t_ = t_event;
            ended_ = true;
            f_known_ = false; // the event's state, not the step's end
        } else {
            s_ = next;
            t_ = last ? horizon_.t_end_s : t_ + step;
            ended_ = last;
            f_ = f_next;
            f_known_ = stepper_.fsal;
        }
        shown_ = s_;
        observer_(stats_.accepted, t_, shown_);
        h_ = std::min(step * gains_.factor(e2, memory_, after_rejection_), plan_.dt_max_s);
        memory_ = gains_.memory_of(e2);
        after_rejection_ = false;
        return !ended_ && stats_.accepted < horizon_.max_steps;
    }

    const S& scene_;
    const Stepper stepper_; ///< a copy: a PairStepper's Shaped is a reference to its coefficients
    int stages_;
    const AdaptivePlan& plan_;
    const Horizon& horizon_;
    const Event& event_;
    Observer& observer_;
    AdaptiveStats& stats_;
    Controller::Gains gains_;
    St s_;
    St f_; ///< f(s_), when f_known_: kept across a rejected step, and a first-same-as-last pair's last stage
    bool f_known_ = false;
    St shown_; ///< what the observer is handed: a copy, as in the fixed-step loop
    Outcome out_;
    double t_ = 0.0;
    double h_ = 0.0;
    double memory_ = 0.0; ///< Gains::memory_of the last accepted step (safety before any)
    bool after_rejection_ = false;
    bool ended_ = false;
    double t_unbounded_ = -1.0; ///< the time of the first unbounded state, when there is one
};

namespace detail {
template <Scene S, class Stepper, class Event, class Observer>
[[gnu::noinline]] ODESIM_FLATTEN Outcome adaptive_loop(const S& scene, const Stepper& stepper, int stages,
                                                       const AdaptivePlan& plan, const Horizon& horizon,
                                                       const Event& event, Observer& observer,
                                                       AdaptiveStats& stats) {
    AdaptiveRun<S, Stepper, Event, Observer> run(scene, stepper, stages, plan, horizon, event, observer,
                                                 stats);
    if (horizon.max_steps > 0) {
        while (run.attempt()) {
        }
    }
    return run.finish();
}
} // namespace detail

/// The adaptive time loop: steps of the pair's `stepper` (step(scene, h, y, f0, err, f1): y advanced by
/// the stepped weights from f0 = f(y), err its embedded estimate, f1 = f(y_new) if the stepper is fsal),
/// each accepted when its error norm is at most 1, the next
/// step from the controller. The observer sees every accepted state at its time (t the sum of the
/// accepted steps; a closed horizon's last step shortened to end on t_end), the event is located inside
/// the accepted step that crosses, as in the fixed-step loop; a state out of bounds diverges the run.
/// A stepper with shapes (PairStepper::with_shape) is given its shape here, once, and the loop is that
/// shape's.
template <Scene S, class Stepper, class Event, class Observer>
Outcome integrate_adaptive(const S& scene, const Stepper& stepper, int stages, const AdaptivePlan& plan,
                           const Horizon& horizon, const Event& event, Observer& observer,
                           AdaptiveStats& stats) {
    if constexpr (requires { stepper.with_shape([](const auto&) {}); }) {
        return stepper.with_shape([&](const auto& shaped) {
            return detail::adaptive_loop(scene, shaped, stages, plan, horizon, event, observer, stats);
        });
    } else {
        return detail::adaptive_loop(scene, stepper, stages, plan, horizon, event, observer, stats);
    }
}

} // namespace odesim
