// The version string every level of the CLI reports (from the CMake project version).
#include "cli/command.hpp"

namespace odesim::cli {

std::string version_text() {
    return "odesim " ODESIM_VERSION;
}

} // namespace odesim::cli
