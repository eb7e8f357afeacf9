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

/// A summary's key: text that outlives the summary (a literal, or a table's static name), held as a view.
/// A sweep builds two summaries a row, and a key copied into a string of its own cost an allocation for
/// every name longer than 15 characters. A std::string would dangle, and is refused at compile time.
struct SummaryKey {
    std::string_view text;
    constexpr SummaryKey(const char* key) : text(key) {}
    constexpr SummaryKey(std::string_view key) : text(key) {}
    SummaryKey(const std::string&) = delete;
};

/// Keys in the order they were added; keys carry SI units in their names.
class Summary {
public:
    using Field = std::pair<std::string_view, SummaryValue>;

    /// Room for a run's fields from the start (a cannon run's summary has 33, a sweep row 21 or 22): one
    /// allocation, not one for each doubling of the vector, in a sweep that builds two summaries a row.
    Summary() { fields_.reserve(40); }
    void add(SummaryKey key, SummaryValue value) { fields_.emplace_back(key.text, std::move(value)); }
    /// A double that is not finite is stored as missing: no summary ever shows NaN or Inf.
    void add(SummaryKey key, double value);
    void add(SummaryKey key, std::int64_t value) { add(key, SummaryValue(value)); }
    void add(SummaryKey key, bool value) { add(key, SummaryValue(value)); }
    void add(SummaryKey key, const char* value) { add(key, SummaryValue(std::string(value))); }
    /// A value that may not exist for this run: missing when empty.
    template <class T>
    void add(SummaryKey key, const std::optional<T>& value) {
        value ? add(key, *value) : add(key, SummaryValue{});
    }

    const std::vector<Field>& fields() const { return fields_; }
    const SummaryValue* find(std::string_view key) const;

private:
    std::vector<Field> fields_;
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
