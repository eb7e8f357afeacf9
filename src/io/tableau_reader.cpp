// odesim-tableau, the helper program that reads tableau files for odesim (io/tableau_reader.h says what
// it is asked and how it answers), so that odesim links neither toml++ nor muParser: odesim runs it the
// first time it reads a tableau (a file, or the library's compiled-in text) and every other run starts
// without either. io/tableau_file.cpp runs it; src/README.md says where it is looked for.
#include "io/tableau_reader.h"

#include "io/tableau_file.hpp"

#include <fmt/format.h>
#include <muParserBase.h>
#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace odesim {
namespace {

double add(double x, double y) {
    return x + y;
}
double subtract(double x, double y) {
    return x - y;
}
double multiply(double x, double y) {
    return x * y;
}
double divide(double x, double y) {
    return x / y;
}
double negate(double x) {
    return -x;
}
double identity(double x) {
    return x;
}
double square_root(double x) {
    return std::sqrt(x);
}

/// A number at the start of `text` (digits first: signs are the infix operators), as muParser asks a
/// value recogniser: its value and length, or 0 when there is none.
int read_number(const mu::char_type* text, int* pos, double* value) {
    const char* start = text; // muParser passes the text from the current position
    if (!((*start >= '0' && *start <= '9') || *start == '.')) {
        return 0;
    }
    const char* end = start + std::strlen(start);
    const auto [ptr, ec] = std::from_chars(start, end, *value);
    if (ec == std::errc::result_out_of_range) {
        *value = std::strtod(std::string(start, ptr).c_str(), nullptr); // ±HUGE_VAL (refused later) or 0
    } else if (ec != std::errc() || ptr == start) {
        return 0;
    }
    *pos += static_cast<int>(ptr - start);
    return 1;
}

/// muParser with the grammar a coefficient may use and nothing more: numbers, + - * / (and signs),
/// parentheses and sqrt. (mu::Parser would add variables, constants, ^, logic and twenty functions.)
class CoefficientParser final : public mu::ParserBase {
public:
    CoefficientParser() {
        EnableBuiltInOprt(false);
        AddValIdent(read_number);
        InitCharSets();
        InitFun();
        InitConst();
        InitOprt();
    }

private:
    void InitCharSets() override {
        DefineNameChars("abcdefghijklmnopqrstuvwxyz");
        DefineOprtChars("+-*/");
        DefineInfixOprtChars("+-");
    }
    void InitFun() override { DefineFun("sqrt", square_root); }
    void InitConst() override {}
    void InitOprt() override {
        DefineOprt("+", add, mu::prADD_SUB);
        DefineOprt("-", subtract, mu::prADD_SUB);
        DefineOprt("*", multiply, mu::prMUL_DIV);
        DefineOprt("/", divide, mu::prMUL_DIV);
        DefineInfixOprt("-", negate);
        DefineInfixOprt("+", identity);
    }
};

/// The value of `expression`, or the reason it has none, as evaluate_coefficient (io/tableau_file.hpp)
/// returns it.
bool evaluate(const std::string& expression, double* value, std::string* problem) {
    // muParser keeps its ternary operator ?: whatever is disabled; nothing else outside these characters
    // could be valid either.
    const std::size_t bad = expression.find_first_not_of("0123456789.eE+-*/() \tsqrt");
    if (bad != std::string::npos) {
        char text[64]; // (snprintf: g++ 12 warns, wrongly, of overlap in the std::string concatenation)
        std::snprintf(text, sizeof text, "'%c' at position %zu", expression[bad], bad);
        *problem = text;
        return false;
    }
    try {
        CoefficientParser parser;
        parser.SetExpr(expression);
        *value = parser.Eval();
        if (parser.GetNumResults() != 1) {
            char text[64];
            std::snprintf(text, sizeof text, "%d values separated by commas", parser.GetNumResults());
            *problem = text;
            return false;
        }
        return true;
    } catch (const mu::ParserError& e) {
        std::string message = e.GetMsg(); // "Unexpected token ... at position 3."
        while (!message.empty() && (message.back() == '.' || message.back() == ' ')) {
            message.pop_back();
        }
        *problem = message;
        return false;
    }
}

std::string_view type_name(const toml::node& node) {
    switch (node.type()) {
    case toml::node_type::table:
        return "table";
    case toml::node_type::array:
        return "array";
    case toml::node_type::string:
        return "string";
    case toml::node_type::integer:
        return "integer";
    case toml::node_type::floating_point:
        return "float";
    case toml::node_type::boolean:
        return "boolean";
    case toml::node_type::date:
        return "date";
    case toml::node_type::time:
        return "time";
    case toml::node_type::date_time:
        return "date-time";
    case toml::node_type::none:
        break;
    }
    return "value";
}

/// "FILE: KEY: PROBLEM"; the reader's every refusal.
[[noreturn]] void refuse(const std::string& source, std::string_view key, std::string_view problem) {
    throw TableauFileError(fmt::format("{}: {}: {}", source, key, problem));
}

/// The value of a coefficient node: a TOML number, or a string of arithmetic.
double coefficient(const toml::node& node, const std::string& source, const std::string& key) {
    double value = 0.0;
    if (const auto* text = node.as_string()) {
        std::string problem;
        if (!evaluate(text->get(), &value, &problem)) {
            refuse(source, key,
                   fmt::format("'{}': {}; allowed: a number, or arithmetic of numbers with "
                               "+ - * /, parentheses and sqrt",
                               text->get(), problem));
        }
    } else if (const auto* integer = node.as_integer()) {
        value = static_cast<double>(integer->get());
    } else if (const auto* floating = node.as_floating_point()) {
        value = floating->get();
    } else {
        refuse(source, key,
               fmt::format("a TOML {}; allowed: a number, or a string of arithmetic (\"1/3\")",
                           type_name(node)));
    }
    if (!std::isfinite(value)) {
        const auto* text = node.as_string();
        refuse(source, key,
               text != nullptr ? fmt::format("'{}' is {}; allowed: a finite number", text->get(), value)
                               : fmt::format("{}; allowed: a finite number", value));
    }
    return value;
}

const toml::array& array_of(const toml::node& node, const std::string& source, const std::string& key,
                            std::string_view allowed) {
    const auto* array = node.as_array();
    if (array == nullptr) {
        refuse(source, key, fmt::format("a TOML {}; allowed: {}", type_name(node), allowed));
    }
    return *array;
}

/// A vector of s coefficients (b, c).
Eigen::VectorXd vector_of(const toml::node& node, const std::string& source, const std::string& key, int s) {
    const toml::array& array = array_of(node, source, key, fmt::format("an array of {} coefficients", s));
    if (static_cast<int>(array.size()) != s) {
        refuse(source, key,
               fmt::format("{} coefficients; allowed: {} (s, the length of b)", array.size(), s));
    }
    Eigen::VectorXd v(s);
    for (int i = 0; i < s; ++i) {
        v(i) =
            coefficient(*array.get(static_cast<std::size_t>(i)), source, fmt::format("{}[{}]", key, i + 1));
    }
    return v;
}

bool is_name_char(char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '-' ||
           ch == '_' || ch == '.';
}

std::string name_of(const toml::node& node, const std::string& source) {
    const auto* text = node.as_string();
    if (text == nullptr) {
        refuse(source, "tableau.name", fmt::format("a TOML {}; allowed: a string", type_name(node)));
    }
    const std::string& name = text->get();
    const bool chars_ok = !name.empty() && name.size() <= 64 && name.front() != '-' && name.front() != '.' &&
                          std::all_of(name.begin(), name.end(), is_name_char);
    const bool toml_suffix = name.size() >= 5 && name.compare(name.size() - 5, 5, ".toml") == 0;
    if (!chars_ok || toml_suffix) {
        refuse(source, "tableau.name",
               fmt::format("'{}'; allowed: 1 to 64 letters, digits, '-', '_' or '.', starting with a letter "
                           "or digit, not ending in .toml",
                           name));
    }
    return name;
}

std::string summary_of(const toml::node& node, const std::string& source) {
    const auto* text = node.as_string();
    if (text == nullptr) {
        refuse(source, "tableau.summary", fmt::format("a TOML {}; allowed: a string", type_name(node)));
    }
    const std::string& summary = text->get();
    for (const char ch : summary) {
        if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == '"') {
            refuse(source, "tableau.summary",
                   "a control character or '\"' in it; allowed: one line of text without double quotes");
        }
    }
    return summary;
}

