// Flag validators.
#include "cli/validators.hpp"

#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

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
