// Methods given as Butcher tableaus: a tableau file read and checked against its order conditions, and
// the analysis `odesim methods` prints for every method that has a tableau.
#pragma once

#include "analysis/tableau.hpp"
#include "core/tableau.hpp"
#include "methods/tableau_rk.hpp"

#include <string>

namespace odesim::cli {

/// What the analysis of a tableau finds.
struct TableauAnalysis {
    TableauKind kind;
    int order;
    int stage_order;
    TableauStability stability;
};

TableauAnalysis analyse(const Tableau& t);

/// The tableau file at `path`, read (io/tableau_file) and checked: refused with a UsageError naming the
/// file when its form is wrong, when the method is not consistent (Σb ≠ 1: order 0), or when it declares
/// an order the conditions refute (both numbers in the message).
TableauRk load_tableau(const std::string& path);

} // namespace odesim::cli
