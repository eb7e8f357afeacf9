// Flags every scene subcommand shares: method, step, output, summary.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <stdexcept>
#include <string>

namespace odesim::cli {

/// Exit codes, as --help and the README list them.
enum ExitCode : int { exit_ok = 0, exit_io = 1, exit_usage = 2, exit_diverged = 3, exit_unreachable = 4 };

/// Invalid input found after parsing (a combination of flags); main maps it to exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct RunOptions {
    std::string method = "rk4";
    double dt_s = 0.01;
    std::string output_path = "-";
    bool exact = false;
    std::int64_t every = 1;
    std::string summary_path; ///< empty: no summary file
    bool quiet = false;
    std::int64_t max_steps = 1'000'000'000;
};

/// Throws UsageError when covering span_s (described as `what`) at step dt_s takes more than max_steps steps.
void check_step_count(double span_s, const std::string& what, double dt_s, std::int64_t max_steps);

/// Adds --method, --dt, -o, --exact, --every, --summary, --quiet and --max-steps to a scene
/// subcommand, with their validators.
void add_run_options(CLI::App& app, RunOptions& opt);

} // namespace odesim::cli
