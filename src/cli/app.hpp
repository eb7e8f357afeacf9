// The whole command line as a function: parse, apply a scenario file, run, map every error to its exit
// code. main() calls it with no bounds; the fuzzer calls it with tight ones.
#pragma once

#include "cli/base/command.hpp"

#include <span>
#include <string_view>

namespace odesim::cli {

/// Whose flags the parser declares: only the subcommand's the arguments name (what main does; the others
/// are declared by name and description only), or every subcommand's (the tests check both agree).
enum class Declare { named, all };

/// A command line: the program's name, the first line of its --help, and its one table of subcommands.
struct AppSpec {
    std::string_view name;
    std::string_view title;
    std::span<const Command> commands;
};

/// The command line `spec` describes, parsed once and run: declares the subcommands (the flags of the one
/// named, or of all), applies a scenario file, runs the command and maps every error to its exit code.
/// argv[0] is the program name. Returns the exit code.
int run_app(const AppSpec& spec, int argc, const char* const* argv, const RunBounds& bounds = {},
            Declare declare = Declare::named);

/// odesim's command line (run_app with commands()): argv[0] is the program name. Returns the exit code;
/// writes to stdout, stderr and the files the arguments name.
int run_odesim(int argc, const char* const* argv, const RunBounds& bounds = {},
               Declare declare = Declare::named);

} // namespace odesim::cli
