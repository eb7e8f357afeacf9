// The coefficient reader that odesim loads with dlopen the first time a tableau's coefficient is arithmetic
// ("1/3"), so that every other run starts without muParser (and the OpenMP runtime it links): a shared
// module, odesim-coefficients.so, with one C function, odesim_evaluate_coefficient. Nothing but C types
// crosses its boundary, and no exception leaves it. io/tableau_file.cpp loads it; src/README.md says where
// it is looked for.
#include "io/coefficient_module.h"

#include <muParserBase.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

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

} // namespace

extern "C" int odesim_evaluate_coefficient(const char* expression, double* value, char* problem,
                                           size_t problem_size) {
    std::string reason;
    try {
        if (evaluate(expression, value, &reason)) {
            return 1;
        }
    } catch (const std::exception& e) {
        reason = e.what();
    } catch (...) {
        reason = "the coefficient reader failed";
    }
    if (problem_size > 0) {
        const std::size_t n = std::min(reason.size(), problem_size - 1);
        std::memcpy(problem, reason.data(), n);
        problem[n] = '\0';
    }
    return 0;
}
