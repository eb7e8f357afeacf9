// Scenario files: the [cannon] or [spring] section of a TOML file applied to the command being run.
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace odesim::cli {

/// The folders where --config looks up a scenario by name, those that exist, in this order: the installed
/// scenarios (PREFIX/share/odesim/scenarios beside PREFIX/bin/odesim), then the build tree's (`scenarios/`
/// next to the binary, copied there by the build).
std::vector<std::filesystem::path> scenario_folders();

/// Applies the `[scene]` section of a scenario to `command` (the subcommand being run, `odesim cannon` or
/// a study of the cannon alike): of the TOML file at `value`, or, when `value` is a bare name (no '/', no
/// ".toml"), of NAME.toml in the first of scenario_folders() that has it. Each `flag = value` line sets
/// the long flag of that name, validated like the command line, unless the command line gave it (the
/// command line wins). Throws UsageError naming --config for an unknown name (listing the names there
/// are), a file that cannot be read, is not TOML, has keys outside the scene's section, or keys that are
/// not flags of the command.
void apply_config(CLI::App& command, std::string_view scene, const std::string& value);

} // namespace odesim::cli
