// The setups of the subcommands, each defined in its own file (cli/<name>_command.cpp) and listed once, in
// cli/commands.cpp's table; the scenes' run subcommands are in cli/run_command.hpp.
#pragma once

#include "cli/command.hpp"

namespace odesim::cli {

Runner setup_sweep(CLI::App& app);
Runner setup_order(CLI::App& app);
Runner setup_timing(CLI::App& app);
Runner setup_stability(CLI::App& app);
Runner setup_aim(CLI::App& app);
Runner setup_methods(CLI::App& app);

} // namespace odesim::cli
