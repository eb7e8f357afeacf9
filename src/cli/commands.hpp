// The subcommands: each an options struct, a setup_…() that declares its flags and a run_…().
#pragma once

#include "cli/run_options.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace odesim::cli {

/// The version every level of the CLI reports.
std::string version_text();

/// Adds --version to a (sub)command.
void add_version_flag(CLI::App& app);

struct CannonOptions {
    CannonParams params;
    std::string target_xz; ///< "X,Z" in metres, empty: none
    RunOptions run;
};
CLI::App* setup_cannon(CLI::App& parent, CannonOptions& opt);
int run_cannon(const CannonOptions& opt);

struct SpringOptions {
    SpringParams params;
    double duration_s = 20.0;
    RunOptions run;
};
CLI::App* setup_spring(CLI::App& parent, SpringOptions& opt);
int run_spring(const SpringOptions& opt);

CLI::App* setup_methods(CLI::App& parent);
int run_methods();

} // namespace odesim::cli
