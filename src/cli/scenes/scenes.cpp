// The scene list's helpers: its names, and the subcommands a study gives each scene.
#include "cli/scenes/scenes.hpp"

#include "cli/flags/flags.hpp"

#include <fmt/format.h>

namespace odesim::cli {

std::string scene_names(std::string_view separator, std::string_view each) {
    std::string out;
    [&]<SceneSetup... S>(SceneList<S...>) {
        ((out += fmt::format("{}{}", out.empty() ? std::string_view{} : separator,
                             fmt::format(fmt::runtime(each), S::name))),
         ...);
    }
    (Scenes{});
    return out;
}

template <SceneSetup... S>
void SceneChoiceOf<SceneList<S...>>::add_subcommands(CLI::App& parent,
                                                     const std::function<void(CLI::App&)>& configure,
                                                     bool grid) {
    std::size_t i = 0;
    auto add = [&]<SceneSetup Setup>(std::type_identity<Setup>) {
        CLI::App& app = add_subcommand(parent, Setup::name,
                                       fmt::format("{} of the {}", description(parent), Setup::name));
        if (grid) {
            add_scene_grid_flags<typename Setup::Flags>(
                app, std::get<SceneGrid<typename Setup::Flags>>(grids_), Setup::flags());
        } else {
            add_scene_flags<Setup>(app, std::get<typename Setup::Flags>(flags_));
        }
        configure(app);
        apps_[i++] = &app;
    };
    (add(std::type_identity<S>{}), ...);
}
template class SceneChoiceOf<Scenes>;
template class SceneChoiceOf<SceneList<SpringSetup>>; // drift's

} // namespace odesim::cli
