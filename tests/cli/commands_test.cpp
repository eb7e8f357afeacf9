// The table of subcommands: a run subcommand per scene of the scene list first, then the rest; each name
// once, each with a description and a setup.
#include "cli/base/command.hpp"
#include "cli/scenes/scenes.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>
#include <vector>

namespace odesim::cli {
namespace {

TEST(Commands, ARunSubcommandPerSceneThenTheRestEachOnce) {
    std::vector<std::string_view> scenes;
    [&]<SceneSetup... S>(SceneList<S...>) {
        (scenes.push_back(S::name), ...);
    }
    (Scenes{});
    const std::span<const Command> all = commands();
    ASSERT_GT(all.size(), scenes.size());
    for (std::size_t i = 0; i < all.size(); ++i) { // the scenes' runs first, marked as scenes
        EXPECT_EQ(all[i].scene, i < scenes.size()) << all[i].name;
        if (i < scenes.size()) {
            EXPECT_EQ(all[i].name, scenes[i]);
        }
    }
    std::set<std::string_view> names;
    for (const Command& c : all) {
        EXPECT_TRUE(names.insert(c.name).second) << c.name << " twice";
        EXPECT_FALSE(c.description.empty()) << c.name;
        EXPECT_NE(c.setup, nullptr) << c.name;
    }
    for (const char* expected : {"sweep", "order", "timing", "stability", "aim", "methods"}) {
        EXPECT_EQ(names.count(expected), 1u) << expected;
    }
}

TEST(Scenes, NamesJoinInListOrder) {
    // From the scene list, whatever it holds: its names in order, each written as asked.
    std::string bars;
    std::string sections;
    [&]<SceneSetup... S>(SceneList<S...>) {
        ((bars += (bars.empty() ? "" : "|") + std::string(S::name)), ...);
        ((sections += (sections.empty() ? "" : " or ") + ("[" + std::string(S::name) + "]")), ...);
    }
    (Scenes{});
    EXPECT_EQ(scene_names("|"), bars);
    EXPECT_EQ(scene_names(" or ", "[{}]"), sections);
    EXPECT_NE(bars.find('|'), std::string::npos); // at least two scenes: the separator is tested
}

} // namespace
} // namespace odesim::cli
