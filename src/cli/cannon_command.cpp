// `odesim cannon`: fire one shot and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"

namespace odesim::cli {

CLI::App* setup_cannon(CLI::App& parent, CannonOptions& opt) {
    CLI::App* app =
        parent.add_subcommand("cannon", "fire a projectile from the origin (Y up) until it lands");
    add_version_flag(*app);
    add_cannon_flags(*app, opt.scene);
    add_run_options(*app, opt.run);
    return app;
}

int run_cannon(const CannonOptions& opt) {
    return run_scene(CannonSetup(opt.scene), opt.run);
}

} // namespace odesim::cli
