// The kinds of flag: each declares its default for --help, stores what it parsed, and refuses what its
// check refuses, naming the flag.
#include "cli/flags/flags.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace odesim::cli {
namespace {

TEST(Flags, ANumberShowsItsDefaultAndStoresAValueInItsInterval) {
    CLI::App app("test");
    double dt = 0.01;
    add_number(app, "--dt", dt, "time step (s)", step_s);
    EXPECT_EQ(app.get_option("--dt")->get_default_str(), "0.01");
    app.parse("--dt 0.5", false);
    EXPECT_EQ(dt, 0.5);
}

TEST(Flags, ANumberOutsideItsIntervalIsRefusedNamingTheFlag) {
    CLI::App app("test");
    double dt = 0.01;
    add_number(app, "--dt", dt, "time step (s)", step_s);
    try {
        app.parse("--dt -1", false);
        FAIL() << "accepted --dt -1";
    } catch (const CLI::ValidationError& e) {
        EXPECT_NE(std::string(e.what()).find("--dt"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'-1'"), std::string::npos) << e.what();
    }
    EXPECT_EQ(dt, 0.01);
}

TEST(Flags, MethodsDefaultToAllAndStoreTheListGiven) {
    CLI::App app("test");
    std::vector<AnyMethod> methods = all_methods();
    add_methods(app, methods);
    EXPECT_EQ(app.get_option("--methods")->get_default_str(), "all");
    app.parse("--methods rk4,euler", false);
    ASSERT_EQ(methods.size(), 2u);
    EXPECT_TRUE(std::holds_alternative<Rk4>(methods[0]));
}

TEST(Flags, MethodShowsItsInitialValueAsTheDefault) {
    CLI::App app("test");
    AnyMethod method = Heun{};
    add_method(app, method, "integration method");
    EXPECT_EQ(app.get_option("--method")->get_default_str(), "heun");
    app.parse("--method verlet", false);
    EXPECT_TRUE(std::holds_alternative<Verlet>(method));
}

TEST(Flags, StepsComeFromDtOrDtRangeNotBoth) {
    std::vector<double> steps;
    CLI::App app("test");
    add_steps(app, steps, "");
    app.parse("--dt-range 0.001:0.1:3", false);
    EXPECT_EQ(steps.size(), 3u);
    CLI::App both("test");
    add_steps(both, steps, "");
    EXPECT_THROW(both.parse("--dt 0.1 --dt-range 0.001:0.1:3", false), CLI::ExcludesError);
}

TEST(Flags, AChoiceIsOneOfItsValues) {
    CLI::App app("test");
    std::string arc = "low";
    add_choice(app, "--arc", arc, "which solutions", {"low", "high", "both"});
    EXPECT_EQ(app.get_option("--arc")->get_default_str(), "low");
    EXPECT_THROW(app.parse("--arc middle", false), CLI::ValidationError);
}

TEST(Flags, ARequiredPointMustBeGiven) {
    CLI::App app("test");
    std::optional<PointXz> target;
    add_point(app, "--target", target, "X,Z on the ground (m)");
    require(app, "--target");
    EXPECT_THROW(app.parse("", false), CLI::RequiredError);
    CLI::App again("test");
    add_point(again, "--target", target, "X,Z on the ground (m)");
    again.parse("--target 3,-4", false);
    EXPECT_EQ(target, (PointXz{3.0, -4.0}));
}

TEST(Flags, AGridHoldsItsDefaultUntilGivenAnother) {
    CLI::App app("test");
    std::vector<double> re = linear_grid_values("-1:1:3");
    add_grid(app, "--re", re, "real axis", "-1:1:3");
    EXPECT_EQ(app.get_option("--re")->get_default_str(), "-1:1:3");
    EXPECT_EQ(re, (std::vector<double>{-1.0, 0.0, 1.0}));
    app.parse("--re 0:2:2", false);
    EXPECT_EQ(re, (std::vector<double>{0.0, 2.0}));
}

TEST(Flags, ASubcommandAnswersVersionAndPassesUnknownFlagsUp) {
    CLI::App app("test");
    std::string config;
    app.add_option("--config", config);
    CLI::App& sub = add_subcommand(app, "cannon", "fire");
    EXPECT_EQ(description(sub), "fire");
    app.parse("cannon --config x.toml", false);
    EXPECT_TRUE(given(sub));
    EXPECT_EQ(config, "x.toml");
    EXPECT_THROW(app.parse("cannon --version", false), CLI::CallForVersion);
}

} // namespace
} // namespace odesim::cli
