// `odesim spring`: release the hanging mass and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"

namespace odesim::cli {

void setup_spring(CLI::App& app, SpringOptions& opt) {
    add_spring_flags(app, opt.scene);
    add_run_options(app, opt.run);
}

int run_spring(const SpringOptions& opt) {
    return run_scene(SpringSetup(opt.scene), opt.run);
}

} // namespace odesim::cli
