// Tableau files: what a well-formed file gives, coefficients as numbers or arithmetic, and every refusal
// naming the file, the key and the problem.
#include "io/tableau_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace odesim {
namespace {

const std::string ralston = R"([tableau]
name = "ralston"
summary = "Ralston's second-order method"
a = [["0", "0"], ["2/3", "0"]]
b = ["1/4", "3/4"]
c = ["0", "2/3"]
order = 2
)";

TEST(TableauFile, ReadsTheIssuesExample) {
    const TableauFile f = parse_tableau_file(ralston, "ralston.toml");
    EXPECT_EQ(f.tableau.name, "ralston");
    EXPECT_EQ(f.tableau.summary, "Ralston's second-order method");
    ASSERT_EQ(f.tableau.stages(), 2);
    EXPECT_EQ(f.tableau.a(1, 0), 2.0 / 3.0);
    EXPECT_EQ(f.tableau.a(0, 1), 0.0);
    EXPECT_EQ(f.tableau.b(0), 0.25);
    EXPECT_EQ(f.tableau.b(1), 0.75);
    EXPECT_EQ(f.tableau.c(1), 2.0 / 3.0);
    EXPECT_EQ(f.declared_order, 2);
}

TEST(TableauFile, SeveralFilesInOneRunOfTheReaderEachGetTheirOwnAnswerInOrder) {
    // A refused file between two accepted ones: each answer stays with its file, the refusal names it, and
    // an empty text (a frame of no bytes) is answered too.
    const std::vector<TableauFileRead> read =
        parse_tableau_files({{ralston, "first.toml"},
                             {"[tableau]\nname = 3\n", "second.toml"},
                             {"", "third.toml"},
                             {"[tableau]\nname = \"e\"\na = [[0]]\nb = [1]\n", "fourth.toml"}});
    ASSERT_EQ(read.size(), 4u);
    EXPECT_FALSE(read[0].error);
    EXPECT_EQ(read[0].file.tableau.name, "ralston");
    EXPECT_EQ(read[0].file.tableau.a(1, 0), 2.0 / 3.0);
    ASSERT_TRUE(read[1].error);
    EXPECT_EQ(read[1].error->rfind("second.toml: ", 0), 0u) << *read[1].error;
    ASSERT_TRUE(read[2].error);
    EXPECT_EQ(read[2].error->rfind("third.toml: ", 0), 0u) << *read[2].error;
    EXPECT_FALSE(read[3].error);
    EXPECT_EQ(read[3].file.tableau.name, "e");
    EXPECT_EQ(read[3].file.tableau.stages(), 1);
    EXPECT_FALSE(read[3].file.declared_order);
    // one file alone gives what parse_tableau_file gives
    EXPECT_EQ(parse_tableau_files({{ralston, "first.toml"}}).front().file.tableau.b,
              parse_tableau_file(ralston, "first.toml").tableau.b);
}

TEST(TableauFile, WithoutCTheRowSumsOfA) {
    const TableauFile f =
        parse_tableau_file("[tableau]\nname = \"x\"\na = [[0, 0, 0], [0.5, 0, 0], [-1, 2, 0]]\n"
                           "b = [\"1/6\", \"2/3\", \"1/6\"]\n",
                           "x.toml");
    EXPECT_EQ(f.tableau.c(0), 0.0);
    EXPECT_EQ(f.tableau.c(1), 0.5);
    EXPECT_EQ(f.tableau.c(2), 1.0);
    EXPECT_FALSE(f.declared_order.has_value());
    EXPECT_TRUE(f.tableau.summary.empty());
}

TEST(TableauCoefficient, ArithmeticOfNumbersSignsParenthesesAndSqrt) {
    EXPECT_EQ(*evaluate_coefficient("1/2 - sqrt(3)/6").value, 0.5 - std::sqrt(3.0) / 6.0);
    EXPECT_EQ(*evaluate_coefficient("-(1 + 2) * 4").value, -12.0);
    EXPECT_EQ(*evaluate_coefficient("2*-3").value, -6.0);
    EXPECT_EQ(*evaluate_coefficient("+1.5e-1").value, 0.15);
    EXPECT_EQ(*evaluate_coefficient(".25").value, 0.25);
    EXPECT_EQ(*evaluate_coefficient("1 - 1/2/2").value, 0.75); // left-associative
    EXPECT_EQ(*evaluate_coefficient("(467040 + 203968*sqrt(5))/240845").value,
              (467040 + 203968 * std::sqrt(5.0)) / 240845);
}

TEST(TableauCoefficient, NothingBeyondThatGrammar) {
    for (const char* bad : {"sin(1)", "2^2", "x", "_pi", "1,2", "1 < 2", "", "1/", "(1", "inf", "nan", "0x10",
                            "1 ? 2 : 3", "sqrt(1, 2)"}) {
        const Coefficient c = evaluate_coefficient(bad);
        EXPECT_FALSE(c.value.has_value()) << bad << " gave " << c.value.value_or(0.0);
        EXPECT_FALSE(c.problem.empty()) << bad;
        EXPECT_EQ(c.problem.find('\n'), std::string::npos) << bad;
    }
}

