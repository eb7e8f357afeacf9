// `odesim methods`: the registry as CSV.
#include "cli/command.hpp"
#include "cli/errors.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdio>

namespace odesim::cli {

Runner setup_methods(CLI::App& /*app*/) {
    return {[] { return std::string_view{}; },
            [](const RunBounds&) {
                fmt::print("name,order,stages,implicit,symplectic,description\n");
                for (const MethodInfo& m : method_infos) {
                    fmt::print("{},{},{},{},{},\"{}\"\n", m.name, m.order, m.stages, m.implicit, m.symplectic,
                               m.summary);
                }
                return int{exit_ok};
            }};
}

} // namespace odesim::cli
