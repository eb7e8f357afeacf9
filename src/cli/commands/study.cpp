// What the studies share: their options, flags, bounds and the table they write.
#include "cli/commands/study.hpp"

#include "cli/base/tableau_methods.hpp"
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
            if (flags.tolerances) {
                add_tolerances(app, opt.tol.tolerances, opt.tol.atol, opt.tol.controller,
                               opt.tol.control_given);
            }
        },
        flags.grid);
}

StudyMethods study_methods(const StudyOptions& opt) {
    const ToleranceOptions& tol = opt.tol;
    if (tol.control_given && tol.tolerances.empty()) {
        throw UsageError(
            "--atol, --controller: they set the step-size control; allowed: with --rtol or --tol-range");
    }
    if (opt.compensated && !tol.tolerances.empty()) {
        throw UsageError(
            "--compensated: the adaptive steps of --rtol and --tol-range are summed plainly; "
            "allowed: --compensated at fixed steps (--dt, --dt-range), or tolerances without it");
    }
    StudyMethods r{opt.methods, !opt.steps.empty() || tol.tolerances.empty()};
    bool all = r.methods.size() == all_methods().size();
    for (std::size_t i = 0; all && i < r.methods.size(); ++i) {
        all = info(r.methods[i]).name == info(all_methods()[i]).name;
    }
    if (all && !tol.tolerances.empty()) {
        for (TableauRk& t : library_tableaus()) {
            if (is_explicit_pair(t)) {
                r.methods.emplace_back(std::move(t));
            }
        }
    }
    if (!tol.tolerances.empty() && std::none_of(r.methods.begin(), r.methods.end(), is_adaptive_pair)) {
        throw UsageError(
            "--rtol: none of the methods is an explicit or diagonally implicit embedded pair, "
            "which it steps; allowed: --methods with a pair (odesim methods: an embedded_order), "
            "or no --rtol");
    }
    for (const AnyMethod& m : r.methods) {
        if (!r.fixed && !all && !is_adaptive_pair(m)) {
            throw UsageError(
                fmt::format("--methods: '{}' is not an explicit or diagonally implicit embedded pair, which "
                            "--rtol steps, and no --dt was given for its fixed steps; allowed: the pairs, or "
                            "--dt besides",
                            info(m).name));
        }
    }
    if (!r.fixed) { // `all` with tolerances only: the pairs alone
        std::erase_if(r.methods, [](const AnyMethod& m) { return !is_adaptive_pair(m); });
    }
    return r;
}

AdaptivePlan study_plan(const StudyOptions& opt, const AnyMethod& pair, double rtol) {
    RunOptions adaptive;
    adaptive.method = pair;
    adaptive.rtol = rtol;
    adaptive.atol = opt.tol.atol;
    adaptive.controller = opt.tol.controller;
    return adaptive_plan(adaptive);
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

void copy_field(Summary& to, const Summary& from, SummaryKey key) {
    const SummaryValue* v = from.find(key.text);
    to.add(key, v != nullptr ? *v : SummaryValue{});
}

} // namespace odesim::cli