/// The file's [tableau] table, parsed: refused unless it is TOML with that one table, of known keys,
/// giving name, a and b.
toml::table tableau_table(std::string_view text, const std::string& source) {
    toml::table root;
    try {
        root = toml::parse(text, source);
    } catch (const toml::parse_error& e) {
        const auto& where = e.source().begin;
        refuse(source, fmt::format("line {}, column {}", where.line, where.column),
               fmt::format("not TOML: {}", e.description()));
    }
    for (const auto& [key, node] : root) {
        if (key.str() != "tableau") {
            refuse(source, key.str(), "unknown key; allowed: the table [tableau] only");
        }
    }
    const toml::table* table = root["tableau"].as_table();
    if (table == nullptr) {
        refuse(source, "[tableau]",
               root.contains("tableau") ? "not a table; allowed: [tableau] with name, a and b"
                                        : "missing; allowed: a table [tableau] with name, a and b");
    }
    for (const auto& [key, node] : *table) {
        static constexpr std::string_view known[] = {"name", "summary", "a", "b", "b_hat", "c", "order"};
        if (std::find(std::begin(known), std::end(known), key.str()) == std::end(known)) {
            refuse(source, fmt::format("tableau.{}", key.str()),
                   "unknown key; allowed: name, summary, a, b, b_hat, c, order");
        }
    }
    for (const char* required : {"name", "a", "b"}) {
        if (!table->contains(required)) {
            refuse(source, fmt::format("tableau.{}", required),
                   "missing; allowed: a file giving name, a and b");
        }
    }
    return *table;
}

