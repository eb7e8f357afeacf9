// `odesim cannon|spring`: one run of a scene — its trajectory CSV, then its summary. The subcommand of
// every scene of the scene list; the run loops themselves are compiled in the scene's setup file.
#pragma once

#include "cli/base/command.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/run_options.hpp"
#include "cli/scenes/scene_setup.hpp"
#include "cli/scenes/stability_limits.hpp"
#include "io/output_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

namespace odesim::cli {

/// How long a run's ns_per_step is measured for, at least (s): short, so that a default run takes a few
/// milliseconds from start to exit (`odesim timing` measures longer).
inline constexpr double summary_timing_s = 0.001;

template <SceneSetup Setup>
struct RunCommandOptions {
    typename Setup::Flags scene;
    RunOptions run;
};

/// What the theory says of the run's step, dt_s (an adaptive run's mean step), added to its summary (a scene
/// that is not affine has none: its keys are empty); an adaptive run's, its mean step against the stable
/// limit and whether stability limited it (AdaptiveSteps). Returns the verdict's warning, with the
/// theory's reasons, or "".
template <SceneSetup Setup>
std::string add_theory(const Setup& setup, const RunOptions& opt, double dt_s, Measured& m) {
    std::string stable_steps;
    if constexpr (AffineScene<typename Setup::SceneType>) {
        const StepStability st = step_stability(setup, opt.method, dt_s);
        m.summary.add("amplification_per_step", st.amplification_per_step);
        m.summary.add("stable_dt_max_s",
                      only_if(st.theory.kind != StabilityKind::unconditional,
                              st.theory.kind == StabilityKind::finite ? st.theory.dt_max_s : 0.0));
        stable_steps = stable_steps_text(st.theory);
    } else {
        m.summary.add("amplification_per_step", std::optional<double>{});
        m.summary.add("stable_dt_max_s", std::optional<double>{});
    }
    if (opt.rtol) {
        const bool limit = m.adaptive && std::isfinite(m.adaptive->stable_dt_max_s) &&
                           m.adaptive->stable_dt_max_s > 0.0 && m.adaptive->dt_mean_s > 0.0;
        m.summary.add("dt_mean_of_stable_pct",
                      only_if(limit, limit ? m.adaptive->dt_mean_of_stable_pct() : 0.0));
        m.summary.add("stability_limited",
                      only_if(m.adaptive.has_value(), m.adaptive && m.adaptive->stability_limited()));
    }
    return verdict_warning(info(opt.method), dt_s, m, stable_steps, setup.motion_scale_m(),
                           Setup::motion_scale_text, opt.warn_above_pct);
}

/// The run's method: the one given, or with --compensated the same from its tableau with compensated
/// summation; refused for a method without a tableau, and with --rtol, whose steps are summed plainly.
inline AnyMethod run_method(const RunOptions& opt) {
    if (!opt.compensated) {
        return opt.method;
    }
    if (opt.rtol) {
        throw UsageError("--compensated: the adaptive steps of --rtol are summed plainly; allowed: "
                         "--compensated at fixed steps (--dt), or --rtol without it");
    }
    return compensated_methods({opt.method}, "--method").front();
}

/// Integrates the setup's scene as `opt` says and writes the trajectory; then, unless the summary would
/// be shown nowhere, times the integration alone and writes the summary. Returns the exit code.
template <SceneSetup Setup>
int run_scene(const Setup& setup, const RunOptions& given) {
    using S = typename Setup::SceneType;
    RunOptions opt = given;
    opt.method = run_method(given);
    check_method<Setup>(opt.method);
    if (!opt.rtol || opt.dt_given) {
        check_steps(setup, {opt.dt_s}, opt.max_steps);
    }
    if (opt.summary_path == "-" && opt.output_path == "-") {
        throw UsageError("--summary: '-' is stdout, where the trajectory goes too; allowed: - with -o FILE "
                         "(or a PATH.json|PATH.csv)");
    }
    check_output_dt(opt, setup.span_s());
    OutputFile out(opt.output_path);
    Comparison<S> comparison(setup.scene);
    Comparison<S> row_comparison(setup.scene); // --output-dt's rows: the closed form at their own times
    TrajectoryCsv<S, Comparison<S>> csv(out, opt.every,
                                        !opt.exact        ? nullptr
                                        : opt.output_dt_s ? &row_comparison
                                                          : &comparison);
    ComparedRows<S> compared_rows{row_comparison, csv};
    std::optional<TimedRows<S>> timed;
    Progress progress(setup.span_s(), Progress::stderr_if_terminal());
    const bool wanted = !opt.quiet || !opt.summary_path.empty();
    RunOutput<S> output{&csv, &progress}; // compared always: -q does not silence the verdict
    if (opt.output_dt_s) {
        timed.emplace(setup.scene, *opt.output_dt_s, compared_rows);
        output.csv = nullptr; // the rows are the timed ones
        output.timed = &*timed;
    }
    const double timing_s = wanted && !opt.no_timing ? summary_timing_s : 0.0;
    AdaptiveStats stats;
    Measured m = opt.rtol
                     ? measure_adaptive(setup, adaptive_pair(opt.method), adaptive_plan(opt), opt.max_steps,
                                        comparison, output, timing_s, opt.warn_above_pct, stats)
                     : measure(setup, opt.method, opt.dt_s, opt.max_steps, comparison, output, timing_s,
                               opt.warn_above_pct, wanted ? Predict::yes : Predict::no);
    if (opt.rtol) {
        add_adaptive_fields(m.summary, opt, stats);
    }
    const std::string warning = add_theory(setup, opt, opt.rtol ? stats.dt_mean_s() : opt.dt_s, m);
    add_parameter_columns(m.summary, setup); // what ran, as a sweep's rows say it

    std::optional<OutputFile> summary_file;
    if (!opt.quiet) {
        fmt::print(stderr, "{} · {} · {}\n{}", Setup::name, info(opt.method).name,
                   opt.rtol ? fmt::format("rtol {}", *opt.rtol) : fmt::format("dt {} s", opt.dt_s),
                   to_text(m.summary));
    }
    if (!opt.summary_path.empty()) {
        summary_file.emplace(opt.summary_path);
        const std::string text = format_for_path(m.summary, opt.summary_path);
        summary_file->write(text.data(), text.size());
    }
    // Both files appear only once everything has been written.
    out.commit();
    if (summary_file) {
        summary_file->commit();
    }
    if (!warning.empty()) {
        fmt::print(stderr, "{}\n", warning); // --quiet silences the summary, not the verdict
    }
    return report_divergence(m.outcome, opt.max_steps, stats, opt.dt_min_s);
}

/// The scene's flags, then the run's.
template <SceneSetup Setup>
Runner setup_run(CLI::App& app) {
    auto opt = std::make_shared<RunCommandOptions<Setup>>();
    add_scene_flags<Setup>(app, opt->scene);
    add_run_options(app, opt->run);
    return {[] { return Setup::name; },
            [opt, &app](const RunBounds& bounds) {
                opt->run.max_steps = std::min(opt->run.max_steps, bounds.max_steps);
                const std::vector<std::string> given = given_in_order(app);
                opt->run.dt_given = std::find(given.begin(), given.end(), "--dt") != given.end();
                return run_scene(Setup(opt->scene), opt->run);
            }};
}

} // namespace odesim::cli
