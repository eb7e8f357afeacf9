// The scene list: the one place that names the scenes. Their run subcommands, the studies' scene
// subcommands, scenario sections and messages all come from it.
#pragma once

#include "cli/flags/flags.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/spring_setup.hpp"

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>

namespace odesim::cli {

template <SceneSetup... S>
struct SceneList {};

/// Every scene, in --help's order.
using Scenes = SceneList<CannonSetup, SpringSetup>;

/// The scenes' names, each written as `each` says ("{}" is the name), joined by `separator`:
/// "cannon|spring", "cannon or spring", "[cannon] or [spring]".
std::string scene_names(std::string_view separator, std::string_view each = "{}");

template <class List>
class SceneChoiceOf;

/// The flags of every scene for a command that takes a scene as its subcommand (the studies), and which
/// one was given.
template <SceneSetup... S>
class SceneChoiceOf<SceneList<S...>> {
public:
    /// Gives `parent` a subcommand per scene ("<parent's description> of the <scene>"), each with the
    /// scene's flags and then what `configure` adds. With `grid` (the sweep), each number flag takes a
    /// value, a list or a range (SceneGrid), read with visit_grid.
    void add_subcommands(CLI::App& parent, const std::function<void(CLI::App&)>& configure,
                         bool grid = false);

    /// The name of the scene whose subcommand was given, or "" for none.
    std::string_view given() const {
        std::string_view name;
        std::size_t i = 0;
        ((cli::given(*apps_[i++]) ? (void)(name = S::name) : (void)0), ...);
        return name;
    }

    /// run(setup) with the setup of the scene given, or nothing when none was.
    template <class Run>
    std::optional<int> visit(Run&& run) const {
        std::optional<int> code;
        std::size_t i = 0;
        ((!code && cli::given(*apps_[i++]) ? (void)(code = run(S(std::get<typename S::Flags>(flags_))))
                                           : (void)0),
         ...);
        return code;
    }

    /// run(std::type_identity<Setup>{}, grid) with the grid of the scene given (its order set from the
    /// command line), or nothing when none was.
    template <class Run>
    std::optional<int> visit_grid(Run&& run) {
        std::optional<int> code;
        std::size_t i = 0;
        auto one = [&]<SceneSetup Setup>(std::type_identity<Setup>) {
            const CLI::App& app = *apps_[i++];
            if (!code && cli::given(app)) {
                auto& grid = std::get<SceneGrid<typename Setup::Flags>>(grids_);
                grid.order_by(given_in_order(app), Setup::flags());
                code = run(std::type_identity<Setup>{}, std::as_const(grid));
            }
        };
        (one(std::type_identity<S>{}), ...);
        return code;
    }

private:
    std::tuple<typename S::Flags...> flags_;
    std::tuple<SceneGrid<typename S::Flags>...> grids_;
    std::array<CLI::App*, sizeof...(S)> apps_{};
};

using SceneChoice = SceneChoiceOf<Scenes>;

} // namespace odesim::cli