/// The message of refusing `text`, or a failure when it is accepted.
std::string refusal(const std::string& text) {
    try {
        parse_tableau_file(text, "t.toml");
    } catch (const TableauFileError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted:\n" << text;
    return {};
}

std::string with(const std::string& a, const std::string& b, const std::string& extra = "") {
    return "[tableau]\nname = \"x\"\na = " + a + "\nb = " + b + "\n" + extra;
}

TEST(TableauFile, RefusesEachBadFormNamingFileKeyAndProblem) {
    struct Case {
        std::string text;
        std::string says; ///< the message starts "t.toml: " and holds this
    };
    const Case cases[] = {
        {"[tableau\n", "line 1"},
        {"[tableau]\nname = \"x\"\na = [[0]]\nb = [1\n", "not TOML"},
        {"x = 1\n", "x: unknown key"},
        {"[other]\n", "other: unknown key"},
        {"tableau = 1\n", "[tableau]: not a table"},
        {"", "[tableau]: missing"},
        {"[tableau]\na = [[0]]\nb = [1]\n", "tableau.name: missing"},
        {"[tableau]\nname = \"x\"\nb = [1]\n", "tableau.a: missing"},
        {"[tableau]\nname = \"x\"\na = [[0]]\n", "tableau.b: missing"},
        {with("[[0]]", "[1]", "d = 1\n"), "tableau.d: unknown key"},
        {with("[[0]]", "[]"), "tableau.b: 0 stages; allowed: 1 to 16"},
        {with("[[0]]", "[1,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0]"), "tableau.b: 17 stages"},
        {with("[[0]]", "1"), "tableau.b: a TOML integer"},
        {with("[[0], [0]]", "[1]"), "tableau.a: 2 rows; allowed: 1"},
        {with("[[0, 0], [0]]", "[0.5, 0.5]"), "tableau.a[2]: 1 coefficients; allowed: 2"},
        {with("[0, 0]", "[0.5, 0.5]"), "tableau.a[1]: a TOML integer"},
        {with("[[0]]", "[1]", "c = [0, 1]\n"), "tableau.c: 2 coefficients; allowed: 1"},
        {with("[[0, 0], [1, 0]]", "[0.5, 0.5]", "b_hat = [1]\n"),
         "tableau.b_hat: 1 coefficients; allowed: 2"},
        {with("[[0, 0], [1, 0]]", "[0.5, 0.5]", "b_hat = [0.5, 0.5]\n"),
         "tableau.b_hat: the same weights as b"},
        {with("[[0, 0], [1, 0]]", "[0.5, 0.5]", "b_hat = [\"1/0\", 0]\n"), "tableau.b_hat[1]: '1/0' is inf"},
        {with("[[\"1/0\"]]", "[1]"), "tableau.a[1][1]: '1/0' is inf; allowed: a finite number"},
        {with("[[inf]]", "[1]"), "tableau.a[1][1]: inf; allowed: a finite number"},
        {with("[[nan]]", "[1]"), "tableau.a[1][1]: nan; allowed: a finite number"},
        {with("[[\"sin(1)\"]]", "[1]"), "tableau.a[1][1]: 'sin(1)': "},
        {with("[[true]]", "[1]"), "tableau.a[1][1]: a TOML boolean"},
        {with("[[0]]", "[\"1e999\"]"), "tableau.b[1]: '1e999' is inf"},
        {with("[[0]]", "[1]", "order = 1.5\n"), "tableau.order: a TOML float; allowed: a whole number >= 1"},
        {with("[[0]]", "[1]", "order = 0\n"), "tableau.order: 0; allowed: a whole number >= 1"},
        {with("[[0]]", "[1]", "summary = \"a \\\"quoted\\\" word\"\n"), "tableau.summary: "},
        {"[tableau]\nname = \"a,b\"\na = [[0]]\nb = [1]\n", "tableau.name: 'a,b'; allowed: 1 to 64"},
        {"[tableau]\nname = \"my.toml\"\na = [[0]]\nb = [1]\n", "not ending in .toml"},
        {"[tableau]\nname = \"\"\na = [[0]]\nb = [1]\n", "tableau.name: ''"},
        {"[tableau]\nname = 3\na = [[0]]\nb = [1]\n", "tableau.name: a TOML integer"},
    };
    for (const Case& c : cases) {
        const std::string message = refusal(c.text);
        EXPECT_EQ(message.rfind("t.toml: ", 0), 0U) << message;
        EXPECT_NE(message.find(c.says), std::string::npos)
            << "'" << message << "' does not say '" << c.says << "'";
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST(TableauFile, SixteenStagesAreAllowed) {
    // 16 × 16 zeros and b = (1, 0, ..., 0): the largest allowed.
    std::string rows = "[";
    std::string b = "[";
    for (int i = 0; i < 16; ++i) {
        rows += i ? ", [" : "[";
        for (int j = 0; j < 16; ++j) {
            rows += j ? ", 0" : "0";
        }
        rows += "]";
        b += i ? ", 0" : "1";
    }
    rows += "]";
    b += "]";
    EXPECT_EQ(parse_tableau_file(with(rows, b), "t.toml").tableau.stages(), 16);
}

TEST(TableauFile, AFileThatCannotBeReadIsNamed) {
    try {
        read_tableau_file("/nonexistent/x.toml");
        FAIL() << "read";
    } catch (const TableauFileError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("/nonexistent/x.toml: cannot be read", 0), 0U) << e.what();
    }
}

} // namespace
} // namespace odesim
