// `odesim timing cannon|spring`: the seed report's efficiency protocol — the time N steps take, for every
// method and step — with the spread over repeats.
#include "analysis/timing.hpp"
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/measure.hpp"
#include "core/observers.hpp"

#include <algorithm>
#include <limits>
#include <optional>

namespace odesim::cli {

namespace {

/// The seed report's efficiency steps.
const std::vector<double> seed_steps{0.02, 0.05, 0.5};

struct TimingOptions {
    std::int64_t steps = 500;  ///< the seed's protocol: time for 500 steps
    double min_time_ms = 20.0; ///< per (method, dt)
};

/// The row of one (method, dt): `once` runs the integration once and says how it ended. Untimed
/// (--no-timing), it runs once and the timing columns are left empty.
Summary timing_row(std::string_view scene, const MethodInfo& method, double dt,
                   const std::function<Outcome()>& once, double min_time_s, bool timed) {
    Outcome out;
    std::optional<std::int64_t> repeats;
    std::optional<double> min_us, median_us, max_us, ns_per_step;
    if (timed) {
        const RepeatedTiming t = time_repeated(once, min_time_s);
        out = t.last;
        repeats = t.repeats;
        min_us = t.min_us;
        median_us = t.median_us;
        max_us = t.max_us;
        ns_per_step = out.steps > 0 ? t.median_us * 1e3 / static_cast<double>(out.steps) : 0.0;
    } else {
        out = once();
    }
    Summary row;
    row.add("scene", std::string(scene));
    row.add("method", std::string(method.name));
    row.add("dt_s", dt);
    row.add("steps", out.steps);
    row.add("rhs_evals_per_step", std::int64_t{method.stages});
    row.add("repeats", repeats);
    row.add("min_us", min_us);
    row.add("median_us", median_us);
    row.add("max_us", max_us);
    row.add("ns_per_step", ns_per_step);
    row.add("status", out.status == Status::diverged ? "diverged" : "completed");
    return row;
}

template <SceneSetup Setup>
int run_timing(const Setup& setup, const StudyOptions& opt, std::int64_t n_steps, double min_time_s) {
    using S = typename Setup::SceneType;
    const std::vector<double>& steps = opt.steps_or(seed_steps);
    std::vector<Summary> rows;
    for (const AnyMethod& method : opt.methods) {
        for (double dt : steps) {
            // Exactly n_steps steps, through the ground for a flight; only a non-finite state stops it.
            Horizon horizon;
            horizon.t_end_s = static_cast<double>(n_steps) * dt;
            horizon.max_steps = n_steps;
            horizon.divergence_limit = std::numeric_limits<double>::infinity();
            // (The method is picked inside: one dispatch per run of n_steps steps.)
            const std::function<Outcome()> once = [&] {
                FinalState<typename S::StateType> last;
                const Outcome out = eventless_loop(setup, method, dt, horizon, last);
                timing_sink = last.state.x(0);
                return out;
            };
            Summary row = timing_row(Setup::name, info(method), dt, once, min_time_s, !opt.no_timing);
            // The verdict of the scene's own run at this method and step (what odesim cannon|spring would
            // say of it): a timing is worth as much as the accuracy it buys. None for a step longer than
            // that run, or one of more steps than --max-steps.
            std::optional<Verdict> verdict;
            if (dt <= setup.span_s() && setup.span_s() / dt <= static_cast<double>(opt.max_steps)) {
                Comparison<S> comparison(setup.scene);
                RunOutput<S> none;
                verdict = measure(setup, method, dt, opt.max_steps, comparison, none, 0.0, opt.warn_above_pct,
                                  Predict::no)
                              .verdict;
            }
            row.add("error_of_scale_pct", verdict ? std::optional<double>(verdict->error_pct) : std::nullopt);
            row.add("warning", verdict ? warning_code(*verdict) : std::string());
            add_parameter_columns(row, setup); // what ran, as a sweep's rows say it
            rows.push_back(std::move(row));
        }
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_timing(CLI::App& study) {
    auto opt = std::make_shared<StudyOptions>();
    auto timing = std::make_shared<TimingOptions>();
    add_study(study, *opt,
              {.dt_default = fmt::format("{}", fmt::join(seed_steps, ",")), .verdict = true, .timing = true},
              [timing](CLI::App& app) {
                  add_whole(app, "--steps", timing->steps, "steps per timed run", 1, 100'000'000);
                  add_number(app, "--min-time-ms", timing->min_time_ms,
                             "measure each (method, dt) for at least this long",
                             between(0.0, 60'000.0, true));
              });
    return study_runner(opt, [opt, timing](const RunBounds& bounds) {
        timing->min_time_ms = std::min(timing->min_time_ms, bounds.max_min_time_ms);
        if (timing->steps > opt->max_steps) {
            throw UsageError(
                fmt::format("--steps: {}; allowed: at most --max-steps {}", timing->steps, opt->max_steps));
        }
        return with_scene(*opt, "timing", [&](const auto& setup) {
            return run_timing(setup, *opt, timing->steps, timing->min_time_ms * 1e-3);
        });
    });
}

} // namespace odesim::cli
