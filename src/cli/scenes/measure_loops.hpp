// The definitions of measure() and stability_limits(): the run loops of every method on one scene. Included
// only by the scene's setup file, which instantiates it once for its scene, so that these loops are compiled
// in one place.
#pragma once

#include "analysis/timing.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/stability_limits.hpp"
#include "core/adaptive.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace odesim::cli {

/// The observers of a measured run, inlined into each method's loop: a call per step would make the loop
/// store and reload its state and constants around it (every SSE register is the caller's to save), which
/// cost a run more than the comparison itself. What is long and rare stays out of line: the closed form at
/// an anchor (ExactPath::anchor) and the CSV's row (TrajectoryCsv::row). Cannon, dt 10⁻⁷, wall time per
/// step over ns_per_step: explicit Euler +14.6 ns out of line, +9.9 inlined; RK4 +6.0 and +5.3; 66 kB more
/// code.
template <Scene S>
struct Observed {
    Comparison<S>& comparison; // first: the CSV's exact columns read it
    RunOutput<S>& output;
    [[gnu::always_inline]] void operator()(std::int64_t n, double t_s, const typename S::StateType& s) {
        comparison(n, t_s, s); // always: every run's verdict reads it
        output(n, t_s, s);
    }
    [[gnu::noinline]] void finish(std::int64_t n, double t_s, const typename S::StateType& s) {
        comparison.finish(n, t_s, s);
        output.finish(n, t_s, s);
    }

    /// A quiet stretch from state n (core/integrate.hpp's QuietObserver): up to the path's next anchor and
    /// short of the output's next row or progress check, the comparison alone, in the loop's registers.
    struct Quiet {
        typename Comparison<S>::Stretch comparison;
        std::int64_t end;
        [[gnu::always_inline]] void operator()(std::int64_t n, const typename S::StateType& s) {
            comparison(n, s);
        }
    };
    Quiet quiet_from(std::int64_t n) const {
        const typename Comparison<S>::Stretch stretch = comparison.stretch_from(n);
        return {stretch, std::min(stretch.end(), output.quiet_until(n))};
    }
    void resume(const Quiet& quiet, const typename S::StateType& last) {
        comparison.resume(quiet.comparison, last);
    }
};

template <class Setup>
Outcome timed_loop(const Setup& setup, const AnyMethod& method, double dt_s, const Horizon& horizon,
                   FinalState<typename Setup::SceneType::StateType>& last) {
    return integrate(method, setup.scene, dt_s, horizon, setup.event(), last);
}

template <class Setup>
Outcome eventless_loop(const Setup& setup, const AnyMethod& method, double dt_s, const Horizon& horizon,
                       FinalState<typename Setup::SceneType::StateType>& last) {
    return integrate(method, setup.scene, dt_s, horizon, NoEvent{}, last);
}

template <class Setup>
Measured measure(const Setup& setup, const AnyMethod& method, double dt_s, std::int64_t max_steps,
                 Comparison<typename Setup::SceneType>& comparison,
                 RunOutput<typename Setup::SceneType>& output, double timing_s, double warn_above_pct,
                 Predict predict) {
    using S = typename Setup::SceneType;
    const Horizon horizon = setup.horizon(max_steps);
    Observed<S> observers{comparison, output};
    comparison.follow_steps(dt_s);
    Measured m;
    m.outcome = integrate(method, setup.scene, dt_s, horizon, setup.event(), observers);
    const Outcome& out = m.outcome;
    std::optional<double> ns_per_step;
    if (timing_s > 0.0 && out.status != Status::diverged) {
        const Horizon timed = timing_horizon(horizon, out.steps, dt_s);
        ns_per_step = median_ns_per_step(
            [&] {
                FinalState<typename S::StateType> last;
                const std::int64_t steps = timed_loop(setup, method, dt_s, timed, last).steps;
                timing_sink = last.state.x(0);
                return steps;
            },
            timing_s);
    }
    if constexpr (AffineScene<S>) {
        m.modes = step_modes(setup, method, dt_s);
    } else {
        m.modes.known = false; // a scene that is not affine has no linear theory
    }
    if (predict == Predict::yes) {
        m.prediction = predicted_errors(setup, method, dt_s, horizon);
    }
    summarize(setup, method, dt_s, comparison, ns_per_step, warn_above_pct, m);
    return m;
}

