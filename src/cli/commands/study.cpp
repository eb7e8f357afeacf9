// What the studies share: their options, flags, bounds and the table they write.
#include "cli/commands/study.hpp"

#include "cli/flags/flags.hpp"
#include "cli/scenes/run_options.hpp"
#include "io/output_file.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace odesim::cli {

void add_study(CLI::App& study, StudyOptions& opt, StudyFlags flags,
               const std::function<void(CLI::App&)>& configure) {
    at_most_one_subcommand(study); // which scene: checked by the study, with a message naming it
    opt.scene.add_subcommands(
        study,
        [&](CLI::App& app) {
            if (flags.methods) {
                add_methods(app, opt.methods);
            }
            if (flags.dt) {
                add_steps(app, opt.steps, flags.dt_default);
            }
            add_path(app, "-o,--output", opt.output_path, "CSV path; - is stdout");
            add_whole(app, "--max-steps", opt.max_steps, "refuse runs longer than this many steps", 1);
            if (flags.quiet) {
                add_switch(app, "-q,--quiet", opt.quiet,
                           "no announcement of a grid of more than a million rows, and no progress line");
            }
            if (flags.timing) {
                add_switch(app, "--no-timing", opt.no_timing,
                           "time nothing: the timing columns (ns_per_step, ...) are left empty, so that "
                           "identical runs give identical CSV");
            }
            if (!flags.target) {
                // a study of errors and limits reports no miss: refused with the reason (refuse_target)
                hide_if_declared(app, "--target");
                hide_if_declared(app, "--hit-radius");
            }
            if (flags.verdict) {
                add_warn_above(app, opt.warn_above_pct);
            }
            if (flags.compensated) {
                add_compensated(app, opt.compensated);
            }
            if (configure) {
                configure(app);
            }
        },
        flags.grid);
}

void refuse_target(const char* study) {
    throw UsageError(
        fmt::format("--target: the {} study reports errors, not a miss (a target given here or in "
                    "the scenario file); allowed: odesim cannon --target X,Z, or odesim sweep cannon "
                    "--target X,Z for miss and hit columns",
                    study));
}

void check_points(std::size_t n, const char* flag, const RunBounds& bounds) {
    if (n > bounds.max_points) {
        throw UsageError(fmt::format("{}: {} points; allowed: at most {} in this bounded run", flag, n,
                                     bounds.max_points));
    }
}

void apply_bounds(StudyOptions& opt, const RunBounds& bounds) {
    opt.max_steps = std::min(opt.max_steps, bounds.max_steps);
    check_points(opt.steps.size(), "--dt", bounds);
}

Runner study_runner(std::shared_ptr<StudyOptions> opt, std::function<int(const RunBounds&)> run) {
    return {[opt] { return opt->scene.given(); },
            [opt, run = std::move(run)](const RunBounds& bounds) {
                apply_bounds(*opt, bounds);
                if (opt->compensated) {
                    opt->methods = compensated_methods(opt->methods, "--methods");
                }
                return run(bounds);
            }};
}

void write_table(const std::vector<Summary>& rows, const std::string& output_path) {
    OutputFile out(output_path);
    const std::string text = to_csv_table(rows);
    out.write(text.data(), text.size());
    out.commit();
}

void copy_field(Summary& to, const Summary& from, std::string_view key) {
    const SummaryValue* v = from.find(key);
    to.add(std::string(key), v != nullptr ? *v : SummaryValue{});
}

} // namespace odesim::cli