/// b, the weights: 1 to max_tableau_stages coefficients.
Eigen::VectorXd weights_of(const toml::node& node, const std::string& source) {
    const toml::array& b = array_of(node, source, "tableau.b", "an array of s coefficients");
    const int s = static_cast<int>(b.size());
    if (s < 1 || s > max_tableau_stages) {
        refuse(source, "tableau.b",
               fmt::format("{} stages; allowed: 1 to {} (s, the length of b)", s, max_tableau_stages));
    }
    return vector_of(node, source, "tableau.b", s);
}

/// a, s rows of s coefficients.
Eigen::MatrixXd matrix_of(const toml::node& node, const std::string& source, int s) {
    const toml::array& rows =
        array_of(node, source, "tableau.a", fmt::format("an array of {} rows of {} coefficients", s, s));
    if (static_cast<int>(rows.size()) != s) {
        refuse(source, "tableau.a",
               fmt::format("{} rows; allowed: {} (a is s × s, s = {} the length of b)", rows.size(), s, s));
    }
    Eigen::MatrixXd a(s, s);
    for (int i = 0; i < s; ++i) {
        const std::string row_key = fmt::format("tableau.a[{}]", i + 1);
        const toml::array& row = array_of(*rows.get(static_cast<std::size_t>(i)), source, row_key,
                                          fmt::format("a row of {} coefficients", s));
        if (static_cast<int>(row.size()) != s) {
            refuse(source, row_key,
                   fmt::format("{} coefficients; allowed: {} (a is s × s, s = {} the length of b)",
                               row.size(), s, s));
        }
        for (int j = 0; j < s; ++j) {
            a(i, j) = coefficient(*row.get(static_cast<std::size_t>(j)), source,
                                  fmt::format("{}[{}]", row_key, j + 1));
        }
    }
    return a;
}

/// c as the file gives it, which must be a's row sums.
Eigen::VectorXd nodes_of(const toml::node& node, const std::string& source, const Eigen::MatrixXd& a) {
    // The scenes are autonomous: a stage's time is never read, and the method a run takes is the one whose
    // c is A's row sums. A c that says otherwise would have the analysis (the order conditions) judge
    // another method than the one run, so it is refused, to a few ulps of each row's size.
    const Eigen::VectorXd sums = a.rowwise().sum();
    const Eigen::VectorXd given = vector_of(node, source, "tableau.c", static_cast<int>(a.rows()));
    for (int i = 0; i < given.size(); ++i) {
        const double size = a.row(i).cwiseAbs().sum();
        if (std::abs(given(i) - sums(i)) >
            16.0 * std::numeric_limits<double>::epsilon() * std::max(size, 1.0)) {
            refuse(source, fmt::format("tableau.c[{}]", i + 1),
                   fmt::format("{} is not the sum of row {} of a, {}; allowed: c = the row sums of a (the "
                               "scenes are autonomous: a stage's time is that sum), or no c key",
                               given(i), i + 1, sums(i)));
        }
    }
    return given;
}

/// b̂, a pair's embedded weights: s coefficients that are not b's.
Eigen::VectorXd embedded_weights_of(const toml::node& node, const std::string& source,
                                    const Eigen::VectorXd& b) {
    Eigen::VectorXd b_hat = vector_of(node, source, "tableau.b_hat", static_cast<int>(b.size()));
    if (b_hat == b) {
        refuse(source, "tableau.b_hat",
               "the same weights as b, which would estimate every error as 0; allowed: the embedded "
               "method's weights, which differ from b");
    }
    return b_hat;
}

