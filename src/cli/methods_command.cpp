// `odesim methods`: the registry as CSV.
#include "cli/commands.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace odesim::cli {

int run_methods() {
    fmt::print("name,order,stages,implicit,symplectic,description\n");
    for (const MethodInfo& m : method_infos) {
        fmt::print("{},{},{},{},{},\"{}\"\n", m.name, m.order, m.stages, m.implicit, m.symplectic, m.summary);
    }
    return exit_ok;
}

} // namespace odesim::cli
