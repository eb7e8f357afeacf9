// Butcher tableau files: a Runge–Kutta method written as TOML, its coefficients as numbers or arithmetic.
//
//   [tableau]
//   name = "ralston"
//   summary = "Ralston's second-order method"
//   a = [["0", "0"], ["2/3", "0"]]
//   b = ["1/4", "3/4"]
//   c = ["0", "2/3"]   # optional; when absent, the row sums of a
//   order = 2          # optional; the caller checks it against the order conditions
//
// The TOML is read by toml++, and a coefficient given as a string is evaluated by muParser with a grammar of
// numbers, + - * /, parentheses and sqrt only, in the helper program odesim-tableau (io/tableau_reader.cpp),
// which odesim runs the first time it reads a tableau file, so that odesim itself links neither library.
#pragma once

#include "core/tableau.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace odesim {

/// A tableau file that cannot be used: the message is one line, "FILE: KEY: problem; allowed: ...".
struct TableauFileError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The most stages a tableau file may have.
inline constexpr int max_tableau_stages = 16;

struct TableauFile {
    Tableau tableau;
    std::optional<int> declared_order; ///< `order`, when the file gives it
};

/// Parses the text of a tableau file; `source` names it in every message. Checks the form: TOML, one
/// [tableau] table with known keys only, a s × s with s = the length of b (1 ≤ s ≤ 16), c of length s,
/// every coefficient finite. Throws TableauFileError.
TableauFile parse_tableau_file(std::string_view text, const std::string& source);

/// Several files' texts parsed at once (one run of the reader): each file's TableauFile, or its refusal.
struct TableauFileText {
    std::string text;
    std::string source;
};
struct TableauFileRead {
    TableauFile file;
    std::optional<std::string> error; ///< the one-line refusal, when the file is refused
};
std::vector<TableauFileRead> parse_tableau_files(const std::vector<TableauFileText>& files);

/// Reads and parses the file at `path` (TableauFileError also when it cannot be read).
TableauFile read_tableau_file(const std::string& path);

/// odesim-tableau cannot be run: odesim is not installed whole. Not the file's fault, so not a
/// TableauFileError; the message is one line.
struct TableauReaderMissing : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Where the reader of tableau files (io/tableau_reader.cpp, the program odesim-tableau) is looked for, in
/// order: the installed reader relative to the executable (ODESIM_READER_FROM_BIN), the executable's own
/// folder (a build tree's odesim), and, for an executable in a folder below the build tree it was built in
/// (the test executables), that tree's.
std::vector<std::filesystem::path> tableau_reader_paths();

/// The value of one coefficient's arithmetic ("1/2 - sqrt(3)/6"), or a one-line reason it has none.
struct Coefficient {
    std::optional<double> value;
    std::string problem;
};
Coefficient evaluate_coefficient(const std::string& expression);

} // namespace odesim
