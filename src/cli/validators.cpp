// Flag validators.
#include "cli/validators.hpp"

#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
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

CLI::Validator number_in(Interval allowed) {
    return CLI::Validator(
        [allowed](std::string& text) -> std::string {
            const std::optional<double> v = parse_finite(text);
            const bool inside = v &&
                                (!allowed.lo || (allowed.lo_open ? *v > *allowed.lo : *v >= *allowed.lo)) &&
                                (!allowed.hi || (allowed.hi_open ? *v < *allowed.hi : *v <= *allowed.hi));
            if (inside) {
                return {};
            }
            return fmt::format("{} is {}; allowed: {}", shown(text),
                               v ? "out of range" : "not a finite number", describe(allowed));
        },
        describe(allowed));
}

CLI::Validator integer_at_least(long long min) {
    return CLI::Validator(
        [min](std::string& text) -> std::string {
            long long value = 0;
            const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
            const bool whole = !text.empty() && ec == std::errc() && end == text.data() + text.size();
            if (whole && value >= min) {
                return {};
            }
            return fmt::format("{} is {}; allowed: a whole number >= {}", shown(text),
                               whole ? "out of range" : "not a whole number", min);
        },
        fmt::format("a whole number >= {}", min));
}

CLI::Validator method_name() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (method_by_name(text)) {
                return {};
            }
            return fmt::format("{} is not a method; allowed: {}", shown(text), method_names());
        },
        "one of: " + method_names());
}

std::optional<std::array<double, 2>> parse_point_xz(std::string_view text) {
    const std::size_t comma = text.find(',');
    if (comma == std::string_view::npos) {
        return std::nullopt;
    }
    const std::optional<double> x = parse_finite(text.substr(0, comma));
    const std::optional<double> z = parse_finite(text.substr(comma + 1));
    if (!x || !z) {
        return std::nullopt;
    }
    return std::array<double, 2>{*x, *z};
}

CLI::Validator point_xz() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (parse_point_xz(text)) {
                return {};
            }
            return fmt::format(
                "{} is not a point; allowed: X,Z as two finite numbers in metres, e.g. 120,-35", shown(text));
        },
        "X,Z (m)");
}

namespace {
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

/// The list's problem, or "" when it is a list of distinct method names.
std::string method_list_problem(std::string_view text) {
    if (text == "all") {
        return {};
    }
    const std::vector<std::string_view> names = split(text, ',');
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!method_by_name(names[i])) {
            return fmt::format("{} is not a method", shown(names[i]));
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (names[j] == names[i]) {
                return fmt::format("{} is listed twice", shown(names[i]));
            }
        }
    }
    return {};
}

std::string dt_list_problem(std::string_view text) {
    const std::vector<std::string_view> items = split(text, ',');
    std::vector<double> seen;
    for (std::string_view item : items) {
        const std::optional<double> v = parse_finite(item);
        if (!v || *v <= 0.0) {
            return fmt::format("{} is not a finite step > 0", shown(item));
        }
        if (std::find(seen.begin(), seen.end(), *v) != seen.end()) {
            return fmt::format("{} is listed twice", shown(item));
        }
        seen.push_back(*v);
    }
    return {};
}

/// LO:HI:N with finite LO < HI and a whole N; the problem, or "".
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
    long long n = 0;
    const auto [end, ec] = std::from_chars(parts[2].data(), parts[2].data() + parts[2].size(), n);
    if (!lo || !hi || ec != std::errc() || end != parts[2].data() + parts[2].size() || parts[2].empty()) {
        return "is not LO:HI:N with two finite numbers and a whole number";
    }
    if (!(*lo < *hi)) {
        return "needs LO < HI";
    }
    if (n < 2 || n > max_n) {
        return fmt::format("needs N in [2, {}]", max_n);
    }
    if (grid != nullptr) {
        *grid = {*lo, *hi, n};
    }
    return {};
}

std::string dt_range_problem(std::string_view text) {
    Grid g;
    const std::string problem = grid_problem(text, 10000, &g);
    if (!problem.empty()) {
        return problem;
    }
    return g.lo > 0.0 ? std::string() : std::string("needs 0 < LO");
}
} // namespace

CLI::Validator method_list() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::string problem = method_list_problem(text);
            return problem.empty() ? problem
                                   : fmt::format("{}: {}; allowed: all, or distinct names from: {}",
                                                 shown(text), problem, method_names());
        },
        "all|NAME,NAME,...");
}

std::vector<std::string> parse_method_list(std::string_view text) {
    std::vector<std::string> out;
    if (text == "all") {
        for (const MethodInfo& m : method_infos) {
            out.emplace_back(m.name);
        }
        return out;
    }
    for (std::string_view name : split(text, ',')) {
        out.emplace_back(name);
    }
    return out;
}

CLI::Validator dt_list() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::string problem = dt_list_problem(text);
            return problem.empty()
                       ? problem
                       : fmt::format("{}: {}; allowed: distinct finite steps > 0 (s), e.g. 0.01,0.05,0.1",
                                     shown(text), problem);
        },
        "DT,DT,...");
}

std::vector<double> parse_dt_list(std::string_view text) {
    std::vector<double> out;
    for (std::string_view item : split(text, ',')) {
        out.push_back(*parse_finite(item));
    }
    return out;
}

CLI::Validator dt_range() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::string problem = dt_range_problem(text);
            return problem.empty()
                       ? problem
                       : fmt::format(
                             "{} {}; allowed: LO:HI:N, N in [2, 10000] steps log-spaced from LO to HI, "
                             "0 < LO < HI, e.g. 1e-4:0.1:13",
                             shown(text), problem);
        },
        "LO:HI:N");
}

std::vector<double> parse_dt_range(std::string_view text) {
    Grid g;
    grid_problem(text, 10000, &g);
    std::vector<double> out;
    for (long long i = 0; i < g.n; ++i) {
        // dt_i = LO·(HI/LO)^(i/(N-1)), ends exact
        const double f = static_cast<double>(i) / static_cast<double>(g.n - 1);
        out.push_back(i == 0 ? g.lo : i == g.n - 1 ? g.hi : g.lo * std::pow(g.hi / g.lo, f));
    }
    return out;
}

CLI::Validator linear_grid() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            const std::string problem = grid_problem(text, 2000);
            return problem.empty()
                       ? problem
                       : fmt::format("{} {}; allowed: LO:HI:N, N in [2, 2000] values from LO to HI, "
                                     "e.g. -5:1:121",
                                     shown(text), problem);
        },
        "LO:HI:N");
}

std::vector<double> parse_linear_grid(std::string_view text) {
    Grid g;
    grid_problem(text, 2000, &g);
    std::vector<double> out;
    for (long long i = 0; i < g.n; ++i) {
        out.push_back(g.lo + (g.hi - g.lo) * static_cast<double>(i) / static_cast<double>(g.n - 1));
    }
    return out;
}

CLI::Validator summary_path() {
    return CLI::Validator(
        [](std::string& text) -> std::string {
            if (is_summary_path(text)) {
                return {};
            }
            return fmt::format("{} has no known format; allowed: a path ending in .json or .csv",
                               shown(text));
        },
        "PATH.json|PATH.csv");
}

} // namespace odesim::cli
