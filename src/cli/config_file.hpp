// Scenario files: the [cannon] or [spring] section of a TOML file applied to the command being run.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <string_view>

namespace odesim::cli {

/// Applies the `[scene]` section of the TOML file at `path` to `command` (the subcommand being run,
/// `odesim cannon` or a study of the cannon alike): each `flag = value` line sets the long flag of that
/// name, validated like the command line, unless the command line gave it (the command line wins).
/// Throws UsageError naming --config for a file that cannot be read, is not TOML, has keys outside the
/// scene's section, or keys that are not flags of the command.
void apply_config(CLI::App& command, std::string_view scene, const std::string& path);

} // namespace odesim::cli
