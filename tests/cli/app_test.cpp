// run_odesim: its bounds, which the fuzzer relies on (applied after the scenario file, never raised by it),
// and its lazily declared parser, which must answer every command line as the fully declared one does.
#include "cli/app.hpp"

#include "cli/scenes/run_options.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

namespace odesim::cli {
namespace {

int run(std::vector<std::string> args, const RunBounds& bounds, Declare declare = Declare::named) {
    args.insert(args.begin(), "odesim");
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    argv.push_back(nullptr);
    return run_odesim(static_cast<int>(args.size()), argv.data(), bounds, declare);
}

RunBounds tight() {
    RunBounds b;
    b.max_steps = 1000;
    b.max_points = 4;
    return b;
}

TEST(RunBounds, CapTheStepsOfARun) {
    // 2000 steps: fine unbounded, refused under a 1000-step bound.
    const std::vector<std::string> args{"spring", "--dt", "0.01", "-q", "-o", "/dev/null"};
    EXPECT_EQ(run(args, {}), exit_ok);
    EXPECT_EQ(run(args, tight()), exit_usage);
}

TEST(RunBounds, AScenarioFileCannotRaiseThem) {
    char path[] = "/tmp/odesim-app-test-XXXXXX";
    const int fd = ::mkstemp(path);
    ASSERT_GE(fd, 0);
    ::close(fd);
    std::ofstream(path) << "[spring]\nmax-steps = 1000000000\ndt = 0.01\n";
    EXPECT_EQ(run({"spring", "--config", path, "-q", "-o", "/dev/null"}, {}), exit_ok);
    EXPECT_EQ(run({"spring", "--config", path, "-q", "-o", "/dev/null"}, tight()), exit_usage);
    std::remove(path);
}

TEST(RunBounds, CapTheStepsOfAStudy) {
    EXPECT_EQ(run({"sweep", "spring", "--dt", "0.1,0.2,0.3,0.4,0.5", "-o", "/dev/null"}, tight()),
              exit_usage);
    EXPECT_EQ(run({"sweep", "spring", "--dt", "0.1,0.2,0.3,0.4", "-o", "/dev/null"}, tight()), exit_ok);
}

/// What a command line did: its exit code, stdout and stderr.
struct CommandResult {
    int code;
    std::string out;
    std::string err;
    bool operator==(const CommandResult&) const = default;
};

CommandResult outcome(const std::vector<std::string>& args, Declare declare) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const int code = run(args, {}, declare);
    std::fflush(stdout);
    std::fflush(stderr);
    std::string out = testing::internal::GetCapturedStdout();
    std::string err = testing::internal::GetCapturedStderr();
    return {code, std::move(out), std::move(err)};
}

TEST(Declare, OnlyTheNamedSubcommandsFlagsAnswerAsAllDo) {
    std::vector<std::vector<std::string>> lines{
        {},
        {"--help"},
        {"-h"},
        {"--version"},
        {"--bogus"},
        {"-q"},
        {"--config"},
        {"--config", "cannon"},
        {"--config", "/nonexistent.toml", "spring"},
        {"--config", "cannon", "spring", "--help"},
        {"--config=spring"},
        {"--config", "x", "rocket"},
        {"--mass", "1", "cannon"},
        {"--", "cannon"},
        {"--help", "cannon"},
        {"cannon", "spring"},
        {"cannon", "--bogus"},
        {"cannon", "--mass", "-1"},
        {"cannon", "--", "x"},
        {"spring", "aim"},
        {"aim"},
        {"aim", "--target", "x"},
        {"sweep"},
        {"sweep", "rocket"},
        {"sweep", "cannon", "spring"},
        {"order", "--dt", "0.1"},
        {"timing", "spring", "--steps", "0"},
        {"stability", "--region", "x"},
        {"stability", "--region", "rk4", "--re", "0:1:2", "--im", "0:0:1"},
        {"methods"},
        {"methods", "--bogus"},
        {"rocket"},
        {"cannon", "--config", "/nonexistent.toml"},
        {"spring", "--dt", "0.5", "--every", "2", "-q"}};
    for (const char* command :
         {"cannon", "spring", "sweep", "order", "timing", "stability", "aim", "methods"}) {
        lines.push_back({command, "--help"});
        lines.push_back({command, "--version"});
    }
    for (const char* study : {"sweep", "order", "timing", "stability"}) {
        for (const char* scene : {"cannon", "spring"}) {
            lines.push_back({study, scene, "--help"});
            lines.push_back({study, scene, "--bogus"});
        }
    }
    for (const std::vector<std::string>& args : lines) {
        std::string shown;
        for (const std::string& a : args) {
            shown += " " + a;
        }
        const CommandResult all = outcome(args, Declare::all);
        const CommandResult named = outcome(args, Declare::named);
        EXPECT_EQ(named, all) << "odesim" << shown << "\n  named: exit " << named.code << "\n"
                              << named.out << named.err << "\n  all: exit " << all.code << "\n"
                              << all.out << all.err;
        EXPECT_FALSE(all.out.empty() && all.err.empty()) << "odesim" << shown << " printed nothing";
    }
}

} // namespace
} // namespace odesim::cli
