// `odesim stability cannon|spring`: the largest stable step of each method, from theory (its stability
// function on the scene's eigenvalues) and measured (bisection on bounded runs), side by side;
// `odesim stability --region METHOD`: |R(z)| on a grid of the complex plane.
#include "analysis/stability.hpp"
#include "cli/commands.hpp"
#include "cli/study_options.hpp"
#include "cli/validators.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

namespace odesim::cli {

namespace {

template <class Setup>
int run_stability(const Setup& setup, const StudyOptions& opt) {
    using S = typename Setup::SceneType;
    const Linearisation<S::dim> lin = setup.scene.linearisation();
    const double tau = characteristic_time_s(lin, setup.span_s() / 10);
    const StabilityCriterion criterion;
    const std::string criterion_text =
        fmt::format("max_n |p_n - p(t_n)| <= {} x max(max_n |p(t_n)|, 1 m) over {} steps",
                    criterion.error_factor, criterion.horizon_steps);
    std::vector<Summary> rows;
    for (const std::string& name : opt.method_names()) {
        std::visit(
            [&]<Method M>(M) {
                const StabilityTheory theory = theory_limit<M>(lin, tau);
                const StabilityMeasurement measured = measured_limit<M>(setup.scene, tau, criterion);
                Summary row;
                row.add("scene", std::string(Setup::name));
                row.add("method", std::string(M::name));
                row.add("theory", to_string(theory.kind));
                theory.kind == StabilityKind::finite ? row.add("theory_dt_max_s", theory.dt_max_s)
                                                     : row.add("theory_dt_max_s", SummaryValue{});
                row.add("measured_dt_max_s", measured.dt_max_s);
                row.add("criterion", criterion_text);
                row.add("horizon_s", measured.dt_max_s * static_cast<double>(criterion.horizon_steps));
                std::string note;
                if (measured.capped) {
                    note = "bounded at every step tried; measured_dt_max_s is the largest tried";
                } else if (theory.kind == StabilityKind::none) {
                    note = "grows at every step: the measured figure is where the growth over the horizon "
                           "exceeds the criterion, and shrinks as the horizon grows";
                } else if (theory.kind == StabilityKind::unconditional) {
                    note = "A-stable here: the measured figure is where accuracy, not stability, fails the "
                           "criterion";
                }
                row.add("note", note);
                rows.push_back(std::move(row));
            },
            *method_by_name(name));
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

void setup_stability(CLI::App& app, StudyOptions& opt, RegionOptions& region) {
    // the methods list, but no steps: the steps are what the study finds
    add_study(app, opt, {true, false}, {});
    app.add_option("--region", region.method, "print |R(z)| on a grid for this Runge-Kutta method")
        ->check(method_with_stability_function());
    app.add_option("--re", region.re, "real axis of the grid, LO:HI:N")
        ->check(linear_grid())
        ->capture_default_str();
    app.add_option("--im", region.im, "imaginary axis of the grid, LO:HI:N")
        ->check(linear_grid())
        ->capture_default_str();
    app.add_option("-o,--output", region.output_path, "CSV path for --region; - is stdout")
        ->capture_default_str();
}

int run_stability(const StudyOptions& opt, const RegionOptions& region) {
    if (!region.method.empty()) {
        if (opt.cannon_app->parsed() || opt.spring_app->parsed()) {
            throw UsageError(
                "--region: a region is of a method, not a scene; allowed: odesim stability --region "
                "METHOD, or odesim stability cannon|spring");
        }
        const std::vector<double> re = parse_linear_grid(region.re);
        const std::vector<double> im = parse_linear_grid(region.im);
        std::vector<Summary> rows;
        std::visit(
            [&]<Method M>(M) {
                if constexpr (HasStabilityFunction<M>) {
                    for (double y : im) {
                        for (double x : re) {
                            Summary row;
                            row.add("method", std::string(M::name));
                            row.add("re", x);
                            row.add("im", y);
                            row.add("abs_r", std::abs(M::stability({x, y})));
                            rows.push_back(std::move(row));
                        }
                    }
                }
            },
            *method_by_name(region.method));
        write_table(rows, region.output_path);
        return exit_ok;
    }
    if (!opt.cannon_app->parsed() && !opt.spring_app->parsed()) {
        throw UsageError(
            "stability: a scene or --region is required; allowed: odesim stability cannon|spring, or "
            "odesim stability --region METHOD");
    }
    return with_scene(opt, "stability", [&](const auto& setup) { return run_stability(setup, opt); });
}

} // namespace odesim::cli
