// Flags every scene's run subcommand shares.
#include "cli/run_options.hpp"

#include "cli/validators.hpp"

namespace odesim::cli {

void add_method_option(CLI::App& app, AnyMethod& method, const std::string& help) {
    app.add_option("--method", CLI::callback_t{}, help)
        ->type_name("TEXT")
        ->check(method_name(method))
        ->default_str(std::string(info(method).name));
}

void add_run_options(CLI::App& app, RunOptions& opt) {
    add_method_option(app, opt.method, "integration method (odesim methods lists them)");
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
