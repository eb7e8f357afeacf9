// Measuring one run: integrate with the closed-form comparison (and the run's own output), optionally time
// the integration alone, and summarise. Shared by `odesim cannon|spring`, the sweep and the order study;
// compiled once per scene, in its setup file (cli/measure_loops.hpp has the definition).
#pragma once

#include "analysis/comparison.hpp"
#include "analysis/prediction.hpp"
#include "analysis/verdict.hpp"
#include "core/adaptive.hpp"
#include "core/integrate.hpp"
#include "core/observers.hpp"
#include "core/rows_at_times.hpp"
#include "io/progress.hpp"
#include "io/summary.hpp"
#include "io/trajectory_csv.hpp"
#include "methods/registry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace odesim::cli {

/// The trajectory rows of --output-dt: each row's own comparison (the closed form at its time, for --exact's
/// columns), then the CSV.
template <Scene S>
struct ComparedRows {
    Comparison<S>& exact;
    TrajectoryCsv<S, Comparison<S>>& csv;
    void operator()(std::int64_t n, double t_s, const typename S::StateType& s) {
        exact(n, t_s, s);
        csv(n, t_s, s);
    }
    void finish(std::int64_t n, double t_s, const typename S::StateType& s) {
        exact(n, t_s, s);
        csv.finish(n, t_s, s);
    }
};

/// An adaptive run's rows at t = n·T (--output-dt), interpolated between its accepted states.
template <Scene S>
using TimedRows = RowsAtTimes<S, ComparedRows<S>>;

/// What a run writes as it goes, besides the comparison: a trajectory CSV (at every kept step, or with
/// `timed` at fixed times instead) and a progress line, each optional (a sweep's runs write neither).
template <Scene S>
struct RunOutput {
    TrajectoryCsv<S, Comparison<S>>* csv = nullptr;
    Progress* progress = nullptr;
    TimedRows<S>* timed = nullptr;

    void operator()(std::int64_t n, double t_s, const typename S::StateType& s) {
        if (csv != nullptr) {
            (*csv)(n, t_s, s);
        }
        if (timed != nullptr) {
            (*timed)(n, t_s, s);
        }
        if (progress != nullptr) {
            (*progress)(n, t_s, s);
        }
    }
    /// The first state from n on at which this output does anything (rows at fixed times: n itself).
    std::int64_t quiet_until(std::int64_t n) const {
        std::int64_t until = std::numeric_limits<std::int64_t>::max();
        if (csv != nullptr) {
            until = std::min(until, csv->next_row());
        }
        if (timed != nullptr) {
            until = n;
        }
        if (progress != nullptr) {
            until = std::min(until, progress->next_check(n));
        }
        return until;
    }
    void finish(std::int64_t n, double t_s, const typename S::StateType& s) {
        if (csv != nullptr) {
            csv->finish(n, t_s, s);
        }
        if (timed != nullptr) {
            timed->finish(n, t_s, s);
        }
        if (progress != nullptr) {
            progress->finish(n, t_s, s);
        }
    }
};

/// A run's timing reruns at most its first timing_steps_max steps: a fixed-step loop costs the same at every
/// step, so its first 65,536 time it as well as the whole would, and the summary of a run of millions of
/// steps costs a few milliseconds instead of a second run.
inline constexpr std::int64_t timing_steps_max = std::int64_t{1} << 16;

/// The horizon of a run's timing: its first timing_steps_max steps when it took more.
inline Horizon timing_horizon(Horizon horizon, std::int64_t steps, double dt_s) {
    if (steps > timing_steps_max) {
        horizon.max_steps = timing_steps_max;
        if (std::isfinite(horizon.t_end_s)) {
            horizon.t_end_s = static_cast<double>(timing_steps_max) * dt_s;
        }
    }
    return horizon;
}

struct Measured {
    Outcome outcome;
    Summary summary;
    StepModes modes; ///< the theory of the run's step on the scene's modes
    Verdict verdict; ///< the run judged against the closed form
    /// The run's errors predicted by the linear theory (analysis/prediction.hpp), when the method has a map.
    std::optional<Prediction> prediction;
    /// An adaptive run's steps beside its pair's stable limit (on an affine scene).
    std::optional<AdaptiveSteps> adaptive;
};

/// Whether a run's errors are predicted (Measured::prediction): only where its summary is read, since the
/// prediction steps the method's map once more over the whole run.
enum class Predict { no, yes };

/// Runs `method` on the setup's scene at dt_s. `comparison` (of the setup's scene) observes the run, then
/// `output` (which may read the comparison's exact state). With timing_s > 0, the integration alone is then
/// timed for at least that long (median ns per step); a diverged run is not timed. The run is judged against
/// the closed form, flagged when its error exceeds warn_above_pct percent of the motion's scale; its errors
/// are predicted if asked. The summary holds the common keys in their documented order, the verdict's, then
/// the setup's scene fields.
template <class Setup>
Measured measure(const Setup& setup, const AnyMethod& method, double dt_s, std::int64_t max_steps,
                 Comparison<typename Setup::SceneType>& comparison,
                 RunOutput<typename Setup::SceneType>& output, double timing_s, double warn_above_pct,
                 Predict predict);

/// The adaptive run of an explicit or diagonally implicit pair (core/adaptive.hpp), measured and judged as
/// measure()'s (dt_s empty; its modes those of its mean step, its steps against the pair's stable limit in
/// `adaptive`), `stats` how it stepped; ns_per_step per accepted step.
template <class Setup>
Measured measure_adaptive(const Setup& setup, const TableauRk& pair, const AdaptivePlan& plan,
                          std::int64_t max_steps, Comparison<typename Setup::SceneType>& comparison,
                          RunOutput<typename Setup::SceneType>& output, double timing_s,
                          double warn_above_pct, AdaptiveStats& stats);

/// The errors the linear theory predicts for `method`'s run at dt_s over `horizon` (predict_run), from
/// its tableau or its one-step matrix; nothing for a method with neither.
template <class Setup>
std::optional<Prediction> predicted_errors(const Setup& setup, const AnyMethod& method, double dt_s,
                                           const Horizon& horizon);

/// StepModes of `method` at dt_s on the setup's scene.
template <class Setup>
StepModes step_modes(const Setup& setup, const AnyMethod& method, double dt_s);

/// The loop a run's ns_per_step times: `method` on the setup's scene at dt_s over `horizon`, with the scene's
/// event, keeping only the final state (in `last`). Compiled once per scene, beside measure(), which times
/// it; the benchmark (tests/bench) times this same machine code rather than a copy compiled elsewhere.
template <class Setup>
Outcome timed_loop(const Setup& setup, const AnyMethod& method, double dt_s, const Horizon& horizon,
                   FinalState<typename Setup::SceneType::StateType>& last);

/// The timing study's loop: as timed_loop, without the scene's event (a flight goes through the ground).
/// Compiled once per scene beside it (the spring's, whose event is none, is the same code).
template <class Setup>
Outcome eventless_loop(const Setup& setup, const AnyMethod& method, double dt_s, const Horizon& horizon,
                       FinalState<typename Setup::SceneType::StateType>& last);

} // namespace odesim::cli
