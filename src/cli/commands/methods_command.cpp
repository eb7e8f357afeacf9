// `odesim methods`: the registry and the tableau library as CSV, with the tableau analysis of every method
// that has a tableau;
// `odesim methods --check FILE`: that analysis of a tableau file.
#include "cli/base/command.hpp"
#include "cli/base/errors.hpp"
#include "cli/base/tableau_methods.hpp"
#include "cli/flags/flags.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

namespace odesim::cli {
namespace {

/// The analysis columns of `odesim methods`.
constexpr const char* analysis_header = "kind,stage_order,real_axis_limit,imag_axis_limit,a_stable,l_stable,"
                                        "error_constant,principal_error_norm,embedded_order,embedded_real_axis_limit";

/// A stable interval's end, to 10 significant digits (the analysis finds it to 10⁻¹² relative); empty when
/// the interval is unbounded or there is no R(z).
std::string limit_text(const std::optional<double>& limit) {
    return limit ? fmt::format("{:.10g}", *limit) : std::string();
}

/// An error constant to 12 significant digits (the analysis sums a few dozen products of coefficients, to
/// about 10⁻¹⁵ relative); empty when there is none.
std::string constant_text(const std::optional<double>& c) {
    return c ? fmt::format("{:.12g}", *c) : std::string();
}

/// The analysis_header's columns of a tableau; the embedded ones empty for a method that is not a pair.
std::string analysis_columns(const TableauAnalysis& a) {
    return fmt::format("{},{},{},{},{},{},{},{},{},{}", to_string(a.kind), a.stage_order,
                       limit_text(a.stability.real_axis_limit), limit_text(a.stability.imag_axis_limit),
                       a.stability.a_stable, a.stability.l_stable, constant_text(a.error_constant),
                       constant_text(a.principal_error_norm),
                       a.embedded ? fmt::to_string(a.embedded->order) : std::string(),
                       a.embedded ? limit_text(a.embedded->real_axis_limit) : std::string());
}

/// The same columns of a built-in method: from its tableau; a partitioned method has none, so only its
/// kind is known and the rest is left empty.
template <Method M>
std::string analysis_columns() {
    if constexpr (HasTableau<M>) {
        return analysis_columns(analyse(M::tableau()));
    } else {
        return fmt::format("{},,,,,,,,,", M::implicit ? "implicit" : "explicit");
    }
}

/// The built-in methods, then the library's tableaus.
template <Method... M>
void print_methods(std::variant<M...>*) {
    fmt::print("name,order,stages,implicit,symplectic,{},source,description\n", analysis_header);
    (fmt::print("{},{},{},{},{},{},built-in,\"{}\"\n", M::name, M::order, M::stages, M::implicit,
                M::symplectic, analysis_columns<M>(), M::summary),
     ...);
    for (const TableauRk& t : library_tableaus()) {
        fmt::print("{},{},{},{},false,{},library,\"{}\"\n", t.name(), t.order(), t.stages(), t.implicit(),
                   analysis_columns(analyse(t.tableau())), t.summary());
    }
}

struct MethodsOptions {
    std::string check; ///< --check FILE; empty: list the methods
};

} // namespace

Runner setup_methods(CLI::App& app) {
    auto opt = std::make_shared<MethodsOptions>();
    add_path(app, "--check", opt->check,
             "instead of the list, the analysis of the Butcher tableau file PATH");
    return {[] { return std::string_view{}; },
            [opt](const RunBounds&) {
                if (opt->check.empty()) {
                    print_methods(static_cast<BuiltinMethod*>(nullptr));
                    return int{exit_ok};
                }
                const Tableau t = load_tableau(opt->check).tableau();
                const TableauAnalysis a = analyse(t);
                // name,stages,kind,order, then the analysis columns after kind
                const std::string columns = analysis_columns(a);
                fmt::print(
                    "name,stages,kind,order,{}\n{},{},{},{},{}\n",
                    std::string_view(analysis_header).substr(std::string_view(analysis_header).find(',') + 1),
                    t.name, t.stages(), to_string(a.kind), a.order, columns.substr(columns.find(',') + 1));
                return int{exit_ok};
            }};
}

} // namespace odesim::cli
