// The words of a command line: the nearest name, and each mistake of form refused with its own message.
#include "cli/flags/words.hpp"

#include "cli/base/errors.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace odesim::cli {
namespace {

TEST(Nearest, CloseNamesAndUniquePrefixes) {
    const std::vector<std::string> flags{"--method", "--methods", "--mass", "-o", "--output"};
    EXPECT_EQ(nearest("--metod", flags), "--method");  // a deletion
    EXPECT_EQ(nearest("--mehtod", flags), "--method"); // a swap of neighbours counts one
    EXPECT_EQ(nearest("--masss", flags), "--mass");
    EXPECT_EQ(nearest("--outp", flags), "--output"); // the one flag it begins
    EXPECT_EQ(nearest("--bogus", flags), std::nullopt);
    EXPECT_EQ(nearest("-x", flags), std::nullopt); // one edit from -o, but half its length
    const std::vector<std::string> scenes{"cannon", "spring"};
    EXPECT_EQ(nearest("canon", scenes), "cannon");
    EXPECT_EQ(nearest("sprign", scenes), "spring");
    EXPECT_EQ(nearest("moon", scenes), std::nullopt);
}

struct Words : ::testing::Test {
    CLI::App top{"test", "odesim"};
    CLI::App* study = top.add_subcommand("sweep", "a study");
    CLI::App* scene = study->add_subcommand("cannon", "a scene");
    double drag = 0.0;
    bool quiet = false;
    std::string out;
    std::string config;
    Words() {
        top.add_option("--config", config);
        scene->add_option("--drag", drag);
        scene->add_option("-o,--output", out);
        scene->add_flag("-q,--quiet", quiet);
    }
    /// The message check_words refuses `args` with, or "" when it accepts them.
    std::string refusal(std::vector<std::string_view> args) {
        try {
            check_words(top, args);
            return "";
        } catch (const UsageError& e) {
            return e.what();
        }
    }
};

TEST_F(Words, AcceptsWhatCli11Parses) {
    for (std::vector<std::string_view> ok : std::vector<std::vector<std::string_view>>{
             {"sweep", "cannon", "--drag", "0.5", "-qo", "x.csv"},
             {"sweep", "cannon", "--drag=-inf", "-ox.csv", "--config", "a.toml"},
             {"--config", "a.toml", "sweep", "cannon", "--drag", "-3", "-o", "-"},
             {"sweep", "cannon", "--help", "--bogus"}}) { // help ends the walk: CLI11 answers it
        EXPECT_EQ(refusal(ok), "") << ok.size();
    }
    EXPECT_EQ(&check_words(top, std::vector<std::string_view>{"sweep", "cannon", "-q"}), scene);
}

TEST_F(Words, RefusesEachMistakeOfFormNamingTheHelp) {
    EXPECT_EQ(refusal({"sweep", "canon"}),
              "'canon': not a subcommand of odesim sweep; allowed: cannon; did you mean cannon? "
              "(see odesim sweep --help)");
    EXPECT_EQ(
        refusal({"sweep", "cannon", "--darg", "1"}),
        "--darg: not a flag of odesim sweep cannon; did you mean --drag? (see odesim sweep cannon --help)");
    EXPECT_EQ(
        refusal({"sweep", "cannon", "--drag", "1", "--drag=2"}),
        "--drag: given twice (--drag 1, then --drag=2); allowed: once (see odesim sweep cannon --help)");
    EXPECT_EQ(refusal({"sweep", "cannon", "--drag", "-q"}),
              "--drag: no value; allowed: a float (see odesim sweep cannon --help)");
    EXPECT_EQ(refusal({"sweep", "cannon", "-qo"}),
              "-o: no value; allowed: a text (see odesim sweep cannon --help)");
    EXPECT_EQ(
        refusal({"sweep", "cannon", "x.csv"}),
        "'x.csv': not an argument odesim sweep cannon takes; allowed: flags only (see odesim sweep cannon "
        "--help)");
    EXPECT_EQ(
        refusal({"sweep", "cannon", "-drag", "1"}),
        "-drag: not a flag of odesim sweep cannon; did you mean --drag? (see odesim sweep cannon --help)");
}

} // namespace
} // namespace odesim::cli
