// Run summaries: flat, ordered key/value records written as text, JSON or one-row CSV.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

namespace odesim {

/// A summary value; std::monostate is a value that does not exist for this run (JSON null, empty CSV cell).
using SummaryValue = std::variant<std::monostate, std::string, double, std::int64_t, bool>;

/// Keys in the order they were added; keys carry SI units in their names.
class Summary {
public:
    /// Room for a run's fields from the start (a cannon run's summary has 33, a sweep row 21 or 22): one
    /// allocation, not one for each doubling of the vector, in a sweep that builds two summaries a row.
    Summary() { fields_.reserve(40); }

    void add(std::string key, SummaryValue value) { fields_.emplace_back(std::move(key), std::move(value)); }
    /// A double that is not finite is stored as missing: no summary ever shows NaN or Inf.
    void add(std::string key, double value);
    void add(std::string key, std::int64_t value) { add(std::move(key), SummaryValue(value)); }
    void add(std::string key, bool value) { add(std::move(key), SummaryValue(value)); }
    void add(std::string key, const char* value) { add(std::move(key), SummaryValue(std::string(value))); }
    /// A value that may not exist for this run: missing when empty.
    template <class T>
    void add(std::string key, const std::optional<T>& value) {
        value ? add(std::move(key), *value) : add(std::move(key), SummaryValue{});
    }

    const std::vector<std::pair<std::string, SummaryValue>>& fields() const { return fields_; }
    const SummaryValue* find(std::string_view key) const;

private:
    std::vector<std::pair<std::string, SummaryValue>> fields_;
};

/// `value` when `exists`, else nothing: for Summary::add of a value that only some runs have.
template <class T>
std::optional<T> only_if(bool exists, T value) {
    return exists ? std::optional<T>(std::move(value)) : std::nullopt;
}

/// One JSON object, one key per line.
std::string to_json(const Summary& s);
/// A header row and one value row.
std::string to_csv(const Summary& s);
/// The value row alone (to_csv without its header line).
std::string to_csv_row(const Summary& s);
/// Aligned "key  value" lines for people, numbers to 6 significant digits.
std::string to_text(const Summary& s);

/// Rows of the same keys as one tidy CSV table: the first row's keys are the header.
std::string to_csv_table(const std::vector<Summary>& rows);

/// The summary in the format the path's extension names (.json or .csv); JSON for "-", stdout.
std::string format_for_path(const Summary& s, std::string_view path);

/// True when the path ends in .json or .csv, or is "-" (stdout, as JSON).
bool is_summary_path(std::string_view path);

} // namespace odesim
