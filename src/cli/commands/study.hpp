// What the studies (sweep, order, timing, stability) share: a subcommand per scene, each with the scene's
// flags, the method list, the steps, the output; their bounds; and the table they write.
#pragma once

#include "analysis/verdict.hpp"
#include "cli/base/command.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/scenes.hpp"
#include "core/adaptive.hpp"
#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace odesim::cli {

/// The tolerances at which a study runs the embedded pairs adaptive (--rtol or --tol-range), and
/// their step-size control (--atol, --controller).
struct ToleranceOptions {
    std::vector<double> tolerances; ///< empty: none given, fixed steps only
    double atol = default_atol;
    std::string controller = "pi";
    bool control_given = false; ///< --atol or --controller given
};

struct StudyOptions {
    SceneChoice scene;
    std::vector<AnyMethod> methods = all_methods();
    std::vector<double> steps; ///< of --dt or --dt-range; empty: not given (each study has its default)
    std::string output_path = "-";
    std::int64_t max_steps = 1'000'000'000;
    bool quiet = false;     ///< -q: no announcement or progress of a big sweep
    bool no_timing = false; ///< --no-timing: the studies that time (sweep, timing) leave those columns empty
    double warn_above_pct = default_warn_above_pct; ///< --warn-above, for the studies that judge runs
    bool compensated = false; ///< --compensated: the methods from their tableaus, increments Kahan-summed
    ToleranceOptions tol;     ///< for the studies with StudyFlags::tolerances

    /// The steps given, or `fallback` when none were.
    const std::vector<double>& steps_or(const std::vector<double>& fallback) const {
        return steps.empty() ? fallback : steps;
    }
};

/// What a study declares besides the shared flags.
struct StudyFlags {
    bool methods = true;      ///< --methods
    bool dt = true;           ///< --dt and --dt-range (mutually exclusive)
    std::string dt_default;   ///< what --help shows as the steps' default: the study's own
    bool grid = false;        ///< the scene's number flags take lists and ranges (the sweep's grid)
    bool verdict = false;     ///< --warn-above: the study judges its runs (a warning column)
    bool timing = false;      ///< --no-timing: the study times its runs
    bool quiet = false;       ///< -q: the study writes to stderr besides errors (the sweep's announcement)
    bool target = false;      ///< --target and --hit-radius: the study reports a miss (the sweep's columns)
    bool tolerances = false;  ///< --rtol, --tol-range, --atol, --controller: the pairs also run adaptive
    bool compensated = false; ///< --compensated: the study runs fixed steps whose round-off it shows
};

/// Gives the study subcommand `study` a subcommand per scene, carrying the scene's flags, -o,
/// --max-steps and what `flags` asks for. `configure` may add study-specific flags to each.
void add_study(CLI::App& study, StudyOptions& opt, StudyFlags flags,
               const std::function<void(CLI::App&)>& configure = {});

/// The methods a study runs, and whether at fixed steps. Without tolerances: the methods, at fixed steps.
/// With them: the pairs that step adaptive (is_adaptive_pair: explicit, or diagonally implicit when named)
/// run at each tolerance, `all` (the methods are every built-in one) adding the library's explicit pairs,
/// and the methods run at fixed steps too when steps were given. Refused: --atol or --controller without
/// tolerances, tolerances with no such pair among the methods, and, with tolerances and no steps, a method
/// named that is no such pair (it would have no row).
struct StudyMethods {
    std::vector<AnyMethod> methods;
    bool fixed = true;
};
StudyMethods study_methods(const StudyOptions& opt);

/// How a pair runs adaptive at rtol with the study's --atol and --controller (from its first step
/// the starting step's, no bounds on its steps).
AdaptivePlan study_plan(const StudyOptions& opt, const AnyMethod& pair, double rtol);

/// Lowers the study's step ceiling to the caller's; refuses more steps than the caller allows.
void apply_bounds(StudyOptions& opt, const RunBounds& bounds);

/// Refuses a list of more than the caller's points, naming the flag.
void check_points(std::size_t n, const char* flag, const RunBounds& bounds);

/// Refuses a target (from the command line or a scenario file) in a study that reports no miss.
void refuse_target(const char* study);

/// Runs `run(setup)` with the setup of the scene subcommand given; without one, a usage error naming the
/// study. These studies report no miss: a scene's target is refused.
template <class Run>
int with_scene(const StudyOptions& opt, const char* study, Run&& run) {
    if (const std::optional<int> code = opt.scene.visit([&](const auto& setup) {
            if constexpr (requires { setup.flags_given.target; }) {
                if (setup.flags_given.target) {
                    refuse_target(study);
                }
            }
            return run(setup);
        })) {
        return *code;
    }
    throw UsageError(fmt::format("{}: a scene is required; allowed: odesim {} {} [flags]", study, study,
                                 scene_names("|")));
}

/// The study's Runner: the scenario section is the scene given; `run` runs under the bounds applied, with
/// --compensated's methods (compensated_methods) in the options.
Runner study_runner(std::shared_ptr<StudyOptions> opt, std::function<int(const RunBounds&)> run);

/// Writes the rows as one CSV table to -o (atomically for a file).
void write_table(const std::vector<Summary>& rows, const std::string& output_path);

/// Copies `key` of `from` into `to`.
void copy_field(Summary& to, const Summary& from, SummaryKey key);

} // namespace odesim::cli