/// The summary of a measured run (m.outcome, with m.modes the theory of its step and m.prediction the
/// errors theory predicts, if any): the common keys in their documented order, the verdict's, then the
/// setup's scene fields; dt_s empty for an adaptive run (which has no prediction: the theory is of fixed
/// steps).
template <class Setup>
void summarize(const Setup& setup, const AnyMethod& method, std::optional<double> dt_s,
               const Comparison<typename Setup::SceneType>& comparison, std::optional<double> ns_per_step,
               double warn_above_pct, Measured& m) {
    const Outcome& out = m.outcome;
    Summary& s = m.summary;
    s.add("scene", std::string(Setup::name));
    s.add("method", std::string(info(method).name));
    s.add("dt_s", dt_s);
    s.add("steps", out.steps);
    s.add("rhs_evals", out.rhs_evals);
    s.add("status", to_string(out.status));
    s.add("t_end_s", out.t_end_s);
    const bool compared = comparison.count() > 0;
    s.add("mean_rel_error_pct", only_if(compared, setup.mean_rel_error_pct(comparison)));
    s.add("max_abs_error_m", only_if(compared, comparison.max_error_m()));
    s.add("rms_error_m", only_if(compared, comparison.rms_error_m()));
    s.add("final_error_m", only_if(compared, comparison.error_m()));
    const Prediction none;
    const bool predicted = compared && m.prediction && m.prediction->compared > 0;
    const Prediction& p = predicted ? *m.prediction : none;
    s.add("predicted_max_abs_error_m", only_if(predicted, p.max_abs_error_m));
    s.add("predicted_final_error_m", only_if(predicted, p.final_error_m));
    // The verdict: a run with no state compared (none after the first) is judged on none.
    m.verdict = judge(compared ? setup.verdict_error_m(out, comparison) : 0.0, setup.motion_scale_m(),
                      warn_above_pct, out.steps, m.modes, m.adaptive ? &*m.adaptive : nullptr);
    s.add("motion_scale_m", setup.motion_scale_m());
    s.add("error_of_scale_pct", only_if(compared, m.verdict.error_pct));
    s.add("warning", warning_code(m.verdict));
    s.add("ns_per_step", ns_per_step);
    setup.add_fields(s, out, comparison);
}

/// A pair's adaptive run (core/adaptive.hpp) on the setup's scene, observed as measure()'s, its
/// ns_per_step the time per accepted step; judged with the theory of its mean step. The summary is
/// measure()'s with dt_s empty, and `stats` says how it stepped.
template <class Setup>
Measured measure_adaptive(const Setup& setup, const TableauRk& pair, const AdaptivePlan& plan,
                          std::int64_t max_steps, Comparison<typename Setup::SceneType>& comparison,
                          RunOutput<typename Setup::SceneType>& output, double timing_s,
                          double warn_above_pct, AdaptiveStats& stats) {
    using S = typename Setup::SceneType;
    const Horizon horizon = setup.horizon(max_steps);
    const auto stepper = pair.pair_stepper(setup.scene);
    Observed<S> observers{comparison, output};
    Measured m;
    m.outcome = integrate_adaptive(setup.scene, stepper, pair.stages(), plan, horizon, setup.event(),
                                   observers, stats);
    std::optional<double> ns_per_step;
    if (timing_s > 0.0 && m.outcome.status != Status::diverged) {
        ns_per_step = median_ns_per_step(
            [&] {
                FinalState<typename S::StateType> last;
                AdaptiveStats again;
                const std::int64_t steps = integrate_adaptive(setup.scene, stepper, pair.stages(), plan,
                                                              horizon, setup.event(), last, again)
                                               .steps;
                timing_sink = last.state.x(0);
                return steps;
            },
            timing_s);
    }
    if constexpr (AffineScene<S>) {
        m.modes = step_modes(setup, AnyMethod(pair), stats.dt_mean_s());
        const StabilityTheory limit = step_stability(setup, AnyMethod(pair), stats.dt_mean_s()).theory;
        m.adaptive = AdaptiveSteps{
            stats.dt_mean_s(), stats.accepted > 0 ? stats.dt_max_s : 0.0,
            limit.kind == StabilityKind::finite ? limit.dt_max_s : std::numeric_limits<double>::infinity()};
    } else {
        m.modes.known = false;
    }
    summarize(setup, AnyMethod(pair), std::nullopt, comparison, ns_per_step, warn_above_pct, m);
    return m;
}

