// Running one scene: resolve the method once, integrate with the observers, time it, summarise.
#pragma once

#include "analysis/comparison.hpp"
#include "analysis/timing.hpp"
#include "cli/run_options.hpp"
#include "core/integrate.hpp"
#include "io/output_file.hpp"
#include "io/summary.hpp"
#include "io/trajectory_csv.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

namespace odesim::cli {

/// What a run produced, for the scene's own summary fields.
template <Scene S>
struct RunResult {
    Outcome outcome;
    const Comparison<S>& comparison;
};

/// Integrates `scene` as `opt` says and writes the trajectory, then (unless it would be shown nowhere)
/// times the integration alone and writes the summary: the common keys, with the scene's definition of
/// the mean relative error (mean_rel_error_pct(const RunResult<S>&), in percent), then the keys
/// scene_fields(Summary&, const RunResult<S>&) adds.
template <Scene S, class Event, class MeanRelErrorPct, class SceneFields>
int run_scene(std::string_view scene_name, const S& scene, const Horizon& horizon, const Event& event,
              const RunOptions& opt, MeanRelErrorPct&& mean_rel_error_pct, SceneFields&& scene_fields) {
    const AnyMethod method = *method_by_name(opt.method); // validated while parsing
    return std::visit(
        [&]<Method M>(M) {
            OutputFile out(opt.output_path);
            Comparison<S> comparison(scene);
            TrajectoryCsv<S> csv(out, opt.every, opt.exact ? &comparison : nullptr);
            Tee<Comparison<S>, TrajectoryCsv<S>> observers{comparison, csv};
            const Outcome outcome = integrate<M>(scene, opt.dt_s, horizon, event, observers);

            std::optional<OutputFile> summary_file;
            const bool wanted = !opt.quiet || !opt.summary_path.empty();
            if (wanted) {
                double ns_per_step = 0.0;
                if (outcome.status != Status::diverged) {
                    ns_per_step = median_ns_per_step([&] {
                        NullObserver none;
                        return integrate<M>(scene, opt.dt_s, horizon, event, none).steps;
                    });
                }
                Summary summary;
                summary.add("scene", std::string(scene_name));
                summary.add("method", std::string(M::name));
                summary.add("dt_s", opt.dt_s);
                summary.add("steps", outcome.steps);
                summary.add("rhs_evals", outcome.rhs_evals);
                summary.add("status", to_string(outcome.status));
                summary.add("t_end_s", outcome.t_end_s);
                const RunResult<S> result{outcome, comparison};
                const bool compared = comparison.count() > 0;
                auto add_error = [&](const char* key, double value) {
                    compared ? summary.add(key, value) : summary.add(key, SummaryValue{});
                };
                add_error("mean_rel_error_pct", mean_rel_error_pct(result));
                add_error("max_abs_error_m", comparison.max_error_m());
                add_error("rms_error_m", comparison.rms_error_m());
                add_error("final_error_m", comparison.error_m());
                outcome.status == Status::diverged ? summary.add("ns_per_step", SummaryValue{})
                                                   : summary.add("ns_per_step", ns_per_step);
                scene_fields(summary, result);
                if (!opt.quiet) {
                    fmt::print(stderr, "{} · {} · dt {} s\n{}", scene_name, M::name, opt.dt_s,
                               to_text(summary));
                }
                if (!opt.summary_path.empty()) {
                    summary_file.emplace(opt.summary_path);
                    const std::string text = format_for_path(summary, opt.summary_path);
                    summary_file->write(text.data(), text.size());
                }
            }
            // Both files appear only once everything has been written.
            out.commit();
            if (summary_file) {
                summary_file->commit();
            }
            if (outcome.status == Status::diverged) {
                if (outcome.out_of_steps) {
                    fmt::print(stderr,
                               "odesim: diverged: no ground impact within --max-steps {} steps (t = {} s)\n",
                               opt.max_steps, outcome.t_end_s);
                } else {
                    fmt::print(stderr, "odesim: diverged at step {} (t = {} s): the state left every bound\n",
                               outcome.steps, outcome.t_end_s);
                }
                return exit_diverged;
            }
            return exit_ok;
        },
        method);
}

} // namespace odesim::cli
