// Flag validators: each checks the raw text of a flag while parsing and says what is allowed; those of
// the typed flags (methods, points, steps, grids) store the value they parsed, so no text is parsed twice.
#pragma once

#include "methods/registry.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

/// "a finite number > 0", "a finite number in (0, 90]", ...
std::string describe(const Interval& allowed);

/// The whole text as a finite double, or nothing ("nan", "inf", "1e999", "2x" and "" give nothing).
std::optional<double> parse_finite(std::string_view text);

/// A finite number in `allowed`; the message quotes the value and what is allowed.
CLI::Validator number_in(Interval allowed);

/// A whole number >= min (written as digits, no sign, no exponent), and <= max.
CLI::Validator integer_at_least(long long min, long long max = std::numeric_limits<long long>::max());

/// The name of a method of the registry, stored in `into`.
CLI::Validator method_name(AnyMethod& into);

/// The name of a method with a scalar stability function R(z) (not a partitioned one), stored in `into`.
CLI::Validator method_with_stability_function(std::optional<AnyMethod>& into);

/// A point X,Z on the ground (m).
using PointXz = std::array<double, 2>;

/// "X,Z": two finite numbers separated by a comma, each of magnitude at most max_point_m, stored in `into`.
inline constexpr double max_point_m = 1e7;
CLI::Validator point_xz(std::optional<PointXz>& into);
std::optional<PointXz> parse_point_xz(std::string_view text);

/// "all" (every method, in registry order), or a comma-separated list of distinct method names.
CLI::Validator method_list(std::vector<AnyMethod>& into);

/// A comma-separated list of steps in (0, 10⁶] s, in increasing order.
CLI::Validator dt_list(std::vector<double>& into);

/// "LO:HI:N": N >= 2 steps log-spaced from LO to HI, 0 < LO < HI <= 10⁶ s.
CLI::Validator dt_range(std::vector<double>& into);

/// "LO:HI:N": N in [2, 2000] evenly spaced values from LO to HI, LO < HI, both finite (either sign).
CLI::Validator linear_grid(std::vector<double>& into);
/// The values of a grid the program itself writes (a default), which must be valid.
std::vector<double> linear_grid_values(std::string_view text);

/// A path ending in .json or .csv.
CLI::Validator summary_path();

} // namespace odesim::cli
