// The registry's run-time lookups: each registered name resolves to its own alternative, all_methods()
// lists them in the registry's order, and a tableau method is described by its own tableau.
#include "methods/registry.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace odesim {
namespace {

TEST(Registry, EachNameResolvesToItsOwnMethod) {
    for (std::size_t i = 0; i < method_infos.size(); ++i) {
        const std::optional<AnyMethod> m = method_by_name(method_infos[i].name);
        ASSERT_TRUE(m.has_value()) << method_infos[i].name;
        EXPECT_EQ(m->index(), i);
        EXPECT_EQ(info(*m).name, method_infos[i].name);
    }
}

TEST(Registry, UnknownNamesResolveToNothing) {
    EXPECT_FALSE(method_by_name("").has_value());
    EXPECT_FALSE(method_by_name("RK4").has_value()); // names are matched exactly
    EXPECT_FALSE(method_by_name("rk4 ").has_value());
}

TEST(Registry, AllMethodsInRegistryOrder) {
    const std::vector<AnyMethod> all = all_methods();
    ASSERT_EQ(all.size(), method_infos.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        EXPECT_EQ(all[i].index(), i);
        EXPECT_EQ(info(all[i]).name, method_infos[i].name);
        EXPECT_EQ(info(all[i]).order, method_infos[i].order);
    }
    // method_names() lists them in the same order, ", " between, those its filter keeps.
    const auto joined = [&](auto keep) {
        std::string names;
        for (const AnyMethod& m : all) {
            if (keep(info(m))) {
                names += (names.empty() ? "" : ", ") + std::string(info(m).name);
            }
        }
        return names;
    };
    const auto implicit = [](const MethodInfo& m) { return m.implicit; };
    EXPECT_EQ(method_names(), joined([](const MethodInfo&) { return true; }));
    EXPECT_EQ(method_names(implicit), joined(implicit));
    EXPECT_NE(method_names(implicit), method_names());
}

TEST(Registry, ATableauMethodIsDescribedByItsTableau) {
    Tableau t = make_tableau("ralston2", "Ralston's second order", {{0, 0}, {2.0 / 3, 0}}, {0.25, 0.75});
    const AnyMethod m = TableauRk(std::move(t), 2);
    const MethodInfo i = info(m);
    EXPECT_EQ(i.name, "ralston2");
    EXPECT_EQ(i.summary, "Ralston's second order");
    EXPECT_EQ(i.order, 2);
    EXPECT_EQ(i.stages, 2);
    EXPECT_FALSE(i.implicit);
    EXPECT_TRUE(i.has_stability_function);
}

} // namespace
} // namespace odesim