template <class Setup>
std::optional<Prediction> predicted_errors(const Setup& setup, const AnyMethod& method, double dt_s,
                                           const Horizon& horizon) {
    using S = typename Setup::SceneType;
    return std::visit(
        [&]<class M>(const M& m) -> std::optional<Prediction> {
            if constexpr (!AffineScene<S>) { // no linear theory
                return std::nullopt;
            } else if constexpr (std::is_same_v<M, TableauRk>) {
                return predict_run(setup.scene, dt_s, horizon, setup.event(),
                                   [&](double h, double omega2, double gamma) {
                                       return tableau_step(m.tableau(), h, omega2, gamma);
                                   });
            } else if constexpr (HasTableau<M> || PartitionedAffine<M>) {
                return predict_run(setup.scene, dt_s, horizon, setup.event(), &method_step<M>);
            } else {
                return std::nullopt;
            }
        },
        method);
}

template <class Setup>
StepModes step_modes(const Setup& setup, const AnyMethod& method, double dt_s) {
    const auto lin = setup.scene.linearisation();
    return std::visit(
        [&]<class M>(const M& m) {
            if constexpr (std::is_same_v<M, TableauRk>) {
                return step_modes_of(eigenvalues(lin), dt_s,
                                     [&](std::complex<double> z) { return m.stability(z); });
            } else {
                return odesim::step_modes<M>(lin, dt_s);
            }
        },
        method);
}

template <class Setup>
StabilityLimits stability_limits(const Setup& setup, const AnyMethod& method, double tau_s,
                                 const StabilityCriterion& criterion) {
    const auto lin = setup.scene.linearisation();
    using S = typename Setup::SceneType;
    return std::visit(
        [&]<class M>(const M& m) {
            if constexpr (std::is_same_v<M, TableauRk>) {
                return StabilityLimits{
                    theory_limit_of(lin, tau_s, [&](std::complex<double> z) { return m.stability(z); }),
                    measured_limit_with(setup.scene, tau_s, criterion,
                                        [&](double h, const Horizon& horizon, BoundedRun<S>& check) {
                                            return integrate(m, setup.scene, h, horizon, NoEvent{}, check);
                                        })};
            } else {
                return StabilityLimits{theory_limit<M>(lin, tau_s),
                                       measured_limit<M>(setup.scene, tau_s, criterion)};
            }
        },
        method);
}

template <class Setup>
StepStability step_stability(const Setup& setup, const AnyMethod& method, double dt_s) {
    const auto lin = setup.scene.linearisation();
    const double tau = characteristic_time_s(lin, setup.span_s() / 10);
    return std::visit(
        [&]<class M>(const M& m) {
            if constexpr (std::is_same_v<M, TableauRk>) {
                const auto r = [&](std::complex<double> z) { return m.stability(z); };
                return StepStability{max_abs_r(eigenvalues(lin), dt_s, r), theory_limit_of(lin, tau, r)};
            } else {
                return StepStability{amplification_radius<M>(lin, dt_s), theory_limit<M>(lin, tau)};
            }
        },
        method);
}

} // namespace odesim::cli
