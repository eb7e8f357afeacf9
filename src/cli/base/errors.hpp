// What the command line ends with: its exit codes, and the error a combination of flags raises.
#pragma once

#include <stdexcept>

namespace odesim::cli {

/// Exit codes, as --help and the README list them.
enum ExitCode : int { exit_ok = 0, exit_io = 1, exit_usage = 2, exit_diverged = 3, exit_unreachable = 4 };

/// Invalid input found after parsing (a combination of flags); main maps it to exit code 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace odesim::cli
