// `odesim cannon`: fire one shot and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"

namespace odesim::cli {

void setup_cannon(CLI::App& app, CannonOptions& opt) {
    add_cannon_flags(app, opt.scene);
    add_run_options(app, opt.run);
}

int run_cannon(const CannonOptions& opt) {
    return run_scene(CannonSetup(opt.scene), opt.run);
}

} // namespace odesim::cli
