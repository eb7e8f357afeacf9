// A scene's flag table: what it declares (name, default, interval, help with the unit) and the parameter
// columns it gives a summary, in the table's order.
#include "cli/flags/validators.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/scene_flags.hpp"
#include "cli/scenes/spring_setup.hpp"

#include <CLI/CLI.hpp>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace odesim::cli {
namespace {

template <SceneSetup Setup>
void declares_every_row_with_its_default_and_bounds() {
    typename Setup::Flags flags;
    CLI::App app("test");
    add_scene_flags<Setup>(app, flags);
    for (const SceneFlag<typename Setup::Flags>& f : Setup::flags()) {
        const CLI::Option* opt = app.get_option_no_throw(std::string(f.name));
        ASSERT_NE(opt, nullptr) << f.name;
        if (!f.unit.empty()) {
            EXPECT_NE(opt->get_description().find("(" + std::string(f.unit) + ")"), std::string::npos)
                << f.name << ": " << opt->get_description();
        }
        if (const auto* number = std::get_if<double Setup::Flags::*>(&f.member)) {
            EXPECT_EQ(std::stod(opt->get_default_str()), flags.**number) << f.name;
            EXPECT_NE(opt->get_type_name().find(describe(f.allowed)), std::string::npos)
                << f.name << ": " << opt->get_type_name();
        }
    }
}

TEST(SceneFlags, CannonDeclaresEveryRow) {
    declares_every_row_with_its_default_and_bounds<CannonSetup>();
}

TEST(SceneFlags, SpringDeclaresEveryRow) {
    declares_every_row_with_its_default_and_bounds<SpringSetup>();
}

TEST(SceneFlags, AValueOutsideItsIntervalIsRefusedWhileParsing) {
    SpringSetup::Flags flags;
    CLI::App app("test");
    add_scene_flags<SpringSetup>(app, flags);
    EXPECT_THROW(app.parse(std::vector<std::string>{"-1", "--mass"}), CLI::ValidationError);
    CLI::App again("test");
    add_scene_flags<SpringSetup>(again, flags);
    again.parse(std::vector<std::string>{"2.5", "--mass"}); // CLI11 takes the arguments in reverse
    EXPECT_EQ(flags.mass_kg, 2.5);
}

TEST(SceneFlags, ParameterColumnsInTableOrderWithTheValuesGiven) {
    SpringSetup::Flags flags;
    flags.k_n_per_m = 20.0;
    flags.duration_s = 3.0;
    const SpringSetup setup(flags);
    Summary s;
    add_parameter_columns(s, setup);
    std::vector<std::string> keys;
    for (const auto& [key, value] : s.fields()) {
        keys.emplace_back(key);
    }
    EXPECT_EQ(keys, (std::vector<std::string>{"mass_kg", "k_n_per_m", "damping_kg_per_s", "gravity_mps2",
                                              "y0_m", "v0_mps", "duration_s"}));
    EXPECT_EQ(std::get<double>(*s.find("k_n_per_m")), 20.0);
    EXPECT_EQ(std::get<double>(*s.find("duration_s")), 3.0);
}

TEST(SceneFlags, CannonTargetAndHitRadiusAreNoParameterColumns) {
    const CannonSetup setup(CannonSetup::Flags{});
    Summary s;
    add_parameter_columns(s, setup);
    EXPECT_EQ(s.fields().size(), 8u);
    EXPECT_EQ(s.find("hit_radius_m"), nullptr);
}

TEST(SceneSetup, StepsLongerThanTheRunOrTooManyAreRefused) {
    SpringSetup::Flags flags;
    flags.duration_s = 1.0;
    const SpringSetup setup(flags);
    EXPECT_NO_THROW(check_steps(setup, {0.5, 1.0}, 1000));
    EXPECT_THROW(check_steps(setup, {2.0}, 1000), UsageError);
    EXPECT_THROW(check_steps(setup, {0.001}, 999), UsageError);
    EXPECT_NO_THROW(check_steps(setup, {0.001}, 1000));
}

} // namespace
} // namespace odesim::cli
