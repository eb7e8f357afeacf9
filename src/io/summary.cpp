// Run summaries as text, JSON and CSV.
#include "io/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <iterator>

namespace odesim {

void Summary::add(SummaryKey key, double value) {
    add(key, std::isfinite(value) ? SummaryValue(value) : SummaryValue());
}

const SummaryValue* Summary::find(std::string_view key) const {
    for (const auto& [k, v] : fields_) {
        if (k == key) {
            return &v;
        }
    }
    return nullptr;
}

namespace {

struct Formatted {
    std::string text;
    bool is_string;
    bool missing;
};

std::string json_string(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (static_cast<unsigned char>(c) < 0x20) {
            out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        } else {
            out += c;
        }
    }
    return out + "\"";
}

/// A CSV cell appended to `out`: as it is, or quoted (quotes doubled) when it holds a comma, a quote or a
/// newline.
void append_csv_cell(std::string& out, std::string_view s) {
    if (s.find_first_of(",\"\n") == std::string_view::npos) {
        out.append(s);
        return;
    }
    out += '"';
    for (char c : s) {
        if (c == '"') {
            out += '"';
        }
        out += c;
    }
    out += '"';
}

/// A number in fmt's shortest round-trip form appended to `out`, through a buffer on the stack (the longest
/// double, "-2.2250738585072014e-308", and int64 are at most 24 characters): fmt writing through a
/// back_inserter into the string itself goes through a buffer of its own and cost about as much again.
template <class T>
void append_number(std::string& out, T value) {
    std::array<char, 32> text;
    const char* end = fmt::format_to(text.data(), "{}", value);
    out.append(text.data(), static_cast<std::size_t>(end - text.data()));
}

/// A value's text appended to `out`: a string as it is, numbers in shortest round-trip form, nothing for a
/// missing value. What every format writes, before its own quoting.
void append_text(std::string& out, const SummaryValue& v) {
    if (const auto* s = std::get_if<std::string>(&v)) {
        out.append(*s);
    } else if (const auto* d = std::get_if<double>(&v)) {
        assert(std::isfinite(*d));
        append_number(out, *d);
    } else if (const auto* b = std::get_if<bool>(&v)) {
        out += *b ? "true" : "false";
    } else if (const auto* i = std::get_if<std::int64_t>(&v)) {
        append_number(out, *i);
    }
}

Formatted format_value(const SummaryValue& v) {
    std::string text;
    append_text(text, v);
    return {std::move(text), std::holds_alternative<std::string>(v),
            std::holds_alternative<std::monostate>(v)};
}

/// A value's CSV cell appended to `out`, in place: a string quoted when it must be; numbers and booleans
/// never need it.
void append_csv_value(std::string& out, const SummaryValue& v) {
    if (const auto* s = std::get_if<std::string>(&v)) {
        append_csv_cell(out, *s);
    } else {
        append_text(out, v);
    }
}

/// One CSV line of the summary's fields, each cell written by cell(out, field).
template <class Cell>
std::string csv_line(const Summary& s, Cell cell) {
    std::string out;
    const char* separator = "";
    for (const auto& field : s.fields()) {
        out += separator;
        cell(out, field);
        separator = ",";
    }
    out += '\n';
    return out;
}

/// The header line: the keys.
std::string csv_header(const Summary& s) {
    return csv_line(s, [](std::string& out, const auto& field) { append_csv_cell(out, field.first); });
}

} // namespace

std::string to_json(const Summary& s) {
    std::string out = "{\n";
    bool first = true;
    for (const auto& [key, value] : s.fields()) {
        const Formatted f = format_value(value);
        out += first ? "  " : ",\n  ";
        out += json_string(key) + ": " + (f.missing ? "null" : f.is_string ? json_string(f.text) : f.text);
        first = false;
    }
    return out + "\n}\n";
}

std::string to_csv(const Summary& s) {
    return csv_header(s) + to_csv_row(s);
}

std::string to_csv_row(const Summary& s) {
    return csv_line(s, [](std::string& out, const auto& field) { append_csv_value(out, field.second); });
}

std::string to_csv_table(const std::vector<Summary>& rows) {
    if (rows.empty()) {
        return {};
    }
    std::string out = to_csv(rows.front());
    for (std::size_t i = 1; i < rows.size(); ++i) {
        assert(csv_header(rows[i]) == out.substr(0, out.find('\n') + 1));
        out += to_csv_row(rows[i]);
    }
    return out;
}

std::string to_text(const Summary& s) {
    std::size_t width = 0;
    for (const auto& field : s.fields()) {
        width = std::max(width, field.first.size());
    }
    std::string out;
    for (const auto& [key, value] : s.fields()) {
        // For people, 6 significant digits; the files keep every digit.
        const auto* d = std::get_if<double>(&value);
        const Formatted f = format_value(value);
        out += fmt::format("  {:<{}}  {}\n", key, width,
                           f.missing      ? std::string("-")
                           : d != nullptr ? fmt::format("{:.6g}", *d)
                                          : f.text);
    }
    return out;
}

namespace {
bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() > suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}
} // namespace

bool is_summary_path(std::string_view path) {
    return path == "-" || ends_with(path, ".json") || ends_with(path, ".csv");
}

std::string format_for_path(const Summary& s, std::string_view path) {
    assert(is_summary_path(path));
    return ends_with(path, ".csv") ? to_csv(s) : to_json(s);
}

} // namespace odesim
