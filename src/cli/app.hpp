// The whole command line as a function: parse, apply a scenario file, run, map every error to its exit
// code. main() calls it with no bounds; the fuzzer calls it with tight ones.
#pragma once

#include "cli/base/command.hpp"

namespace odesim::cli {

/// Whose flags the parser declares: only the subcommand's the arguments name (what main does; the others
/// are declared by name and description only), or every subcommand's (the tests check both agree).
enum class Declare { named, all };

/// odesim's command line: argv[0] is the program name. Returns the exit code; writes to stdout, stderr
/// and the files the arguments name.
int run_odesim(int argc, const char* const* argv, const RunBounds& bounds = {},
               Declare declare = Declare::named);

} // namespace odesim::cli
