// A subcommand, as the one table of subcommands lists it: its name, its description, and the setup that
// declares its flags on its CLI11 subcommand and leaves what to run once the command line is parsed.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace CLI {
class App;
}

namespace odesim::cli {

/// Ceilings an embedding caller puts on a run, applied after parsing: the command line can lower them,
/// never raise them. The defaults bound nothing.
struct RunBounds {
    std::int64_t max_steps = std::numeric_limits<std::int64_t>::max(); ///< of any one integration run
    std::size_t max_points = std::numeric_limits<std::size_t>::max();  ///< steps of a study, grid per axis
    double max_min_time_ms = std::numeric_limits<double>::infinity();  ///< timing's --min-time-ms
};

/// What a subcommand's setup leaves for after parsing; both share the options the setup declared.
struct Runner {
    /// The [section] a scenario file (--config) must have for this command line: the scene it runs, or
    /// "" when it runs none.
    std::function<std::string_view()> scenario_section;
    /// Runs the command under the caller's bounds; returns the exit code.
    std::function<int(const RunBounds&)> run;
};

struct Command {
    std::string_view name;
    std::string_view description;
    Runner (*setup)(CLI::App& sub); ///< declares the flags on `sub`
    bool scene = false;             ///< a scene's run: its name is a scenario file's [section]
};

/// Every subcommand, in --help's order: a run subcommand per scene, then the studies and the rest.
std::span<const Command> commands();

/// The version every level of the CLI reports: the project's version and the commit built.
std::string version_text();

/// The commit this binary was built from (`git describe --always --dirty`), "unknown" outside a checkout.
const char* build_commit();

} // namespace odesim::cli
