// The whole command line as a function: parse, apply a scenario file, run, map every error to its exit
// code. main() calls it with no bounds; the fuzzer calls it with tight ones.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace odesim::cli {

/// Ceilings an embedding caller puts on a run, applied after parsing: the command line can lower them,
/// never raise them. The defaults bound nothing.
struct RunBounds {
    std::int64_t max_steps = std::numeric_limits<std::int64_t>::max(); ///< of any one integration run
    std::size_t max_points = std::numeric_limits<std::size_t>::max();  ///< steps of a study, grid per axis
    double max_min_time_ms = std::numeric_limits<double>::infinity();  ///< timing's --min-time-ms
};

/// Whose flags the parser declares: only the subcommand's the arguments name (what main does; the others
/// are declared by name and description only), or every subcommand's (the tests check both agree).
enum class Declare { named, all };

/// odesim's command line: argv[0] is the program name. Returns the exit code; writes to stdout, stderr
/// and the files the arguments name.
int run_odesim(int argc, const char* const* argv, const RunBounds& bounds = {},
               Declare declare = Declare::named);

} // namespace odesim::cli
