// What the studies share: a subcommand per scene and which one was given, the caller's bounds, and the
// refusal of a study without a scene.
#include "cli/commands/study.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>

namespace odesim::cli {
namespace {

TEST(Study, ASubcommandPerSceneAndTheOneGivenRuns) {
    CLI::App app("test");
    StudyOptions opt;
    add_study(app, opt, {});
    EXPECT_EQ(app.get_subcommands({}).size(), 2u);
    app.parse("spring --mass 2 --dt 0.1,0.2", false);
    EXPECT_EQ(opt.scene.given(), "spring");
    EXPECT_EQ(opt.steps, (std::vector<double>{0.1, 0.2}));
    const int code = with_scene(opt, "sweep", [](const auto& setup) {
        EXPECT_EQ(std::string(std::decay_t<decltype(setup)>::name), "spring");
        return static_cast<int>(setup.flags_given.mass_kg * 10);
    });
    EXPECT_EQ(code, 20) << "the spring's flags reach its setup";
}

TEST(Study, WithoutASceneIsAUsageErrorNamingTheScenes) {
    CLI::App app("test");
    StudyOptions opt;
    add_study(app, opt, {});
    app.parse("", false);
    EXPECT_EQ(opt.scene.given(), "");
    try {
        with_scene(opt, "order", [](const auto&) { return 0; });
        FAIL() << "ran without a scene";
    } catch (const UsageError& e) {
        EXPECT_NE(std::string(e.what()).find("odesim order cannon|spring"), std::string::npos) << e.what();
    }
}

TEST(Study, BoundsLowerTheStepCeilingAndLimitThePoints) {
    StudyOptions opt;
    opt.steps = {0.1, 0.2, 0.3};
    RunBounds bounds;
    bounds.max_steps = 1000;
    bounds.max_points = 3;
    apply_bounds(opt, bounds);
    EXPECT_EQ(opt.max_steps, 1000);
    bounds.max_points = 2;
    EXPECT_THROW(apply_bounds(opt, bounds), UsageError);
    RunBounds none;
    apply_bounds(opt, none);
    EXPECT_EQ(opt.max_steps, 1000) << "never raised";
}

} // namespace
} // namespace odesim::cli
