// Flag checks: each checks the raw text of a flag while parsing and says what is allowed; those of the
// typed flags (methods, points, steps, grids) store the value they parsed, so no text is parsed twice.
// cli/flags.cpp hands them to CLI11 as validators; they need no CLI11 themselves.
#pragma once

#include "cli/flags/flags.hpp"
#include "methods/registry.hpp"

#include <array>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace odesim::cli {

/// A check of a flag's text: what `problem` returns is empty when the text is allowed, else the message
/// "'TEXT' <problem>; allowed: <what is>"; `description` is shown in --help after the type.
struct Check {
    std::function<std::string(std::string&)> problem;
    std::string description;
    std::string operator()(std::string text) const { return problem(text); }
};

/// "a finite number > 0", "a finite number in (0, 90]", ...
std::string describe(const Interval& allowed);

/// The whole text as a finite double, or nothing ("nan", "inf", "1e999", "2x" and "" give nothing).
std::optional<double> parse_finite(std::string_view text);

/// A finite number in `allowed`; the message quotes the value and what is allowed.
Check number_in(Interval allowed);

/// A whole number >= min (written as digits, no sign, no exponent), and <= max.
Check integer_at_least(long long min, long long max = std::numeric_limits<long long>::max());

/// The name of a method of the registry, stored in `into`.
Check method_name(AnyMethod& into);

/// The name of a method of the registry (or a library tableau, or a tableau file), stored in `into`.
Check optional_method_name(std::optional<AnyMethod>& into);

/// The name of a method with a scalar stability function R(z) (not a partitioned one), stored in `into`.
Check method_with_stability_function(std::optional<AnyMethod>& into);

/// "X,Z": two finite numbers separated by a comma, each of magnitude at most max_point_m, stored in `into`.
Check point_xz(std::optional<PointXz>& into);
std::optional<PointXz> parse_point_xz(std::string_view text);

/// "all" (every method, in registry order), or a comma-separated list of distinct method names.
Check method_list(std::vector<AnyMethod>& into);

/// The name of one method of the registry, stored in `into` as a list of one.
Check method_as_list(std::vector<AnyMethod>& into);

/// A comma-separated list of distinct steps in (0, 10⁶] s, in any order (kept as given).
Check dt_list(std::vector<double>& into);
/// A comma-separated list of distinct relative tolerances in [min_rtol, 1], in any order.
Check tolerance_list(std::vector<double>& into);

/// The double nearest to v rounded to 12 significant digits: what a generated value (a log-spaced step, a
/// grid's point) is, so that 1e-4:0.1:13 gives 0.01 and not 0.009999999999999998.
double to_12_digits(double v);

/// "LO:HI:N": N >= 2 steps log-spaced from LO to HI, 0 < LO < HI <= 10⁶ s, LO and HI as given, the others
/// to 12 significant digits.
Check dt_range(std::vector<double>& into);
/// "LO:HI:N": N >= 2 tolerances log-spaced from LO to HI, min_rtol <= LO < HI <= 1.
Check tolerance_range(std::vector<double>& into);

/// "LO:HI:N": N in [2, 2000] evenly spaced values from LO to HI, LO < HI, both finite (either sign); LO
/// and HI as given, the others to 12 significant digits (0 where they are 0 but for round-off).
Check linear_grid(std::vector<double>& into);

/// A sweep's scene flag: one value, distinct values "V,V,...", or a range "LO:HI:N" (N in [2, 2000] evenly
/// spaced, both ends included) or "LO:HI:N:log" (log-spaced, 0 < LO); each value in `allowed`; the values
/// stored in `into`, generated ones to 12 significant digits.
Check value_list(Interval allowed, std::vector<double>& into);

/// "K/N": whole numbers with 1 <= K <= N <= 10⁶, stored in `into` as {K, N}.
Check chunk_of(std::array<std::int64_t, 2>& into);

/// A path ending in .json or .csv.
Check summary_path();

} // namespace odesim::cli
