#include "cli/tableau_methods.hpp"

#include "cli/errors.hpp"
#include "io/tableau_file.hpp"

#include <fmt/format.h>

#include <utility>

namespace odesim::cli {

TableauAnalysis analyse(const Tableau& t) {
    return {kind(t), order(t), stage_order(t), stability(t)};
}

TableauRk load_tableau(const std::string& path) {
    TableauFile file;
    try {
        file = read_tableau_file(path);
    } catch (const TableauFileError& e) {
        throw UsageError(e.what());
    }
    const int computed = order(file.tableau);
    if (computed == 0) {
        throw UsageError(fmt::format("{}: tableau.b: the weights sum to {}, so the method is not consistent "
                                     "(order 0); allowed: weights that sum to 1",
                                     path, file.tableau.b.sum()));
    }
    if (file.declared_order && *file.declared_order != computed) {
        throw UsageError(fmt::format("{}: tableau.order: {} declared, but the order conditions give {}; "
                                     "allowed: {} (or no order key)",
                                     path, *file.declared_order, computed, computed));
    }
    return TableauRk(std::move(file.tableau), computed);
}

} // namespace odesim::cli
