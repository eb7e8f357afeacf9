// Flags every scene's run subcommand shares.
#include "cli/scenes/run_options.hpp"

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
    add_switch(app, "--compensated", opt.compensated,
               "run the method from its Butcher tableau, each step's increment added with Kahan's "
               "compensated summation (not symplectic-euler or verlet)");
    add_whole(app, "--max-steps", opt.max_steps, "refuse runs longer than this many steps", 1);
    add_warn_above(app, opt.warn_above_pct);
}

} // namespace odesim::cli
