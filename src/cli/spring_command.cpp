// `odesim spring`: release the hanging mass and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"

namespace odesim::cli {

CLI::App* setup_spring(CLI::App& parent, SpringOptions& opt) {
    CLI::App* app = parent.add_subcommand(
        "spring", "release a mass on a vertical spring (y up from the unstretched length)");
    add_version_flag(*app);
    add_spring_flags(*app, opt.scene);
    add_run_options(*app, opt.run);
    return app;
}

int run_spring(const SpringOptions& opt) {
    return run_scene(SpringSetup(opt.scene), opt.run);
}

} // namespace odesim::cli
