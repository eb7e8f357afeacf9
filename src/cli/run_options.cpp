// Flags every scene subcommand shares.
#include "cli/run_options.hpp"

#include "cli/validators.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

void check_step_count(double span_s, const std::string& what, double dt_s, std::int64_t max_steps) {
    const double steps = std::ceil(span_s / dt_s);
    if (steps > static_cast<double>(max_steps)) {
        throw UsageError(
            fmt::format("--dt: {} s needs {} steps for {}; allowed: at most --max-steps {} steps "
                        "(a longer step, or a larger --max-steps)",
                        dt_s, steps, what, max_steps));
    }
}

void add_run_options(CLI::App& app, RunOptions& opt) {
    app.add_option("--method", opt.method, "integration method (odesim methods lists them)")
        ->check(method_name())
        ->capture_default_str();
    app.add_option("--dt", opt.dt_s, "time step (s)")->check(number_in(step_s))->capture_default_str();
    app.add_option("-o,--output", opt.output_path, "trajectory CSV path; - is stdout")->capture_default_str();
    app.add_flag("--exact", opt.exact, "append the closed-form positions and the error to each row");
    app.add_option("--every", opt.every, "keep every Nth step (the first and last rows always)")
        ->check(integer_at_least(1))
        ->capture_default_str();
    app.add_option("--summary", opt.summary_path, "write the summary to PATH.json or PATH.csv")
        ->check(summary_path());
    app.add_flag("-q,--quiet", opt.quiet, "no summary on stderr");
    app.add_option("--max-steps", opt.max_steps, "refuse runs longer than this many steps")
        ->check(integer_at_least(1))
        ->capture_default_str();
}

} // namespace odesim::cli
