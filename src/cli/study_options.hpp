// What the studies (sweep, order, timing, stability) share: a cannon and a spring subcommand each with
// the scene's flags, the method list, the steps, and the output.
#pragma once

#include "cli/run_options.hpp"
#include "cli/scene_setup.hpp"
#include "io/summary.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace odesim::cli {

struct StudyOptions {
    CannonFlags cannon;
    SpringFlags spring;
    std::string methods = "all";
    std::string dt_list;  ///< --dt, empty: not given
    std::string dt_range; ///< --dt-range, empty: not given
    std::string output_path = "-";
    std::int64_t max_steps = 1'000'000'000;
    CLI::App* cannon_app = nullptr;
    CLI::App* spring_app = nullptr;

    std::vector<std::string> method_names() const;
    /// The steps of --dt or --dt-range, or `fallback` when neither was given.
    std::vector<double> steps(const std::vector<double>& fallback) const;
};

/// What a study declares besides the shared flags.
struct StudyFlags {
    bool methods = true; ///< --methods
    bool dt = true;      ///< --dt and --dt-range (mutually exclusive)
};

/// Gives the study subcommand `study` its `cannon` and `spring` subcommands, carrying the scene flags,
/// -o, --max-steps and what `flags` asks for. `configure` may add study-specific flags to both.
void add_study(CLI::App& study, StudyOptions& opt, StudyFlags flags,
               const std::function<void(CLI::App&)>& configure = {});

/// Runs `run(setup)` with the setup of the scene subcommand given (CannonSetup or SpringSetup); without
/// one, a usage error naming the study.
template <class Run>
int with_scene(const StudyOptions& opt, const char* study, Run&& run) {
    if (opt.cannon_app->parsed()) {
        return run(CannonSetup(opt.cannon));
    }
    if (opt.spring_app->parsed()) {
        return run(SpringSetup(opt.spring));
    }
    throw UsageError(
        fmt::format("{}: a scene is required; allowed: odesim {} cannon|spring [flags]", study, study));
}

/// Writes the rows as one CSV table to -o (atomically for a file).
void write_table(const std::vector<Summary>& rows, const std::string& output_path);

/// Copies `key` of `from` into `to`.
void copy_field(Summary& to, const Summary& from, const std::string& key);

} // namespace odesim::cli
