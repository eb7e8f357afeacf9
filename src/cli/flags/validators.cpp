// Flag checks: each finds the problem with a flag's text, and says what is allowed.
#include "cli/flags/validators.hpp"

#include "cli/base/errors.hpp"
#include "cli/base/tableau_methods.hpp"

#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>

namespace odesim::cli {

namespace {

/// Keep messages on one line whatever the user typed.
std::string shown(std::string_view text) {
    std::string out = "'";
    for (char c : text) {
        out += (c == '\n' || c == '\r') ? ' ' : c;
    }
    return out + "'";
}

/// A validator from a function that returns the text's problem ("" when there is none): the message is
/// "'TEXT' <problem>; allowed: <allowed>", which CLI11 prefixes with the flag's name. The typed flags'
/// problem functions store the value they parsed when there is no problem.
Check checked(std::function<std::string(std::string_view)> problem, std::string allowed,
              std::string description) {
    return Check{
        [problem = std::move(problem), allowed = std::move(allowed)](std::string& text) -> std::string {
            const std::string p = problem(text);
            return p.empty() ? p : fmt::format("{} {}; allowed: {}", shown(text), p, allowed);
        },
        std::move(description)};
}

/// Splits on `sep`, keeping empty fields (so "a,,b" and "a," are visibly malformed).
std::vector<std::string_view> split(std::string_view text, char sep) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    for (;;) {
        const std::size_t end = text.find(sep, start);
        out.push_back(
            text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
        if (end == std::string_view::npos) {
            return out;
        }
        start = end + 1;
    }
}

/// Digits only; a number too large for a long long is reported through `too_large`.
std::optional<long long> parse_whole(std::string_view text, bool* too_large = nullptr) {
    long long value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    const bool digits =
        !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (too_large != nullptr) {
        *too_large = digits && ec == std::errc::result_out_of_range;
    }
    if (!digits || ec != std::errc() || end != text.data() + text.size()) {
        return std::nullopt;
    }
    return value;
}

/// LO:HI:N with finite LO < HI and a whole N in [2, max_n].
struct Grid {
    double lo = 0;
    double hi = 0;
    long long n = 0;
};
std::string grid_problem(std::string_view text, long long max_n, Grid* grid = nullptr) {
    const std::vector<std::string_view> parts = split(text, ':');
    if (parts.size() != 3) {
        return "is not LO:HI:N";
    }
    const std::optional<double> lo = parse_finite(parts[0]);
    const std::optional<double> hi = parse_finite(parts[1]);
    const std::optional<long long> n = parse_whole(parts[2]);
    if (!lo || !hi || !n) {
        return "is not LO:HI:N with two finite numbers and a whole number";
    }
    if (!(*lo < *hi)) {
        return "needs LO < HI";
    }
    if (*n < 2 || *n > max_n) {
        return fmt::format("needs N in [2, {}]", max_n);
    }
    if (grid != nullptr) {
        *grid = {*lo, *hi, *n};
    }
    return {};
}

constexpr long long max_dt_range = 10000;
constexpr long long max_linear_grid = 2000;

/// Whether v lies in the interval.
bool inside(const Interval& allowed, double v) {
    return (!allowed.lo || (allowed.lo_open ? v > *allowed.lo : v >= *allowed.lo)) &&
           (!allowed.hi || (allowed.hi_open ? v < *allowed.hi : v <= *allowed.hi));
}

/// The N values of a grid LO:HI:N, the ends as given and the others to 12 significant digits: evenly
/// spaced (a value that is 0 but for round-off is 0), or log-spaced, LO·(HI/LO)^(i/(N-1)).
std::vector<double> grid_values(const Grid& g, bool log) {
    std::vector<double> values;
    for (long long i = 0; i < g.n; ++i) {
        if (i == 0 || i == g.n - 1) {
            values.push_back(i == 0 ? g.lo : g.hi);
        } else if (log) {
            const double f = static_cast<double>(i) / static_cast<double>(g.n - 1);
            values.push_back(to_12_digits(g.lo * std::pow(g.hi / g.lo, f)));
        } else {
            const double v = g.lo + (g.hi - g.lo) * static_cast<double>(i) / static_cast<double>(g.n - 1);
            const bool zero = std::abs(v) < 1e-12 * std::max(std::abs(g.lo), std::abs(g.hi));
            values.push_back(zero ? 0.0 : to_12_digits(v));
        }
    }
    return values;
}

} // namespace

std::string describe(const Interval& allowed) {
    if (allowed.lo && allowed.hi) {
        return fmt::format("a finite number in {}{}, {}{}", allowed.lo_open ? '(' : '[', *allowed.lo,
                           *allowed.hi, allowed.hi_open ? ')' : ']');
    }
    if (allowed.lo) {
        return fmt::format("a finite number {} {}", allowed.lo_open ? ">" : ">=", *allowed.lo);
    }
    if (allowed.hi) {
        return fmt::format("a finite number {} {}", allowed.hi_open ? "<" : "<=", *allowed.hi);
    }
    return "a finite number";
}

std::optional<double> parse_finite(std::string_view text) {
    double value = 0.0;
    const char* first = text.data();
    const char* last = text.data() + text.size();
    if (first != last && *first == '+') {
        ++first; // from_chars takes no leading '+', people do write it
    }
    const auto [end, ec] = std::from_chars(first, last, value);
    if (first == last || ec != std::errc() || end != last || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

Check number_in(Interval allowed) {
    return checked(
        [allowed](std::string_view text) -> std::string {
            const std::optional<double> v = parse_finite(text);
            if (!v) {
                return "is not a finite number";
            }
            return inside(allowed, *v) ? "" : "is out of range";
        },
        describe(allowed), describe(allowed));
}

Check integer_at_least(long long min, long long max) {
    const std::string allowed = max == std::numeric_limits<long long>::max()
                                    ? fmt::format("a whole number >= {}", min)
                                    : fmt::format("a whole number in [{}, {}]", min, max);
    return checked(
        [min, max](std::string_view text) -> std::string {
            bool too_large = false;
            const std::optional<long long> v = parse_whole(text, &too_large);
            if (!v) {
                return too_large ? "is too large" : "is not a whole number";
            }
            return *v < min || *v > max ? "is out of range" : "";
        },
        allowed, allowed);
}

namespace {

/// A built-in method's name, a library tableau's, or a tableau file's path (ending in .toml): the method,
/// or nothing, with the file's own one-line refusal in `file_problem` when it is a file that cannot be
/// used.
std::optional<AnyMethod> find_method(std::string_view text, std::string& file_problem) {
    if (text.size() > 5 && text.substr(text.size() - 5) == ".toml") {
        try {
            return AnyMethod(load_tableau(std::string(text)));
        } catch (const TableauFileError& e) {
            file_problem = e.what();
            return std::nullopt;
        }
    }
    if (std::optional<AnyMethod> builtin = method_by_name(text)) {
        return builtin;
    }
    if (std::optional<TableauRk> library = library_tableau(text)) {
        return AnyMethod(std::move(*library));
    }
    return std::nullopt;
}

/// checked() for a method argument: `problem(text, file_problem)` as checked's, except that a tableau
/// file's refusal (set in file_problem) is the message as it is, naming the file and its key.
Check method_checked(std::function<std::string(std::string_view, std::string&)> problem, std::string allowed,
                     std::string description) {
    return Check{
        [problem = std::move(problem), allowed = std::move(allowed)](std::string& text) -> std::string {
            std::string file_problem;
            const std::string p = problem(text, file_problem);
            if (!file_problem.empty()) {
                return file_problem;
            }
            return p.empty() ? p : fmt::format("{} {}; allowed: {}", shown(text), p, allowed);
        },
        std::move(description)};
}

/// The methods a method argument may name, for its message: the built-ins given, the library's, a file.
std::string methods_allowed(const std::string& names) {
    return names + "; from the library: " + library_names() + "; or a tableau file PATH.toml";
}

/// What a one-method argument accepts, and how its help describes it.
struct OneMethod {
    bool refuse_lists = false;             ///< "rk4,euler" refused as a list (--method beside --methods)
    bool needs_stability_function = false; ///< only the methods with an R(z) (not the partitioned ones)
    bool list_in_help = true;              ///< the help lists the methods ("one of: ..."), else "METHOD"
};

/// The check of every one-method argument: a method by name or file, as `rule` allows, handed to `store`.
Check one_method(std::function<void(const AnyMethod&)> store, OneMethod rule) {
    const std::string allowed = methods_allowed(method_names(
        [rule](const MethodInfo& m) { return !rule.needs_stability_function || m.has_stability_function; }));
    return method_checked(
        [store = std::move(store), rule](std::string_view text, std::string& file_problem) -> std::string {
            const std::optional<AnyMethod> m = find_method(text, file_problem);
            if (!m) {
                return rule.refuse_lists && text.find(',') != std::string_view::npos
                           ? "is a list (--methods takes a list)"
                           : "is not a method";
            }
            if (rule.needs_stability_function && !info(*m).has_stability_function) {
                return "has no stability function R(z) (a partitioned method: its stability is a 2x2 matrix)";
            }
            store(*m);
            return {};
        },
        allowed, rule.list_in_help ? "one of: " + allowed : "METHOD");
}

} // namespace

Check method_name(AnyMethod& into) {
    return one_method([&into](const AnyMethod& m) { into = m; }, {});
}

Check optional_method_name(std::optional<AnyMethod>& into) {
    return one_method([&into](const AnyMethod& m) { into = m; }, {.list_in_help = false});
}

Check method_as_list(std::vector<AnyMethod>& into) {
    return one_method([&into](const AnyMethod& m) { into = {m}; }, {.refuse_lists = true});
}

Check method_with_stability_function(std::optional<AnyMethod>& into) {
    return one_method([&into](const AnyMethod& m) { into = m; },
                      {.needs_stability_function = true, .list_in_help = false});
}

std::optional<PointXz> parse_point_xz(std::string_view text) {
    const std::vector<std::string_view> parts = split(text, ',');
    if (parts.size() != 2) {
        return std::nullopt;
    }
    const std::optional<double> x = parse_finite(parts[0]);
    const std::optional<double> z = parse_finite(parts[1]);
    if (!x || !z || std::abs(*x) > max_point_m || std::abs(*z) > max_point_m) {
        return std::nullopt;
    }
    return PointXz{*x, *z};
}

Check point_xz(std::optional<PointXz>& into) {
    return checked(
        [&into](std::string_view text) -> std::string {
            into = parse_point_xz(text);
            return into ? "" : "is not a point";
        },
        fmt::format("X,Z as two numbers in [-{0}, {0}] metres, e.g. 120,-35", max_point_m), "X,Z (m)");
}

/// What a method is, for messages: "the built-in method rk4", "the library tableau ralston4", "the
/// tableau file F".
std::string method_source(const AnyMethod& m) {
    if (const auto* t = std::get_if<TableauRk>(&m)) {
        return t->file().empty() ? fmt::format("the library tableau {}", t->name())
                                 : fmt::format("the tableau file {}", t->file());
    }
    return fmt::format("the built-in method {}", info(m).name);
}

Check method_list(std::vector<AnyMethod>& into) {
    return method_checked(
        [&into](std::string_view text, std::string& file_problem) -> std::string {
            if (text == "all") {
                into = all_methods();
                return {};
            }
            std::vector<AnyMethod> methods;
            for (std::string_view name : split(text, ',')) {
                const std::optional<AnyMethod> m = find_method(name, file_problem);
                if (!m) {
                    return fmt::format("names {}, which is not a method", shown(name));
                }
                // By the name runs report (a tableau file's includes its path): every tableau is the
                // same alternative of AnyMethod.
                const auto seen = std::find_if(methods.begin(), methods.end(), [&](const AnyMethod& earlier) {
                    return info(earlier).name == info(*m).name;
                });
                if (seen != methods.end()) {
                    return fmt::format("names {} twice: items {} and {} are both {}", shown(name),
                                       seen - methods.begin() + 1, methods.size() + 1, method_source(*m));
                }
                methods.push_back(*m);
            }
            into = std::move(methods);
            return {};
        },
        "all, or distinct names from: " + methods_allowed(method_names()), "all|NAME,NAME,...");
}

namespace {
/// A positive quantity a list or a log-spaced range gives several of: the steps, the tolerances.
struct Quantity {
    const char* one;          ///< "step"
    const char* many;         ///< "steps"
    double lo;                ///< the smallest allowed: 0 itself excluded, any other included
    double hi;                ///< the largest allowed
    const char* unit;         ///< " s", or ""
    const char* example;      ///< of a list
    const char* range_sample; ///< of a range
    const char* list_name;    ///< the list's value name
};
constexpr Quantity steps_q{"step", "steps",         0.0,           max_step_s,
                           " s",   "0.01,0.05,0.1", "1e-4:0.1:13", "DT,DT,..."};
constexpr Quantity tolerances_q{"tolerance", "tolerances",     min_rtol,       1.0,
                                "",          "1e-3,1e-6,1e-9", "1e-10:1e-3:8", "R,R,..."};

std::string interval_text(const Quantity& q) {
    return q.lo == 0.0 ? fmt::format("(0, {}]{}", q.hi, q.unit)
                       : fmt::format("[{}, {}]{}", q.lo, q.hi, q.unit);
}

Check distinct_list(std::vector<double>& into, const Quantity& q) {
    return checked(
        [&into, &q](std::string_view text) -> std::string {
            std::vector<double> values;
            for (std::string_view item : split(text, ',')) {
                const std::optional<double> v = parse_finite(item);
                if (!v || *v <= 0.0 || *v < q.lo || *v > q.hi) {
                    return fmt::format("has {}, which is not a {} in {}", shown(item), q.one,
                                       interval_text(q));
                }
                if (std::find(values.begin(), values.end(), *v) != values.end()) {
                    return fmt::format("lists {} twice", shown(item));
                }
                values.push_back(*v);
            }
            into = std::move(values);
            return {};
        },
        fmt::format("distinct {} in {}, e.g. {}", q.many, interval_text(q), q.example), q.list_name);
}

Check log_range(std::vector<double>& into, const Quantity& q) {
    return checked(
        [&into, &q](std::string_view text) -> std::string {
            Grid g;
            const std::string problem = grid_problem(text, max_dt_range, &g);
            if (!problem.empty()) {
                return problem;
            }
            if (g.lo <= 0.0 || g.lo < q.lo) {
                return q.lo == 0.0 ? "needs 0 < LO" : fmt::format("needs LO >= {}", q.lo);
            }
            if (g.hi > q.hi) {
                return fmt::format("needs HI <= {}{}", q.hi, q.unit);
            }
            into = grid_values(g, true);
            return {};
        },
        fmt::format("LO:HI:N, N in [2, {}] {} log-spaced from LO to HI, {} LO < HI <= {}{}, e.g. {}",
                    max_dt_range, q.many, q.lo == 0.0 ? "0 <" : fmt::format("{} <=", q.lo), q.hi, q.unit,
                    q.range_sample),
        "LO:HI:N");
}
} // namespace

Check dt_list(std::vector<double>& into) {
    return distinct_list(into, steps_q);
}

Check tolerance_list(std::vector<double>& into) {
    return distinct_list(into, tolerances_q);
}

double to_12_digits(double v) {
    return std::strtod(fmt::format("{:.12g}", v).c_str(), nullptr);
}

Check dt_range(std::vector<double>& into) {
    return log_range(into, steps_q);
}

Check tolerance_range(std::vector<double>& into) {
    return log_range(into, tolerances_q);
}

namespace {
/// Problem of a linear grid's text; without one, its values are stored in `into`.
std::string linear_grid_problem(std::string_view text, std::vector<double>& into) {
    Grid g;
    std::string problem = grid_problem(text, max_linear_grid, &g);
    if (problem.empty()) {
        into = grid_values(g, false);
    }
    return problem;
}
} // namespace

Check linear_grid(std::vector<double>& into) {
    return checked([&into](std::string_view text) { return linear_grid_problem(text, into); },
                   fmt::format("LO:HI:N, N in [2, {}] values from LO to HI, e.g. -5:1:121", max_linear_grid),
                   "LO:HI:N");
}

std::vector<double> linear_grid_values(std::string_view text) {
    std::vector<double> values;
    [[maybe_unused]] const std::string problem = linear_grid_problem(text, values);
    assert(problem.empty());
    return values;
}

namespace {
/// Problem of a sweep flag's text (a value, a list, LO:HI:N or LO:HI:N:log); without one, its values are
/// stored in `into`.
std::string value_list_problem(std::string_view text, const Interval& allowed, std::vector<double>& into) {
    std::vector<double> values;
    if (text.find(':') != std::string_view::npos) {
        std::string_view range = text;
        bool log = false;
        if (range.size() > 4 && range.substr(range.size() - 4) == ":log") {
            log = true;
            range.remove_suffix(4);
        }
        Grid g;
        const std::string problem = grid_problem(range, max_linear_grid, &g);
        if (!problem.empty()) {
            return problem == "is not LO:HI:N" ? "is not LO:HI:N or LO:HI:N:log" : problem;
        }
        if (log && g.lo <= 0.0) {
            return "needs 0 < LO (log-spaced)";
        }
        if (!inside(allowed, g.lo) || !inside(allowed, g.hi)) {
            return fmt::format("reaches beyond {}", describe(allowed));
        }
        values = grid_values(g, log);
    } else {
        for (std::string_view item : split(text, ',')) {
            const std::optional<double> v = parse_finite(item);
            if (!v) {
                return fmt::format("has {}, which is not a finite number", shown(item));
            }
            if (!inside(allowed, *v)) {
                return fmt::format("has {}, which is out of range", shown(item));
            }
            if (std::find(values.begin(), values.end(), *v) != values.end()) {
                return fmt::format("lists {} twice", shown(item));
            }
            values.push_back(*v);
        }
    }
    into = std::move(values);
    return {};
}
} // namespace

Check value_list(Interval allowed, std::vector<double>& into) {
    const std::string what =
        fmt::format("a value, distinct values V,V,... or a range LO:HI:N (evenly spaced) "
                    "or LO:HI:N:log (log-spaced), N in [2, {}], each {}",
                    max_linear_grid, describe(allowed));
    return checked(
        [allowed, &into](std::string_view text) { return value_list_problem(text, allowed, into); }, what,
        fmt::format("V|V,V,...|LO:HI:N[:log] ({})", describe(allowed)));
}

Check chunk_of(std::array<std::int64_t, 2>& into) {
    return checked(
        [&into](std::string_view text) -> std::string {
            const std::vector<std::string_view> parts = split(text, '/');
            if (parts.size() != 2) {
                return "is not K/N";
            }
            const std::optional<long long> k = parse_whole(parts[0]);
            const std::optional<long long> n = parse_whole(parts[1]);
            if (!k || !n || *k < 1 || *n > 1'000'000 || *k > *n) {
                return "is not K/N with 1 <= K <= N <= 1000000";
            }
            into = {*k, *n};
            return {};
        },
        "K/N, whole numbers with 1 <= K <= N <= 1000000, e.g. 3/16", "K/N");
}

Check summary_path() {
    return checked(
        [](std::string_view text) -> std::string {
            return is_summary_path(text) ? "" : "has no known format";
        },
        "a path ending in .json or .csv, or - (stdout, as JSON)", "PATH.json|PATH.csv|-");
}

} // namespace odesim::cli
