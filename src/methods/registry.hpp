// The explicit list of methods, and the one place where a method name becomes a type.
#pragma once

#include "methods/backward_euler.hpp"
#include "methods/euler.hpp"
#include "methods/heun.hpp"
#include "methods/midpoint.hpp"
#include "methods/rk4.hpp"
#include "methods/symplectic_euler.hpp"
#include "methods/trapezoid.hpp"
#include "methods/verlet.hpp"

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace odesim {

/// Every method, in the order `odesim methods` lists them.
using AnyMethod = std::variant<Euler, SymplecticEuler, Midpoint, Heun, Rk4, Verlet, BackwardEuler, Trapezoid>;

namespace detail {
template <class... M>
constexpr bool all_methods(std::variant<M...>*) {
    return (Method<M> && ...);
}
} // namespace detail
static_assert(detail::all_methods(static_cast<AnyMethod*>(nullptr)), "every alternative is a Method");

/// What the CLI and the reports show of a method.
struct MethodInfo {
    std::string_view name;
    std::string_view summary;
    int order;
    int stages;
    bool implicit;
    bool symplectic;
};

namespace detail {
template <std::size_t... I>
constexpr auto method_infos(std::index_sequence<I...>) {
    return std::array<MethodInfo, sizeof...(I)>{MethodInfo{
        std::variant_alternative_t<I, AnyMethod>::name, std::variant_alternative_t<I, AnyMethod>::summary,
        std::variant_alternative_t<I, AnyMethod>::order, std::variant_alternative_t<I, AnyMethod>::stages,
        std::variant_alternative_t<I, AnyMethod>::implicit,
        std::variant_alternative_t<I, AnyMethod>::symplectic}...};
}

template <std::size_t... I>
std::optional<AnyMethod> method_by_name(std::string_view name, std::index_sequence<I...>) {
    std::optional<AnyMethod> found;
    ((std::variant_alternative_t<I, AnyMethod>::name == name ? (void)found.emplace(std::in_place_index<I>)
                                                             : (void)0),
     ...);
    return found;
}
} // namespace detail

inline constexpr auto method_infos =
    detail::method_infos(std::make_index_sequence<std::variant_size_v<AnyMethod>>{});

/// The method of that name, or nothing.
inline std::optional<AnyMethod> method_by_name(std::string_view name) {
    return detail::method_by_name(name, std::make_index_sequence<std::variant_size_v<AnyMethod>>{});
}

/// "euler, symplectic-euler, ..." for error messages and --help.
inline std::string method_names() {
    std::string out;
    for (const MethodInfo& m : method_infos) {
        out += out.empty() ? "" : ", ";
        out += m.name;
    }
    return out;
}

} // namespace odesim
