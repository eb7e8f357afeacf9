// Flags every scene's run subcommand shares: method, step, output, summary.
#pragma once

#include "analysis/verdict.hpp"
#include "cli/base/errors.hpp"
#include "cli/flags/flags.hpp"
#include "methods/registry.hpp"

#include <cstdint>
#include <string>

namespace odesim::cli {

struct RunOptions {
    AnyMethod method = Rk4{};
    double dt_s = 0.01;
    std::string output_path = "-";
    bool exact = false;
    std::int64_t every = 1;
    std::string summary_path; ///< empty: no summary file
    bool quiet = false;
    bool no_timing = false;   ///< --no-timing: ns_per_step left empty, nothing timed
    bool compensated = false; ///< --compensated: the method from its tableau, increments Kahan-summed
    std::int64_t max_steps = 1'000'000'000;
    double warn_above_pct = default_warn_above_pct; ///< --warn-above: the verdict's threshold
};

/// Adds --method, --dt, -o, --exact, --every, --summary, --quiet, --no-timing, --compensated, --max-steps and
/// --warn-above
/// to a scene subcommand, with their validators.
void add_run_options(CLI::App& app, RunOptions& opt);

} // namespace odesim::cli
