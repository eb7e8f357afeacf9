// The one time loop: every method and scene is stepped here; output and metrics are observers.
#pragma once

#include "core/method.hpp"
#include "core/observers.hpp"
#include "core/scene.hpp"
#include "core/step_times.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

/// Unrolls the loop that follows twice, or not at all, with either compiler (integrate_with's step loop).
#if defined(__clang__)
#define ODESIM_UNROLL_2 _Pragma("clang loop unroll_count(2)")
#define ODESIM_NO_UNROLL _Pragma("clang loop unroll(disable)")
#elif defined(__GNUC__)
#define ODESIM_UNROLL_2 _Pragma("GCC unroll 2")
#define ODESIM_NO_UNROLL _Pragma("GCC unroll 1")
#else
#define ODESIM_UNROLL_2
#define ODESIM_NO_UNROLL
#endif

namespace odesim {

enum class Status { completed, landed, diverged };

constexpr const char* to_string(Status s) {
    switch (s) {
    case Status::completed:
        return "completed";
    case Status::landed:
        return "landed";
    case Status::diverged:
        return "diverged";
    }
    return "?";
}

/// When a run ends: at t_end_s (the last step shortened to land on it exactly), at an event,
/// or after max_steps. A state with a component at or above divergence_limit (or not finite)
/// ends the run as diverged.
struct Horizon {
    double t_end_s = std::numeric_limits<double>::infinity();
    std::int64_t max_steps = 1'000'000'000;
    double divergence_limit = 1e100;
};

/// The step plan for a horizon: full steps of dt, then at most one shorter final step.
struct StepPlan {
    std::int64_t full_steps;
    double last_step_s; ///< 0 when dt divides t_end (to 1e-9 of a step) or the horizon is open
};

/// n = t_end/dt full steps when that is an integer to 1e-9, else floor(t_end/dt) full steps and a
/// final step of t_end - n·dt. Open horizons take max_steps.
inline StepPlan plan_steps(const Horizon& horizon, double dt_s) {
    if (!std::isfinite(horizon.t_end_s)) {
        return {horizon.max_steps, 0.0};
    }
    const double q = horizon.t_end_s / dt_s;
    const double nearest = std::round(q);
    if (std::abs(q - nearest) <= 1e-9 * std::max(1.0, q)) {
        return {static_cast<std::int64_t>(nearest), 0.0};
    }
    const double full = std::floor(q);
    return {static_cast<std::int64_t>(full), horizon.t_end_s - full * dt_s};
}

/// How a run ended. For a diverged run, steps and t_end_s refer to the first unbounded state,
/// which no observer sees; the observers' last state is the one before it.
struct Outcome {
    Status status = Status::completed;
    std::int64_t steps = 0;     ///< steps taken
    std::int64_t rhs_evals = 0; ///< acceleration evaluations, events included
    double t_end_s = 0.0;       ///< time of the last state: t_end, the event time, or the divergence
    bool out_of_steps = false;  ///< diverged because max_steps passed before the event
};

/// An event that never happens: the run goes to the end of its horizon.
struct NoEvent {
    static constexpr int evaluations = 0;
    template <class St>
    static constexpr bool crossed(const St& /*before*/, const St& /*after*/) {
        return false;
    }
    template <class S, class St>
    static St locate(const S& /*scene*/, const St& /*before*/, const St& after, double /*t0_s*/,
                     double /*h_s*/, double& /*t_event_s*/) {
        return after;
    }
};

/// An observer that can take a stretch of states on the grid, t_n = t0 + n·dt, in the loop's registers:
/// quiet_from(n) gives a value that takes states n, n+1, ... below its `end` (as quiet(n, state), the
/// times implied), and resume(quiet, s) takes the observer on from it, s the last state the loop has (the
/// stretch's last, if it took any). What the observer would do out of line (a row, an anchor of the closed
/// form) lies at or past `end`.
template <class O, class St>
concept QuietObserver = requires(O& o, const St& s) {
    { o.quiet_from(std::int64_t{}).end } -> std::convertible_to<std::int64_t>;
    o.quiet_from(std::int64_t{})(std::int64_t{}, s);
    o.resume(o.quiet_from(std::int64_t{}), s);
};

namespace detail {
/// A state outside the stretches of a QuietObserver, handed on out of line: one copy of the observer's
/// code per observer type, not one inlined into each method's loop beside the stretch's (which doubled the
/// loops' code: the clean Release build of odesim took 10 s more, CI's sanitized one 17 s).
template <class Observer, class St>
[[gnu::noinline]] void observe_out_of_line(Observer& observer, std::int64_t n, double t_s, const St& s) {
    observer(n, t_s, s);
}
} // namespace detail

/// Integrate `scene` from its initial state with method M at fixed step dt_s.
/// The observer sees (n, t_n, state) for n = 0, 1, ... with t_n the double nearest the decimal n·dt_s,
/// from the integer step count (StepTimes; the shortened final step ends on t_end itself and an event
/// reports its own time), then finish() once with the last state.
///
/// The loop is kept out of line (one call per run) so that each instantiation is compiled on its own,
/// with the method's step inlined into it, whatever the size of the function that runs it.
///
/// The loop itself, integrate_with, takes the method as `make_stepper(h)` (the stepper for steps of h) and
/// its evaluations per step: a method type's stepper<M>, or a tableau method's prepare().
///
/// The state and the one before it are never passed by reference to anything that is not inlined:
/// whatever the loop hands on (the observer, the event's location) gets a copy, `shown`. So neither has
/// its address taken, and the compiler keeps both in registers from step to step instead of in memory,
/// stored and reloaded around every out-of-line call. The step count and the divergence limit are locals
/// for the same reason.
///
/// Two passes over one copy of the step: the full steps with `full`, then the shortened last step, if
/// there is one, with `last`. Within a pass the stepper and its step are fixed, so the loop chooses
/// neither at each step (and the step is inlined once, not once for each stepper). For a method of one or
/// two stages (Unroll) a QuietObserver's stretch is unrolled twice: the state's registers then alternate
/// between the two copies of the step instead of being moved back at the end of each, and the loop's count
/// and branch are shared by two steps (the same arithmetic in the same order). A longer step is not
/// unrolled: it lost by it (clang 14, cannon: RK4 8 % and the tableau loop 7 % slower unrolled, where
/// explicit Euler is a third faster; tests/bench/compilers.py measures every method). The one loop of any
/// other observer (a timing run's) is left to the compiler: the same pragmas there gained clang 1 to 3 % on
/// the short steps, and cost g++ 12 2.4 × on RK4 and 2 × on dopri5 (cannon, dt 1e-5).
///
/// t_n is the double nearest the decimal n·dt; the time at the end of step n (0-based) is t_{n+1}, or t_end
/// itself for a closed horizon's last step, computed only where it is used (an observer that ignores it, a
/// timing run's, costs no division). At the end: the time of the last state (the event's, or the end of
/// the last step taken) and of the last state the observer saw (for a diverged run, the one before); a run
/// out of steps is diverged. (This bookkeeping moved to a helper cost the timed loops 1 to 8 % more
/// instructions a step, inlined or not: it stays here.)
template <bool Unroll = false, Scene S, class MakeStepper, class Event, class Observer>
[[gnu::noinline]] Outcome integrate_with(const S& scene, const MakeStepper& make_stepper, int stages,
                                         double dt_s, const Horizon& horizon, const Event& event,
                                         Observer& observer) {
    using St = typename S::StateType;
    // Each state outside a stretch (QuietObserver, above), or every state for another observer.
    auto observe = [&observer](std::int64_t n, double t_s, const St& shown) __attribute__((always_inline)) {
        if constexpr (QuietObserver<Observer, St>) {
            detail::observe_out_of_line(observer, n, t_s, shown);
        } else {
            observer(n, t_s, shown);
        }
    };
    St s = scene.initial_state();
    St shown = s;
    observe(std::int64_t{0}, 0.0, shown);
    Outcome out;
    const StepPlan plan = plan_steps(horizon, dt_s);
    const bool closed = std::isfinite(horizon.t_end_s);
    const double limit = horizon.divergence_limit;
    const std::int64_t total = plan.full_steps + (plan.last_step_s > 0.0 ? 1 : 0);
    const auto full = make_stepper(dt_s);
    const auto last = plan.last_step_s > 0.0 ? make_stepper(plan.last_step_s) : full;
    const StepTimes times(dt_s);
    auto end_of_step = [&](std::int64_t n) {
        return closed && n + 1 == total ? horizon.t_end_s : times(n + 1);
    };
    bool ended = false; // by divergence or the event
    double t_event = 0.0;
    std::int64_t steps = 0;
    for (int pass = 0; pass < 2 && !ended; ++pass) {
        const auto& stepper = pass == 0 ? full : last;
        const double h = pass == 0 ? dt_s : plan.last_step_s;
        const std::int64_t pass_end = pass == 0 ? plan.full_steps : total;
        // One step from state n: false once the run has ended.
        auto step = [&](std::int64_t n) __attribute__((always_inline)) {
            const St before = s;
            stepper.step(scene, s);
            keep_scalar<Unroll>(s);
            ++steps;
            if (!is_bounded(s, limit)) [[unlikely]] {
                out.status = Status::diverged;
                s = before;
                ended = true;
                return false;
            }
            if (event.crossed(before, s)) [[unlikely]] { // the event's state, inside the step
                const St start = before;
                shown = s;
                s = event.locate(scene, start, shown, times(n), h, t_event);
                out.rhs_evals += Event::evaluations;
                out.status = Status::landed;
                ended = true;
                shown = s;
                observe(steps, t_event, shown);
                return false;
            }
            shown = s;
            observe(steps, end_of_step(n), shown);
            return true;
        };
        // A quiet step from state n: the next state, if it is neither unbounded nor past the event, goes to
        // the stretch `quiet` alone; false (and the state kept) if it is, for step(n) to take it again.
        auto quiet_step = [&](auto& quiet) __attribute__((always_inline)) {
            St next = s;
            stepper.step(scene, next);
            keep_scalar<Unroll>(next);
            if (!is_bounded(next, limit) || event.crossed(s, next)) [[unlikely]] {
                return false;
            }
            s = next;
            ++steps;
            quiet(steps, s);
            return true;
        };
        for (std::int64_t n = steps; n < pass_end; ++n) {
            if constexpr (QuietObserver<Observer, St>) {
                // The states n + 1, ... below the stretch's end, and short of the pass's last state (which
                // may be t_end, off the grid): on the grid, seen by the stretch.
                auto quiet = observer.quiet_from(n + 1);
                const std::int64_t end = std::min(quiet.end, pass_end);
                if (n + 1 < end) {
                    if constexpr (Unroll) {
                        ODESIM_UNROLL_2
                        for (; n + 1 < end; ++n) {
                            if (!quiet_step(quiet)) {
                                break;
                            }
                        }
                    } else {
                        ODESIM_NO_UNROLL
                        for (; n + 1 < end; ++n) {
                            if (!quiet_step(quiet)) {
                                break;
                            }
                        }
                    }
                    observer.resume(quiet, s);
                }
            }
            if (!step(n)) {
                break;
            }
        }
    }
    out.steps = steps;
    out.t_end_s = out.status == Status::landed ? t_event : out.steps > 0 ? end_of_step(out.steps - 1) : 0.0;
    const bool unbounded = out.status == Status::diverged; // (a run out of steps is marked below)
    const double t_observed = !unbounded ? out.t_end_s : out.steps > 1 ? end_of_step(out.steps - 2) : 0.0;
    out.rhs_evals += out.steps * stages;
    if (!ended && !closed) {
        out.status = Status::diverged;
        out.out_of_steps = true;
    }
    const std::int64_t n_observed =
        out.status == Status::diverged && !out.out_of_steps ? out.steps - 1 : out.steps;
    shown = s;
    observer.finish(n_observed, t_observed, shown);
    return out;
}

/// The time loop for method M.
template <Method M, Scene S, class Event, class Observer>
requires MethodFor<M, S> Outcome integrate(const S& scene, double dt_s, const Horizon& horizon,
                                           const Event& event, Observer& observer) {
    return integrate_with<(M::stages <= 2)>(
        scene, [&](double h) { return stepper<M>(scene, h); }, M::stages, dt_s, horizon, event, observer);
}

} // namespace odesim
