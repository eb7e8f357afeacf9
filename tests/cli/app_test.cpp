// run_odesim's bounds, which the fuzzer relies on: applied after the scenario file, never raised by it.
#include "cli/app.hpp"

#include "cli/run_options.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace odesim::cli {
namespace {

int run(std::vector<std::string> args, const RunBounds& bounds) {
    args.insert(args.begin(), "odesim");
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    argv.push_back(nullptr);
    return run_odesim(static_cast<int>(args.size()), argv.data(), bounds);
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

} // namespace
} // namespace odesim::cli
