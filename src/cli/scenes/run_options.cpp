// Flags every scene's run subcommand shares, and the end of a diverged run.
#include "cli/scenes/run_options.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace odesim::cli {

void add_run_options(CLI::App& app, RunOptions& opt) {
    add_method(app, opt.method, "integration method (odesim methods lists them)");
    add_number(app, "--dt", opt.dt_s, "time step (s)", step_s);
    add_path(app, "-o,--output", opt.output_path, "trajectory CSV path; - is stdout");
    add_switch(app, "--exact", opt.exact, "append the closed-form positions and the error to each row");
    add_whole(app, "--every", opt.every, "keep every Nth step (the first and last rows always)", 1);
    add_summary_path(
        app, "--summary", opt.summary_path,
        "write the summary to PATH.json or PATH.csv, or as JSON to stdout (-) when -o is a file");
    add_switch(app, "-q,--quiet", opt.quiet, "no summary on stderr");
    add_switch(app, "--no-timing", opt.no_timing,
               "measure no ns_per_step (left empty): identical runs give identical summaries");
    add_whole(app, "--max-steps", opt.max_steps, "refuse runs longer than this many steps", 1);
    add_warn_above(app, opt.warn_above_pct);
}

int report_divergence(const Outcome& outcome, std::int64_t max_steps) {
    if (outcome.status != Status::diverged) {
        return exit_ok;
    }
    if (outcome.out_of_steps) {
        fmt::print(stderr, "odesim: diverged: no ground impact within --max-steps {} steps (t = {} s)\n",
                   max_steps, outcome.t_end_s);
    } else {
        fmt::print(stderr, "odesim: diverged at step {} (t = {} s): the state left every bound\n",
                   outcome.steps, outcome.t_end_s);
    }
    return exit_diverged;
}

} // namespace odesim::cli
