// The subcommands: each an options struct, a setup_…() that declares its flags on its CLI11 subcommand
// (app.cpp creates the subcommands and calls only the setup of the one being run), and a run_…().
#pragma once

#include "cli/run_options.hpp"
#include "cli/scene_setup.hpp"
#include "cli/study_options.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace odesim::cli {

/// The version every level of the CLI reports.
std::string version_text();

/// Adds --version to a (sub)command.
void add_version_flag(CLI::App& app);

struct CannonOptions {
    CannonFlags scene;
    RunOptions run;
};
void setup_cannon(CLI::App& app, CannonOptions& opt);
int run_cannon(const CannonOptions& opt);

struct SpringOptions {
    SpringFlags scene;
    RunOptions run;
};
void setup_spring(CLI::App& app, SpringOptions& opt);
int run_spring(const SpringOptions& opt);

void setup_sweep(CLI::App& app, StudyOptions& opt);
int run_sweep(const StudyOptions& opt);

void setup_order(CLI::App& app, StudyOptions& opt);
int run_order(const StudyOptions& opt);

struct TimingOptions {
    std::int64_t steps = 500;  ///< the seed's protocol: time for 500 steps
    double min_time_ms = 20.0; ///< per (method, dt)
};
void setup_timing(CLI::App& study, StudyOptions& opt, TimingOptions& timing);
int run_timing(const StudyOptions& opt, const TimingOptions& timing);

struct RegionOptions {
    std::string method;          ///< empty: no region
    std::string re = "-5:3:161"; ///< wide enough for backward Euler's circle |z - 1| = 1
    std::string im = "-4:4:161";
    std::string output_path = "-";
};
void setup_stability(CLI::App& app, StudyOptions& opt, RegionOptions& region);
int run_stability(const StudyOptions& opt, const RegionOptions& region);

struct AimOptions {
    CannonFlags scene;
    std::string solve = "elevation";
    std::string arc = "low";
    std::string method = "rk4";
    double dt_s = 0.01;
    std::string output_path = "-";
    std::int64_t max_steps = 1'000'000'000;
};
void setup_aim(CLI::App& app, AimOptions& opt);
int run_aim(const AimOptions& opt);

int run_methods();

} // namespace odesim::cli
