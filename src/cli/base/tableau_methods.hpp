// Methods given as Butcher tableaus: a tableau file, or the library's, read (io/) and checked against
// its order conditions (analysis/), as a method to run.
#pragma once

#include "analysis/tableau.hpp"
#include "core/tableau.hpp"
#include "io/tableau_file.hpp"
#include "methods/tableau_rk.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace odesim {

/// The tableau file at `path`, read (io/tableau_file) and checked: refused with a TableauFileError naming
/// the file when its form is wrong, when its name is a built-in's or the library's with other coefficients, when the method is not consistent (Σb ≠ 1: order 0), or when it declares
/// an order the conditions refute (both numbers in the message).
TableauRk load_tableau(const std::string& path);

/// The library tableau of that name (src/methods/tableaus/NAME.toml, compiled in), checked as a file is;
/// nothing when there is none.
std::optional<TableauRk> library_tableau(std::string_view name);

/// Every library tableau, by name.
std::vector<TableauRk> library_tableaus();

/// "butcher6, dopri5, ...": the library's names, for messages.
std::string library_names();

} // namespace odesim
