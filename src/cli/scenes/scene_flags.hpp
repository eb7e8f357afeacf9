// A scene's flag table: each flag's name, member, unit, bounds, help and summary column, written once;
// --help, the validation and the parameter columns of summaries and sweeps all come from it.
#pragma once

#include "cli/flags/flags.hpp"
#include "io/summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace odesim::cli {

/// One flag of a scene whose values are of type Flags: a number within an interval, or a point X,Z.
template <class Flags>
struct SceneFlag {
    std::string_view name;                                                 ///< "--mass"
    std::variant<double Flags::*, std::optional<PointXz> Flags::*> member; ///< where the value goes
    std::string_view unit;       ///< "kg", shown after the help in parentheses; empty: none
    Interval allowed;            ///< of a number
    std::string_view help;       ///< may be empty: the unit alone
    std::string_view column;     ///< the parameter's summary column, e.g. "mass_kg"; empty: not a parameter
    std::string_view needs = {}; ///< a flag this one means nothing without ("--target"); empty: none
};

/// Declares the table's flags on `app`, storing into `flags`; a number's default is its initial value.
template <class Flags>
void add_scene_flags(CLI::App& app, Flags& flags, std::span<const SceneFlag<Flags>> table) {
    for (const SceneFlag<Flags>& f : table) {
        const std::string help = f.unit.empty()   ? std::string(f.help)
                                 : f.help.empty() ? fmt::format("({})", f.unit)
                                                  : fmt::format("{} ({})", f.help, f.unit);
        if (const auto* number = std::get_if<double Flags::*>(&f.member)) {
            add_number(app, f.name, flags.**number, help, f.allowed);
        } else {
            add_point(app, f.name, flags.*std::get<std::optional<PointXz> Flags::*>(f.member), help);
        }
    }
    for (const SceneFlag<Flags>& f : table) {
        if (!f.needs.empty()) {
            needs(app, f.name, f.needs);
        }
    }
}

/// A sweep's scene flags: each number flag may take several values (a list or a range), and the grid is
/// the product of them all.
template <class Flags>
struct SceneGrid {
    Flags base;                              ///< the defaults, and the point flags (--target) as given
    std::vector<std::vector<double>> values; ///< per table entry, the values given; empty: not given
    std::vector<std::size_t> order;          ///< the entries given, the first given first (varies slowest)

    /// The number of scene points: the product of the given entries' value counts (1 when none).
    std::size_t points() const {
        std::size_t n = 1;
        for (std::size_t i : order) {
            n *= values[i].size();
        }
        return n;
    }

    /// The flags of scene point p (0 ≤ p < points()): the last entry of `order` varies fastest.
    Flags at(std::size_t p, std::span<const SceneFlag<Flags>> table) const {
        Flags f = base;
        for (std::size_t k = order.size(); k-- > 0;) {
            const std::vector<double>& v = values[order[k]];
            f.*std::get<double Flags::*>(table[order[k]].member) = v[p % v.size()];
            p /= v.size();
        }
        return f;
    }

    /// Sets `order` from the long names given on the command line, in their order; entries with values
    /// that the command line did not give (a scenario file's) follow, in the table's order.
    void order_by(const std::vector<std::string>& given, std::span<const SceneFlag<Flags>> table) {
        order.clear();
        for (const std::string& name : given) {
            for (std::size_t i = 0; i < table.size(); ++i) {
                if (table[i].name == name && !values[i].empty()) {
                    order.push_back(i);
                }
            }
        }
        for (std::size_t i = 0; i < table.size(); ++i) {
            if (!values[i].empty() && std::find(order.begin(), order.end(), i) == order.end()) {
                order.push_back(i);
            }
        }
    }
};

/// Declares the table's flags on a sweep's (sub)command: each number a value, a list or a range, stored
/// in `grid`; a point one value, as on a run.
template <class Flags>
void add_scene_grid_flags(CLI::App& app, SceneGrid<Flags>& grid, std::span<const SceneFlag<Flags>> table) {
    grid.values.assign(table.size(), {});
    for (std::size_t i = 0; i < table.size(); ++i) {
        const SceneFlag<Flags>& f = table[i];
        const std::string unit = f.unit.empty() ? std::string() : fmt::format(" ({})", f.unit);
        if (const auto* number = std::get_if<double Flags::*>(&f.member)) {
            add_values(app, f.name, grid.values[i],
                       fmt::format("{}{}: a value, V,V,... or LO:HI:N[:log]", f.help, unit), f.allowed,
                       fmt::format("{}", grid.base.**number));
        } else {
            add_point(app, f.name, grid.base.*std::get<std::optional<PointXz> Flags::*>(f.member),
                      std::string(f.help));
        }
    }
    for (const SceneFlag<Flags>& f : table) {
        if (!f.needs.empty()) {
            needs(app, f.name, f.needs);
        }
    }
}

/// The parameters' columns, in the table's order.
template <class Flags>
void add_parameter_columns(Summary& s, const Flags& flags, std::span<const SceneFlag<Flags>> table) {
    for (const SceneFlag<Flags>& f : table) {
        if (!f.column.empty()) {
            s.add(f.column, flags.*std::get<double Flags::*>(f.member));
        }
    }
}

} // namespace odesim::cli
