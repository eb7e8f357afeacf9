#include "cli/base/tableau_methods.hpp"

#include "methods/registry.hpp"
#include "methods/tableau_library.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <span>
#include <stdexcept>
#include <utility>

namespace odesim {

namespace {

/// A tableau file read, checked against its order conditions; `path` names it in messages, and `file` is
/// the path the method is reported with (empty for the library's).
TableauRk checked(TableauFile file, const std::string& path, const std::string& reported_file) {
    const int computed = order(file.tableau);
    if (computed == 0) {
        throw TableauFileError(
            fmt::format("{}: tableau.b: the weights sum to {}, so the method is not consistent "
                        "(order 0); allowed: weights that sum to 1",
                        path, file.tableau.b.sum()));
    }
    if (file.declared_order && *file.declared_order != computed) {
        throw TableauFileError(
            fmt::format("{}: tableau.order: {} declared, but the order conditions give {}; "
                        "allowed: {} (or no order key)",
                        path, *file.declared_order, computed, computed));
    }
    return TableauRk(std::move(file.tableau), computed, reported_file);
}

} // namespace

TableauRk load_tableau(const std::string& path) {
    TableauFile file;
    try {
        file = read_tableau_file(path);
    } catch (const TableauFileError& e) {
        throw TableauFileError(e.what());
    }
    // A file may not pass for a method odesim has, unless it is that method (the library's own file, read
    // by its path): its rows would be taken for that method's.
    const std::string& name = file.tableau.name;
    std::optional<Tableau> taken;
    const char* clash = nullptr;
    if (const std::optional<AnyMethod> builtin = method_by_name(name)) {
        clash = "built-in method";
        std::visit(
            [&]<class M>(const M&) {
                if constexpr (HasTableau<M>) {
                    taken = M::tableau();
                }
            },
            *builtin);
    } else if (std::optional<TableauRk> library = library_tableau(name)) {
        clash = "library tableau";
        taken = library->tableau();
    }
    const Tableau& t = file.tableau;
    const bool same = taken && taken->stages() == t.stages() && taken->a == t.a && taken->b == t.b &&
                      taken->c == t.c; // the sizes first: Eigen compares equal sizes only
    if (clash != nullptr && !same) {
        throw TableauFileError(
            fmt::format("{}: tableau.name: '{}' is the name of the {} {}, whose coefficients "
                        "differ; allowed: a name of its own (odesim methods lists those taken)",
                        path, name, clash, name));
    }
    return checked(std::move(file), path, path);
}

namespace {

/// The library's tableaus, read once a process, all in one run of the reader (thread-safe: a function-local
/// static). A library file that fails its checks is a bug of the build, not of the command line. (A missing
/// reader, TableauReaderMissing, goes on as it is, and the next call tries again: odesim is not installed
/// whole.)
const std::vector<TableauRk>& parsed_library() {
    static const std::vector<TableauRk> parsed = [] {
        std::vector<TableauFileText> texts;
        for (const LibraryTableau& entry : tableau_library()) {
            texts.push_back(
                {std::string(entry.text), fmt::format("src/methods/tableaus/{}.toml", entry.name)});
        }
        std::vector<TableauFileRead> read = parse_tableau_files(texts);
        std::vector<TableauRk> all;
        for (std::size_t i = 0; i < read.size(); ++i) {
            try {
                if (read[i].error) {
                    throw TableauFileError(*read[i].error);
                }
                all.push_back(checked(std::move(read[i].file), texts[i].source, {}));
            } catch (const TableauFileError& e) {
                throw std::logic_error(e.what());
            }
        }
        return all;
    }();
    return parsed;
}

} // namespace

std::optional<TableauRk> library_tableau(std::string_view name) {
    const std::span<const LibraryTableau> entries = tableau_library();
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (entries[i].name == name) {
            return parsed_library()[i];
        }
    }
    return std::nullopt;
}

std::vector<TableauRk> library_tableaus() {
    return parsed_library();
}

std::string library_names() {
    std::string names;
    for (const LibraryTableau& entry : tableau_library()) {
        names += fmt::format("{}{}", names.empty() ? "" : ", ", entry.name);
    }
    return names;
}

} // namespace odesim
