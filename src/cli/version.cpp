// The version string every level of the CLI reports (from the CMake project version).
#include "cli/command.hpp"

namespace odesim::cli {

std::string version_text() {
    return "odesim " ODESIM_VERSION;
}

void add_version_flag(CLI::App& app) {
    app.set_version_flag("--version", version_text());
}

} // namespace odesim::cli
