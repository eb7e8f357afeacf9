// Flags every scene's run subcommand shares (method, step, output, summary), and how a run that diverged
// ends.
#pragma once

#include "analysis/verdict.hpp"
#include "cli/base/errors.hpp"
#include "cli/flags/flags.hpp"
#include "core/adaptive.hpp"
#include "core/integrate.hpp"
#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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
    // Step-size control (an embedded pair): on when --rtol is given.
    std::optional<double> rtol;
    double atol = default_atol;
    std::string controller = "pi";
    double dt_min_s = 0.0;
    std::optional<double> dt_max_s;
    bool dt_given = false; ///< --dt given: with --rtol, the first step (else the starting-step algorithm's)
    std::optional<double> output_dt_s; ///< --output-dt T: with --rtol, rows at t = n·T (s)
};

/// Adds --method, --dt, -o, --exact, --every, --summary, --quiet, --no-timing, --compensated, --max-steps,
/// --warn-above and the step-size control's --rtol, --atol, --controller, --dt-min, --dt-max, --output-dt to
/// a scene subcommand, with their validators.
void add_run_options(CLI::App& app, RunOptions& opt);

/// Refuses --output-dt without --rtol (a fixed-step run's rows are at its steps), and one that would write
/// more rows than --max-steps over the run's span_s.
void check_output_dt(const RunOptions& opt, double span_s);

/// A diverged run's line on stderr and exit_diverged; exit_ok for any other run (`stats` of an adaptive
/// run: whether its step fell below --dt-min).
int report_divergence(const Outcome& outcome, std::int64_t max_steps, const AdaptiveStats& stats = {},
                      double dt_min_s = 0.0);

/// --compensated, a run's or a study's.
void add_compensated(CLI::App& app, bool& compensated);

/// The methods run from their tableaus with compensated summation (`compensated` in the registry), or
/// --compensated refused naming those without a tableau (the partitioned methods) and `flag`, where they
/// were given.
std::vector<AnyMethod> compensated_methods(const std::vector<AnyMethod>& methods, std::string_view flag);

/// Whether `m` is an explicit embedded pair, which --rtol can step.
bool is_explicit_pair(const AnyMethod& m);

/// Whether `m` is an embedded pair --rtol can step: explicit, or diagonally implicit (on an affine scene).
bool is_adaptive_pair(const AnyMethod& m);

/// The method --rtol steps with: an explicit or diagonally implicit pair, or refused naming those there are.
const TableauRk& adaptive_pair(const AnyMethod& method);

/// How --rtol, --atol, --controller, --dt (the first step, when given), --dt-min and --dt-max step.
AdaptivePlan adaptive_plan(const RunOptions& opt);

/// rtol, atol, controller, accepted_steps, rejected_steps, dt_min_s, dt_mean_s, dt_max_s.
void add_adaptive_fields(Summary& s, const RunOptions& opt, const AdaptiveStats& stats);

} // namespace odesim::cli
