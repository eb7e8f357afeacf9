// Flags every scene's run subcommand shares, and the end of a diverged run.
#include "cli/scenes/run_options.hpp"

#include "analysis/tableau.hpp"
#include "cli/base/tableau_methods.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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
    add_compensated(app, opt.compensated);
    add_whole(app, "--max-steps", opt.max_steps, "refuse runs longer than this many steps", 1);
    add_warn_above(app, opt.warn_above_pct);
    add_optional_number(app, "--rtol", opt.rtol,
                        "relative tolerance: step-size control by an embedded pair (odesim methods: those "
                        "with an embedded_order), --dt its first step",
                        between(min_rtol, 1.0));
    add_number(app, "--atol", opt.atol, "absolute tolerance of each component (m, m/s)", between(0.0, 1e6));
    add_choice(app, "--controller", opt.controller, "step-size controller: i, or pi (Hairer's DOPRI5 gains)",
               {"i", "pi"});
    add_number(app, "--dt-min", opt.dt_min_s, "smallest step: a run that needs a smaller one fails (s)",
               between(0.0, max_step_s));
    add_optional_number(app, "--dt-max", opt.dt_max_s, "largest step (s)", step_s);
    add_optional_number(app, "--output-dt", opt.output_dt_s,
                        "with --rtol: rows at t = n*T instead of at the accepted steps, each the cubic "
                        "Hermite interpolant of its step (state and derivative at both ends), and the "
                        "run's last state (s)",
                        step_s);
    for (const char* flag : {"--atol", "--controller", "--dt-min", "--dt-max"}) {
        needs(app, flag, "--rtol");
    }
}

void add_compensated(CLI::App& app, bool& compensated) {
    add_switch(app, "--compensated", compensated,
               "run the method from its Butcher tableau, each step's increment added with Kahan's "
               "compensated summation (not symplectic-euler or verlet; fixed steps only)");
}

std::vector<AnyMethod> compensated_methods(const std::vector<AnyMethod>& methods, std::string_view flag) {
    std::vector<AnyMethod> out;
    std::string refused;
    for (const AnyMethod& m : methods) {
        if (std::optional<AnyMethod> c = compensated(m)) {
            out.push_back(std::move(*c));
        } else {
            refused += fmt::format("{}{}", refused.empty() ? "" : ", ", info(m).name);
        }
    }
    const std::size_t n = methods.size() - out.size();
    if (n > 0) {
        throw UsageError(fmt::format("--compensated: {} {} {} partitioned, {} no sum of a Butcher tableau's "
                                     "increments; allowed: {} with a tableau (odesim methods: not "
                                     "symplectic-euler, verlet)",
                                     flag, refused, n == 1 ? "is" : "are",
                                     n == 1 ? "its step" : "their steps",
                                     methods.size() == 1 ? "a method" : "methods"));
    }
    return out;
}

void check_output_dt(const RunOptions& opt, double span_s) {
    if (!opt.output_dt_s) {
        return;
    }
    const double t = *opt.output_dt_s;
    if (!opt.rtol) {
        throw UsageError(fmt::format("--output-dt: {} s interpolates rows between an adaptive run's accepted "
                                     "steps; allowed: with --rtol (a fixed-step run's rows are at its "
                                     "steps: --dt, --every)",
                                     t));
    }
    const double rows = std::floor(span_s / t) + 2.0; // t = 0, T, 2T, ... and the last state
    if (rows > static_cast<double>(opt.max_steps)) {
        throw UsageError(fmt::format("--output-dt: {} s gives {:.3g} rows over the run's {:.6g} s; allowed: "
                                     "at most --max-steps {} rows (a larger T)",
                                     t, rows, span_s, opt.max_steps));
    }
}

int report_divergence(const Outcome& outcome, std::int64_t max_steps, const AdaptiveStats& stats,
                      double dt_min_s) {
    if (outcome.status != Status::diverged) {
        return exit_ok;
    }
    if (stats.step_too_small) {
        fmt::print(stderr,
                   "odesim: diverged: the step fell below --dt-min {} s at t = {} s, after {} steps\n",
                   dt_min_s, outcome.t_end_s, outcome.steps);
    } else if (outcome.out_of_steps) {
        fmt::print(stderr, "odesim: diverged: no ground impact within --max-steps {} steps (t = {} s)\n",
                   max_steps, outcome.t_end_s);
    } else {
        fmt::print(stderr, "odesim: diverged at step {} (t = {} s): the state left every bound\n",
                   outcome.steps, outcome.t_end_s);
    }
    return exit_diverged;
}

namespace {
/// "heun-euler, bogacki-shampine, ...": the pairs of the library that step adaptive.
std::string adaptive_pairs() {
    std::string names;
    for (const TableauRk& t : library_tableaus()) {
        if (t.adaptive()) {
            names += fmt::format("{}{}", names.empty() ? "" : ", ", t.name());
        }
    }
    return names;
}
} // namespace

bool is_explicit_pair(const AnyMethod& m) {
    const auto* t = std::get_if<TableauRk>(&m);
    return t != nullptr && t->tableau().is_pair() && !t->implicit();
}

bool is_adaptive_pair(const AnyMethod& m) {
    const auto* t = std::get_if<TableauRk>(&m);
    return t != nullptr && t->adaptive();
}

const TableauRk& adaptive_pair(const AnyMethod& method) {
    const auto* tableau = std::get_if<TableauRk>(&method);
    if (!is_adaptive_pair(method)) {
        throw UsageError(
            fmt::format("--rtol: '{}' {}; allowed: an explicit or diagonally implicit embedded pair ({}, or "
                        "a tableau file with b_hat)",
                        info(method).name,
                        tableau != nullptr && tableau->tableau().is_pair()
                            ? "is a fully implicit pair, which steps at a fixed dt only"
                            : "has no embedded weights to control its step with",
                        adaptive_pairs()));
    }
    return *tableau;
}

AdaptivePlan adaptive_plan(const RunOptions& opt) {
    const TableauRk& pair = adaptive_pair(opt.method);
    const TableauAnalysis a = analyse(pair.tableau());
    AdaptivePlan plan;
    plan.tol = {*opt.rtol, opt.atol};
    plan.controller.kind = opt.controller == "i" ? ControllerKind::i : ControllerKind::pi;
    plan.controller.q = std::min(a.order, a.embedded->order);
    plan.order = a.order;
    plan.dt0_s = opt.dt_given ? opt.dt_s : 0.0;
    plan.dt_min_s = opt.dt_min_s;
    if (opt.dt_max_s) {
        plan.dt_max_s = *opt.dt_max_s;
    }
    return plan;
}

void add_adaptive_fields(Summary& s, const RunOptions& opt, const AdaptiveStats& stats) {
    s.add("rtol", *opt.rtol);
    s.add("atol", opt.atol);
    s.add("controller", opt.controller);
    s.add("accepted_steps", stats.accepted);
    s.add("rejected_steps", stats.rejected);
    s.add("dt_min_s", only_if(stats.accepted > 0, stats.dt_min_s));
    s.add("dt_mean_s", only_if(stats.accepted > 0, stats.dt_mean_s()));
    s.add("dt_max_s", only_if(stats.accepted > 0, stats.dt_max_s));
}

} // namespace odesim::cli
