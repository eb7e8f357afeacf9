// Running one scene for `odesim cannon|spring`: resolve the method once, write the trajectory, summarise.
#pragma once

#include "cli/measure.hpp"
#include "cli/run_options.hpp"
#include "io/output_file.hpp"
#include "io/progress.hpp"
#include "io/trajectory_csv.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <optional>

namespace odesim::cli {

/// How long a run's ns_per_step is measured for, at least (s): short, so that a default run takes a few
/// milliseconds from start to exit (`odesim timing` measures longer).
inline constexpr double summary_timing_s = 0.001;

/// Integrates the setup's scene as `opt` says and writes the trajectory; then, unless the summary would
/// be shown nowhere, times the integration alone and writes the summary. Returns the exit code.
template <class Setup>
int run_scene(const Setup& setup, const RunOptions& opt) {
    using S = typename Setup::SceneType;
    check_steps(setup, {opt.dt_s}, opt.max_steps);
    const AnyMethod method = *method_by_name(opt.method); // validated while parsing
    return std::visit(
        [&]<Method M>(M) {
            OutputFile out(opt.output_path);
            Comparison<S> comparison(setup.scene);
            TrajectoryCsv<S> csv(out, opt.every, opt.exact ? &comparison : nullptr);
            Progress progress(setup.span_s(), Progress::stderr_if_terminal());
            Tee<TrajectoryCsv<S>, Progress> output{csv, progress};
            const bool wanted = !opt.quiet || !opt.summary_path.empty();
            const Measured m = measure<M>(setup, opt.dt_s, opt.max_steps, comparison, output,
                                          wanted ? summary_timing_s : 0.0);

            std::optional<OutputFile> summary_file;
            if (!opt.quiet) {
                fmt::print(stderr, "{} · {} · dt {} s\n{}", Setup::name, M::name, opt.dt_s,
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
            if (m.outcome.status == Status::diverged) {
                if (m.outcome.out_of_steps) {
                    fmt::print(stderr,
                               "odesim: diverged: no ground impact within --max-steps {} steps (t = {} s)\n",
                               opt.max_steps, m.outcome.t_end_s);
                } else {
                    fmt::print(stderr, "odesim: diverged at step {} (t = {} s): the state left every bound\n",
                               m.outcome.steps, m.outcome.t_end_s);
                }
                return exit_diverged;
            }
            return exit_ok;
        },
        method);
}

} // namespace odesim::cli
