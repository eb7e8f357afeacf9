// The library of classic Butcher tableaus: the files of src/methods/tableaus/, compiled in (CMake writes
// their text into a generated source), so that a library method and a user's file take one path, the
// tableau file reader's.
#pragma once

#include <span>
#include <string_view>

namespace odesim {

struct LibraryTableau {
    std::string_view name; ///< the file's name without .toml, which is also its tableau's name
    std::string_view text; ///< the file
};

/// Every library tableau, by name.
std::span<const LibraryTableau> tableau_library();

} // namespace odesim
