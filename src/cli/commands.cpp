// The one table of subcommands: a run subcommand per scene of the scene list, then one row per command.
#include "cli/base/command.hpp"

#include "cli/commands/run_command.hpp"
#include "cli/scenes/scenes.hpp"

#include <array>

namespace odesim::cli {

// Each defined in its own file, cli/<name>_command.cpp.
Runner setup_sweep(CLI::App& app);
Runner setup_order(CLI::App& app);
Runner setup_timing(CLI::App& app);
Runner setup_stability(CLI::App& app);
Runner setup_aim(CLI::App& app);
Runner setup_methods(CLI::App& app);

namespace {
template <SceneSetup... S>
constexpr std::array<Command, sizeof...(S)> run_commands(SceneList<S...>) {
    return {Command{S::name, S::description, &setup_run<S>, true}...};
}

constexpr std::array other_commands{
    Command{"sweep", "error and cost for every (method, dt)", &setup_sweep},
    Command{"order", "convergence order of each method", &setup_order},
    Command{"timing", "time for N steps of each method", &setup_timing},
    Command{"stability", "largest stable step of each method", &setup_stability},
    Command{"aim", "find the elevation (or powder) that hits --target", &setup_aim},
    Command{"methods", "list the integration methods as CSV", &setup_methods},
};

constexpr auto table = [] {
    constexpr auto runs = run_commands(Scenes{});
    std::array<Command, runs.size() + other_commands.size()> all{};
    std::size_t i = 0;
    for (const Command& c : runs) {
        all[i++] = c;
    }
    for (const Command& c : other_commands) {
        all[i++] = c;
    }
    return all;
}();
} // namespace

std::span<const Command> commands() {
    return table;
}

} // namespace odesim::cli
