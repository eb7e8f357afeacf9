// A scene's flag table: each flag's name, member, unit, bounds, help and summary column, written once;
// --help, the validation and the parameter columns of summaries and sweeps all come from it.
#pragma once

#include "cli/flags.hpp"
#include "io/summary.hpp"

#include <fmt/format.h>

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>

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

/// The parameters' columns, in the table's order.
template <class Flags>
void add_parameter_columns(Summary& s, const Flags& flags, std::span<const SceneFlag<Flags>> table) {
    for (const SceneFlag<Flags>& f : table) {
        if (!f.column.empty()) {
            s.add(std::string(f.column), flags.*std::get<double Flags::*>(f.member));
        }
    }
}

} // namespace odesim::cli