/// The order the file declares, which the conditions must confirm.
int order_of(const toml::node& node, const std::string& source) {
    const auto* integer = node.as_integer();
    if (integer == nullptr || integer->get() < 1 || integer->get() > 100) {
        refuse(source, "tableau.order",
               fmt::format("{}; allowed: a whole number >= 1 (the order the conditions must confirm)",
                           integer != nullptr ? fmt::to_string(integer->get())
                                              : fmt::format("a TOML {}", type_name(node))));
    }
    return static_cast<int>(integer->get());
}

TableauFile parse(std::string_view text, const std::string& source) {
    const toml::table table = tableau_table(text, source);
    TableauFile file;
    Tableau& t = file.tableau;
    t.name = name_of(*table.get("name"), source);
    if (const toml::node* summary = table.get("summary")) {
        t.summary = summary_of(*summary, source);
    }
    t.b = weights_of(*table.get("b"), source);
    t.a = matrix_of(*table.get("a"), source, static_cast<int>(t.b.size()));
    const toml::node* c = table.get("c");
    t.c = c != nullptr ? nodes_of(*c, source, t.a) : Eigen::VectorXd(t.a.rowwise().sum());
    if (const toml::node* b_hat = table.get("b_hat")) {
        t.b_hat = embedded_weights_of(*b_hat, source, t.b);
    }
    if (const toml::node* order = table.get("order")) {
        file.declared_order = order_of(*order, source);
    }
    return file;
}

} // namespace
} // namespace odesim

namespace {

using namespace odesim;
using namespace odesim::tableau_reader;

/// One file's answer: its record, then its name, summary and refusal.
void answer_read(std::string& out, std::string_view source, std::string_view text) {
    static_assert(max_stages == max_tableau_stages);
    TableauRecord record{};
    std::string name, summary, error;
    try {
        const TableauFile file = parse(text, std::string(source));
        const Tableau& t = file.tableau;
        const int s = t.stages();
        record.ok = 1;
        record.stages = s;
        for (int i = 0; i < s; ++i) {
            for (int j = 0; j < s; ++j) {
                record.a[i * s + j] = t.a(i, j);
            }
            record.b[i] = t.b(i);
            record.c[i] = t.c(i);
            record.b_hat[i] = t.is_pair() ? t.b_hat(i) : 0.0;
        }
        record.has_b_hat = t.is_pair() ? 1 : 0;
        record.has_order = file.declared_order ? 1 : 0;
        record.order = file.declared_order.value_or(0);
        name = t.name;
        summary = t.summary;
    } catch (const std::exception& e) {
        record = TableauRecord{};
        error = e.what();
    } catch (...) {
        record = TableauRecord{};
        error = std::string(source) + ": the tableau reader failed";
    }
    write_record(out, record);
    write_frame(out, name);
    write_frame(out, summary);
    write_frame(out, error);
}

/// One coefficient's answer: its record, then the problem.
void answer_evaluate(std::string& out, std::string_view expression) {
    CoefficientRecord record{};
    std::string problem;
    try {
        double value = 0.0;
        if (evaluate(std::string(expression), &value, &problem)) {
            record.ok = 1;
            record.value = value;
        }
    } catch (const std::exception& e) {
        problem = e.what();
    } catch (...) {
        problem = "the coefficient reader failed";
    }
    write_record(out, record);
    write_frame(out, problem);
}

} // namespace

int main(int argc, char** argv) {
    const std::string_view command = argc == 2 ? argv[1] : "";
    if (command != "read" && command != "evaluate") {
        std::fprintf(stderr, "odesim-tableau: odesim's tableau reader; usage: odesim-tableau read|evaluate "
                             "(frames on stdin: io/tableau_reader.h)\n");
        return 2;
    }
    std::string in;
    char chunk[1 << 16];
    for (std::size_t n; (n = std::fread(chunk, 1, sizeof chunk, stdin)) > 0;) {
        in.append(chunk, n);
    }
    std::string out;
    std::size_t pos = 0;
    while (pos < in.size()) {
        const std::optional<std::string_view> first = read_frame(in, pos);
        if (!first) {
            return 2;
        }
        if (command == "evaluate") {
            answer_evaluate(out, *first);
            continue;
        }
        const std::optional<std::string_view> text = read_frame(in, pos);
        if (!text) {
            return 2;
        }
        answer_read(out, *first, *text);
    }
    return std::fwrite(out.data(), 1, out.size(), stdout) == out.size() && std::fflush(stdout) == 0 ? 0 : 2;
}
