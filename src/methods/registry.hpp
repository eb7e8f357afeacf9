// The explicit list of methods, and the one place where a method name becomes a type. Everything else that
// lists methods (odesim methods, --help, the error messages, the typed tests) derives from AnyMethod.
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
#include <vector>

namespace odesim {

/// Every method, in the order `odesim methods` lists them.
using AnyMethod = std::variant<Euler, SymplecticEuler, Midpoint, Heun, Rk4, Verlet, BackwardEuler, Trapezoid>;

/// What the CLI and the reports show of a method.
struct MethodInfo {
    std::string_view name;
    std::string_view summary;
    int order;
    int stages;
    bool implicit;
    bool symplectic;
    bool has_stability_function; ///< a scalar R(z); the partitioned methods have a 2×2 matrix instead
};

namespace detail {
template <Method M>
constexpr MethodInfo info_of() {
    return {M::name, M::summary, M::order, M::stages, M::implicit, M::symplectic, HasStabilityFunction<M>};
}
template <Method... M>
constexpr std::array<MethodInfo, sizeof...(M)> method_infos(std::variant<M...>*) {
    return {info_of<M>()...};
}
} // namespace detail

/// The registry's methods, in its order.
inline constexpr auto method_infos = detail::method_infos(static_cast<AnyMethod*>(nullptr));

/// What is known of a method chosen at run time.
constexpr const MethodInfo& info(const AnyMethod& m) {
    return method_infos[m.index()];
}

/// The method of that name, or nothing.
inline std::optional<AnyMethod> method_by_name(std::string_view name) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        std::optional<AnyMethod> found;
        ((method_infos[I].name == name ? (void)found.emplace(std::in_place_index<I>) : (void)0), ...);
        return found;
    }
    (std::make_index_sequence<std::variant_size_v<AnyMethod>>{});
}

/// Every method, in registry order.
inline std::vector<AnyMethod> all_methods() {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        return std::vector<AnyMethod>{AnyMethod(std::in_place_index<I>)...};
    }
    (std::make_index_sequence<std::variant_size_v<AnyMethod>>{});
}

/// "euler, symplectic-euler, ..." for error messages and --help: every method, or those `keep` keeps.
template <class Keep = bool (*)(const MethodInfo&)>
std::string method_names(Keep keep = [](const MethodInfo&) { return true; }) {
    std::string out;
    for (const MethodInfo& m : method_infos) {
        if (keep(m)) {
            out += out.empty() ? "" : ", ";
            out += m.name;
        }
    }
    return out;
}

} // namespace odesim
