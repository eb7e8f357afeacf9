// The registry's functions that are not templates, compiled once rather than in every translation unit
// that includes the registry.
#include "methods/registry.hpp"

namespace odesim {

MethodInfo info(const AnyMethod& m) {
    if (const auto* t = std::get_if<TableauRk>(&m)) {
        return {t->name(), t->summary(), t->order(), t->stages(), t->implicit(), false, true};
    }
    return method_infos[m.index()];
}

std::optional<Tableau> tableau_of(const AnyMethod& m) {
    return std::visit(
        []<class M>(const M& method) -> std::optional<Tableau> {
            if constexpr (std::is_same_v<M, TableauRk>) {
                return method.tableau();
            } else if constexpr (HasTableau<M>) {
                return M::tableau();
            } else {
                return std::nullopt;
            }
        },
        m);
}

std::optional<AnyMethod> compensated(const AnyMethod& m) {
    if (const auto* t = std::get_if<TableauRk>(&m)) {
        return AnyMethod(t->with_compensation());
    }
    if (const std::optional<Tableau> t = tableau_of(m)) {
        return AnyMethod(TableauRk(*t, info(m).order).with_compensation());
    }
    return std::nullopt;
}

std::optional<AnyMethod> method_by_name(std::string_view name) {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        std::optional<AnyMethod> found;
        ((method_infos[I].name == name ? (void)found.emplace(std::in_place_index<I>) : (void)0), ...);
        return found;
    }
    (std::make_index_sequence<std::variant_size_v<BuiltinMethod>>{});
}

std::vector<AnyMethod> all_methods() {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
        return std::vector<AnyMethod>{AnyMethod(std::in_place_index<I>)...};
    }
    (std::make_index_sequence<std::variant_size_v<BuiltinMethod>>{});
}

} // namespace odesim
