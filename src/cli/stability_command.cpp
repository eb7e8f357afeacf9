// `odesim stability cannon|spring`: the largest stable step of each method, from theory (its stability
// function on the scene's eigenvalues) and measured (bisection on bounded runs), side by side;
// `odesim stability --region METHOD`: |R(z)| on a grid of the complex plane.
#include "cli/command.hpp"
#include "cli/flags.hpp"
#include "cli/stability_limits.hpp"
#include "cli/study.hpp"

#include <fmt/format.h>

namespace odesim::cli {

namespace {

/// The grid of --region, by default wide enough for backward Euler's circle |z - 1| = 1.
constexpr const char* default_re = "-5:3:161";
constexpr const char* default_im = "-4:4:161";

struct RegionOptions {
    std::optional<AnyMethod> method; ///< none: no region
    std::vector<double> re = linear_grid_values(default_re);
    std::vector<double> im = linear_grid_values(default_im);
    std::string output_path = "-";
};

template <SceneSetup Setup>
int run_stability(const Setup& setup, const StudyOptions& opt) {
    using S = typename Setup::SceneType;
    const Linearisation<S::dim> lin = setup.scene.linearisation();
    const double tau = characteristic_time_s(lin, setup.span_s() / 10);
    const StabilityCriterion criterion;
    const std::string criterion_text =
        fmt::format("max_n |p_n - p(t_n)| <= {} x max(max_n |p(t_n)|, 1 m) over {} steps",
                    criterion.error_factor, criterion.horizon_steps);
    std::vector<Summary> rows;
    for (const AnyMethod& method : opt.methods) {
        const auto [theory, measured] = stability_limits(setup, method, tau, criterion);
        Summary row;
        row.add("scene", std::string(Setup::name));
        row.add("method", std::string(info(method).name));
        row.add("theory", to_string(theory.kind));
        row.add("theory_dt_max_s", only_if(theory.kind == StabilityKind::finite, theory.dt_max_s));
        row.add("measured_dt_max_s", measured.dt_max_s);
        row.add("criterion", criterion_text);
        row.add("horizon_s", measured.dt_max_s * static_cast<double>(criterion.horizon_steps));
        std::string note;
        if (measured.capped) {
            note = "bounded at every step tried; measured_dt_max_s is the largest tried";
        } else if (theory.kind == StabilityKind::none) {
            note = "grows at every step: the measured figure is where the growth over the horizon exceeds "
                   "the criterion, and shrinks as the horizon grows";
        } else if (theory.kind == StabilityKind::unconditional) {
            note = "A-stable here: the measured figure is where accuracy, not stability, fails the criterion";
        }
        row.add("note", note);
        rows.push_back(std::move(row));
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

/// |R(z)| of the region's method on its grid.
int run_region(const RegionOptions& region) {
    std::vector<Summary> rows;
    std::visit(
        [&]<class M>(const M& m) {
            if constexpr (std::is_same_v<M, TableauRk> || HasStabilityFunction<M>) {
                const std::string name(info(*region.method).name);
                for (double y : region.im) {
                    for (double x : region.re) {
                        Summary row;
                        row.add("method", name);
                        row.add("re", x);
                        row.add("im", y);
                        row.add("abs_r", std::abs(m.stability({x, y})));
                        rows.push_back(std::move(row));
                    }
                }
            }
        },
        *region.method);
    write_table(rows, region.output_path);
    return exit_ok;
}

} // namespace

Runner setup_stability(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    auto region = std::make_shared<RegionOptions>();
    // the methods list, but no steps: the steps are what the study finds
    add_study(app, *opt, {.methods = true, .dt = false}, {});
    add_method_with_stability_function(app, "--region", region->method,
                                       "print |R(z)| on a grid for this Runge-Kutta method");
    add_grid(app, "--re", region->re, "real axis of the grid, LO:HI:N", default_re);
    add_grid(app, "--im", region->im, "imaginary axis of the grid, LO:HI:N", default_im);
    add_path(app, "-o,--output", region->output_path, "CSV path for --region; - is stdout");
    for (const char* grid : {"--re", "--im"}) {
        needs(app, grid, "--region"); // the grid of the region, and of nothing else
    }
    return study_runner(opt, [opt, region](const RunBounds& bounds) {
        if (region->method) {
            check_points(region->re.size(), "--re", bounds);
            check_points(region->im.size(), "--im", bounds);
            if (!opt->scene.given().empty()) {
                throw UsageError(
                    fmt::format("--region: a region is of a method, not a scene; allowed: odesim "
                                "stability --region METHOD, or odesim stability {}",
                                scene_names("|")));
            }
            return run_region(*region);
        }
        if (opt->scene.given().empty()) {
            throw UsageError(
                fmt::format("stability: a scene or --region is required; allowed: odesim stability "
                            "{}, or odesim stability --region METHOD",
                            scene_names("|")));
        }
        return with_scene(*opt, "stability", [&](const auto& setup) { return run_stability(setup, *opt); });
    });
}

} // namespace odesim::cli
