// The version string every level of the CLI reports: the CMake project version and the commit built.
#include "cli/base/command.hpp"

namespace odesim::cli {

std::string version_text() {
    return std::string("odesim " ODESIM_VERSION " (commit ") + build_commit() + ")";
}

} // namespace odesim::cli
