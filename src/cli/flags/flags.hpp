// The kinds of flag odesim declares — numbers in an interval, whole numbers, paths, choices, methods,
// steps, points, grids — each with its validator and its default shown in --help. Declared here without
// CLI11: its header defines objects that every includer must compile, so only cli/flags.cpp, app.cpp and
// config_file.cpp include it.
#pragma once

#include "methods/registry.hpp"

#include <array>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace CLI {
class App;
}

namespace odesim::cli {

/// Bounds of an allowed interval; a missing bound is unbounded.
struct Interval {
    std::optional<double> lo;
    std::optional<double> hi;
    bool lo_open = false;
    bool hi_open = false;
};

/// [lo, hi]; (lo, hi] with lo_open.
constexpr Interval between(double lo, double hi, bool lo_open = false) {
    return Interval{lo, hi, lo_open, false};
}

/// A time step: (0, 10⁶] s.
inline constexpr double max_step_s = 1e6;
inline constexpr Interval step_s = between(0.0, max_step_s, true);
/// The smallest relative tolerance a step-size control is given: near the round-off of a double.
inline constexpr double min_rtol = 1e-14;
/// The absolute tolerance of a step-size control when --atol is not given (m, m/s).
inline constexpr double default_atol = 1e-9;

/// A point X,Z on the ground (m), each coordinate of magnitude at most max_point_m.
using PointXz = std::array<double, 2>;
inline constexpr double max_point_m = 1e7;

/// A subcommand of `parent` with --version, which passes the flags it does not know (--config) up.
CLI::App& add_subcommand(CLI::App& parent, std::string_view name, std::string_view description);
/// At most one of the (sub)command's subcommands may be given.
void at_most_one_subcommand(CLI::App& app);
/// The description a (sub)command was created with.
std::string description(const CLI::App& app);
/// Whether the subcommand was given on the command line.
bool given(const CLI::App& app);
/// Adds --version to a (sub)command.
void add_version_flag(CLI::App& app);

/// A finite number in `allowed`; its initial value is the default.
void add_number(CLI::App& app, std::string_view name, double& into, const std::string& help,
                Interval allowed);
/// A finite number in `allowed`, or nothing when the flag is not given (no default).
void add_optional_number(CLI::App& app, std::string_view name, std::optional<double>& into,
                         const std::string& help, Interval allowed);
/// A whole number in [min, max]; its initial value is the default.
void add_whole(CLI::App& app, std::string_view name, std::int64_t& into, const std::string& help,
               long long min, long long max = std::numeric_limits<long long>::max());
/// A path, its initial value the default (e.g. "-", stdout).
void add_path(CLI::App& app, std::string_view names, std::string& into, const std::string& help);
/// A summary's path: one ending in .json or .csv; no default.
void add_summary_path(CLI::App& app, std::string_view name, std::string& into, const std::string& help);
/// One of `choices`; its initial value is the default.
void add_choice(CLI::App& app, std::string_view name, std::string& into, const std::string& help,
                std::initializer_list<std::string> choices);
/// An on/off flag.
void add_switch(CLI::App& app, std::string_view names, bool& into, const std::string& help);
/// --method: a method of the registry; its initial value is the default.
void add_method(CLI::App& app, AnyMethod& into, const std::string& help);
/// A method named by the flag `name`, of any kind; none by default.
void add_optional_method(CLI::App& app, std::string_view name, std::optional<AnyMethod>& into,
                         const std::string& help);
/// --methods: all (the default), or a list of distinct methods; or --method NAME, a list of one.
void add_methods(CLI::App& app, std::vector<AnyMethod>& into);
/// --dt (a list) and --dt-range (LO:HI:N, log-spaced), one or the other, into the same steps; --help shows
/// `default_text` as --dt's default.
void add_steps(CLI::App& app, std::vector<double>& into, const std::string& default_text);
/// X,Z on the ground; `required`: the command needs it.
void add_point(CLI::App& app, std::string_view name, std::optional<PointXz>& into, const std::string& help);
/// Refuses the declared flag `name` without the declared flag `other`, naming both.
void needs(CLI::App& app, std::string_view name, std::string_view other);

/// Leaves a declared flag out of --help: a flag the command refuses with a reason of its own (and a
/// scenario file's key it overrides), not one it offers.
void hide(CLI::App& app, std::string_view name);

/// hide() when the flag is declared on `app` (the scene has it).
void hide_if_declared(CLI::App& app, std::string_view name);

/// Makes a declared flag required.
void require(CLI::App& app, std::string_view name);
/// A method with a stability function R(z); none by default.
void add_method_with_stability_function(CLI::App& app, std::string_view name, std::optional<AnyMethod>& into,
                                        const std::string& help);
/// The values of a grid LO:HI:N the program itself writes (a default), which must be valid.
std::vector<double> linear_grid_values(std::string_view text);
/// LO:HI:N, evenly spaced; `default_text` is the grid `into` holds initially.
void add_grid(CLI::App& app, std::string_view name, std::vector<double>& into, const std::string& help,
              const char* default_text);

/// A sweep's scene flag: a value, a list or a range LO:HI:N[:log] (validators.hpp's value_list), each value
/// in `allowed`, stored in `into` (left empty when the flag is not given); --help shows `default_text`.
void add_values(CLI::App& app, std::string_view name, std::vector<double>& into, const std::string& help,
                Interval allowed, const std::string& default_text);

/// --jobs N, N in [1, 4096], into `into`; left as it is (the caller's "one per core") when not given.
void add_jobs(CLI::App& app, std::int64_t& into);
/// A sweep's --rtol (a list) and --tol-range (LO:HI:N, log-spaced), one or the other, into the pairs'
/// tolerances; --atol and --controller beside them (`control_given` set when either is given).
void add_tolerances(CLI::App& app, std::vector<double>& into, double& atol, std::string& controller,
                    bool& control_given);

/// --chunk K/N (1 <= K <= N <= 10⁶), into `into` as {K, N}: the K-th of N consecutive parts of a grid's rows.
void add_chunk(CLI::App& app, std::array<std::int64_t, 2>& into);

/// --warn-above PCT (0 < PCT ≤ 10⁶): a run whose error exceeds PCT percent of the motion's scale is flagged.
void add_warn_above(CLI::App& app, double& into);

/// The long names ("--drag") of the options given on `app`'s command line, in the order given.
std::vector<std::string> given_in_order(const CLI::App& app);

} // namespace odesim::cli
