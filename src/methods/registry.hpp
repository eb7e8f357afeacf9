// The explicit list of methods, and the one place where a method name becomes a type. Everything else that
// lists methods (odesim methods, --help, the error messages, the typed tests) derives from AnyMethod.
#pragma once

#include "methods/backward_euler.hpp"
#include "methods/euler.hpp"
#include "methods/heun.hpp"
#include "methods/midpoint.hpp"
#include "methods/rk4.hpp"
#include "methods/symplectic_euler.hpp"
#include "methods/tableau_rk.hpp"
#include "methods/trapezoid.hpp"
#include "methods/verlet.hpp"

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace odesim {

/// Every built-in method, in the order `odesim methods` lists them.
using BuiltinMethod =
    std::variant<Euler, SymplecticEuler, Midpoint, Heun, Rk4, Verlet, BackwardEuler, Trapezoid>;

namespace detail {
template <class Variant, class T>
struct with_alternative;
template <class... M, class T>
struct with_alternative<std::variant<M...>, T> {
    using type = std::variant<M..., T>;
};
} // namespace detail

/// A method chosen at run time: a built-in one, or a Runge–Kutta method given by its tableau (last).
using AnyMethod = detail::with_alternative<BuiltinMethod, TableauRk>::type;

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
inline constexpr auto method_infos = detail::method_infos(static_cast<BuiltinMethod*>(nullptr));

/// What is known of a method chosen at run time (a tableau method's strings are its own: valid while it
/// lives).
MethodInfo info(const AnyMethod& m);

/// The time loop of whichever method `m` holds.
template <Scene S, class Event, class Observer>
Outcome integrate(const AnyMethod& m, const S& scene, double dt_s, const Horizon& horizon, const Event& event,
                  Observer& observer) {
    return std::visit(
        [&]<class M>(const M& method) -> Outcome {
            if constexpr (std::is_same_v<M, TableauRk>) {
                return integrate(method, scene, dt_s, horizon, event, observer);
            } else if constexpr (MethodFor<M, S>) {
                return integrate<M>(scene, dt_s, horizon, event, observer);
            } else {
                // The command line refuses these first (a method that needs an affine scene).
                throw std::invalid_argument(std::string(M::name) + " needs a scene that is affine");
            }
        },
        m);
}

/// Whether `m` can step a scene of type S: every method an AffineScene; any other, the methods that need
/// only its acceleration (not the implicit ones, which solve with the linearisation, nor Verlet, whose
/// velocity update is solved exactly with it).
template <Scene S>
bool runs_on(const AnyMethod& m) {
    return std::visit(
        []<class M>(const M& method) {
            if constexpr (std::is_same_v<M, TableauRk>) {
                return AffineScene<S> || !method.implicit();
            } else {
                return MethodFor<M, S>;
            }
        },
        m);
}

/// The Butcher tableau of a Runge–Kutta method (a built-in's or a tableau method's); nothing for the
/// partitioned methods.
std::optional<Tableau> tableau_of(const AnyMethod& m);

/// `m` run from its tableau with its increments summed with compensation (TableauRk::with_compensation);
/// nothing for a method without a tableau (the partitioned ones).
std::optional<AnyMethod> compensated(const AnyMethod& m);

/// The method of that name, or nothing.
std::optional<AnyMethod> method_by_name(std::string_view name);

/// Every built-in method, in registry order.
std::vector<AnyMethod> all_methods();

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
