// `odesim stability cannon|spring`: the largest stable step of each method, from theory (its stability
// function on the scene's eigenvalues) and measured (bisection on bounded runs), side by side;
// `odesim stability --region METHOD`: |R(z)| on a grid of the complex plane; `odesim stability --map
// METHOD`: the stable region measured, by running a spring at every z of a grid (analysis/stability_map).
#include "analysis/stability_map.hpp"
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/stability_limits.hpp"
#include "io/ordered_rows.hpp"
#include "io/output_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include <thread>

namespace odesim::cli {

namespace {

/// The grid of --region, by default wide enough for backward Euler's circle |z - 1| = 1.
constexpr const char* default_re = "-5:3:161";
constexpr const char* default_im = "-4:4:161";

/// The grid of --map: the left upper quarter, where a damped spring's eigenvalues lie.
constexpr const char* default_map_re = "-4:0:201";
constexpr const char* default_map_im = "0:4:201";

struct RegionOptions {
    std::optional<AnyMethod> method; ///< none: no region
    std::optional<AnyMethod> map;    ///< none: no map
    std::vector<double> re;          ///< empty: not given (each has its default)
    std::vector<double> im;
    std::int64_t steps = 1000; ///< of each map point's run
    std::string output_path = "-";
};

/// The rows of a measured map, one per z (Im slowest), for write_in_order.
struct MapRows {
    const AnyMethod& method;
    std::string name;
    const std::vector<double>& re;
    const std::vector<double>& im;
    std::int64_t steps;
    using Cache = int; // nothing to keep between rows

    std::size_t rows() const { return re.size() * im.size(); }
    std::string line(std::size_t r, Cache& /*unused*/) const {
        const std::complex<double> z(re[r % re.size()], im[r / re.size()]);
        const MapPoint p =
            measure_map_point(z, steps, [&](const Spring& spring, const Horizon& h, TenthsObserver& obs) {
                return integrate(method, spring, 1.0, h, NoEvent{}, obs);
            });
        std::string theory;
        std::visit(
            [&]<class M>(const M& m) {
                if constexpr (std::is_same_v<M, TableauRk> || HasStabilityFunction<M>) {
                    const double r_abs = std::abs(m.stability(z));
                    theory = std::isfinite(r_abs) ? fmt::format("{}", r_abs) : "";
                }
            },
            method);
        const std::string head = r == 0 ? "method,re,im,bounded,growth_per_step,theory_abs_r\n" : "";
        return fmt::format("{}{},{},{},{},{},{}\n", head, name, z.real(), z.imag(), p.bounded,
                           p.growth_per_step, theory);
    }
};

/// The measured map of --map, every point on its own run, on every core.
int run_map(const RegionOptions& opt) {
    const std::vector<double> re = opt.re.empty() ? linear_grid_values(default_map_re) : opt.re;
    const std::vector<double> im = opt.im.empty() ? linear_grid_values(default_map_im) : opt.im;
    if (re.back() > 0.0) {
        throw UsageError(
            fmt::format("--re: {} reaches Re z > 0; allowed: a map's grid with HI <= 0 (a damped "
                        "spring's eigenvalues)",
                        re.back()));
    }
    if (im.front() < 0.0) {
        throw UsageError(fmt::format("--im: {} reaches Im z < 0; allowed: a map's grid with LO >= 0 (the "
                                     "map is symmetric)",
                                     im.front()));
    }
    const MapRows rows{*opt.map, std::string(info(*opt.map).name), re, im, opt.steps};
    OutputFile out(opt.output_path);
    write_in_order(rows, std::max(1U, std::thread::hardware_concurrency()), out);
    out.commit();
    return exit_ok;
}

/// How far a measured limit may lie from a finite theory limit without a warning: the measurement is within
/// 0.1 % below the boundary it finds, and the criterion's growth of 100 over 20,000 steps moves that boundary
/// above theory's by 1 to 2 % on these scenes (tests/cli/stability_limits_test.cpp).
constexpr double measured_agreement = 0.05;

/// What a measured limit that theory does not predict says, or "" when they agree: the linear theory is
/// exact on these scenes, so a disagreement beyond the criterion's reach is a fault of the method's step or
/// its declared stability function.
template <SceneSetup Setup>
std::string disagreement(const Setup& setup, const AnyMethod& method, const StabilityLimits& limits,
                         const StabilityCriterion& criterion) {
    const auto& [theory, measured] = limits;
    if (theory.kind != StabilityKind::finite || measured.capped ||
        std::abs(measured.dt_max_s / theory.dt_max_s - 1.0) <= measured_agreement) {
        return {};
    }
    // past theory's limit, the growth per step at the measured limit, and over the measured runs
    const double r = step_stability(setup, method, measured.dt_max_s).amplification_per_step;
    return fmt::format("measured {:.3g} x theory: weakly unstable there ({:.6g} per step, {:.3g}-fold over "
                       "{} steps), too slowly for the error to exceed {} x the motion",
                       measured.dt_max_s / theory.dt_max_s, r,
                       std::pow(r, static_cast<double>(criterion.horizon_steps)), criterion.horizon_steps,
                       criterion.error_factor);
}

/// How to read a measured limit that is not theory's finite one.
std::string limit_note(const StabilityLimits& limits) {
    if (limits.measured.capped) {
        return "bounded at every step tried; measured_dt_max_s is the largest tried";
    }
    if (limits.theory.kind == StabilityKind::none) {
        return "grows at every step: the measured figure is where the growth over the horizon exceeds the "
               "criterion, and shrinks as the horizon grows";
    }
    if (limits.theory.kind == StabilityKind::unconditional) {
        return "A-stable here: the measured figure is where accuracy, not stability, fails the criterion";
    }
    return {};
}

/// The study's row of one method: theory's limit, the measured one, and the study's own verdict.
template <SceneSetup Setup>
Summary stability_row(const Setup& setup, const AnyMethod& method, double tau_s,
                      const StabilityCriterion& criterion) {
    const StabilityLimits limits = stability_limits(setup, method, tau_s, criterion);
    const auto& [theory, measured] = limits;
    Summary row;
    row.add("scene", std::string(Setup::name));
    row.add("method", std::string(info(method).name));
    row.add("theory", to_string(theory.kind));
    row.add("theory_dt_max_s", only_if(theory.kind == StabilityKind::finite, theory.dt_max_s));
    row.add("measured_dt_max_s", measured.dt_max_s);
    row.add("criterion", fmt::format("max_n |p_n - p(t_n)| <= {} x max(max_n |p(t_n)|, 1 m) over {} steps",
                                     criterion.error_factor, criterion.horizon_steps));
    // The step times the step count, to the 15 digits a product of two such numbers holds: 1600, not
    // 1600.0000000000002.
    row.add(
        "horizon_s",
        std::strtod(
            fmt::format("{:.15g}", measured.dt_max_s * static_cast<double>(criterion.horizon_steps)).c_str(),
            nullptr));
    row.add("note", limit_note(limits));
    row.add("warning", disagreement(setup, method, limits, criterion));
    add_parameter_columns(row, setup); // what ran, as a sweep's rows say it
    return row;
}

template <SceneSetup Setup>
int run_stability(const Setup& setup, const StudyOptions& opt) {
    using S = typename Setup::SceneType;
    const Linearisation<S::dim> lin = setup.scene.linearisation();
    const double tau = characteristic_time_s(lin, setup.span_s() / 10);
    const StabilityCriterion criterion;
    if (opt.max_steps < criterion.horizon_steps) {
        throw UsageError(
            fmt::format("--max-steps: {}; allowed: at least {}, the steps of each of the stability "
                        "study's measured runs",
                        opt.max_steps, criterion.horizon_steps));
    }
    std::vector<Summary> rows;
    for (const AnyMethod& method : opt.methods) {
        rows.push_back(stability_row(setup, method, tau, criterion));
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

/// |R(z)| of the region's method on its grid.
int run_region(RegionOptions region) {
    if (region.re.empty()) {
        region.re = linear_grid_values(default_re);
    }
    if (region.im.empty()) {
        region.im = linear_grid_values(default_im);
    }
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

/// `odesim stability`: --region's |R(z)|, --map's measured region (both of a method, on a grid of z), or
/// the study of a scene.
int run_stability_command(const StudyOptions& opt, const RegionOptions& region,
                          const std::vector<std::string>& given, const RunBounds& bounds) {
    for (const char* flag : {"--re", "--im", "--steps"}) {
        if (std::find(given.begin(), given.end(), flag) != given.end() && !region.method && !region.map) {
            throw UsageError(fmt::format("{} requires --region or --map", flag));
        }
    }
    if (region.method && region.map) {
        throw UsageError("--region excludes --map; allowed: one of them");
    }
    if (region.map || region.method) {
        // a grid of z (its points bounded), of a method and not of a scene
        const char* flag = region.map ? "--map" : "--region";
        check_points(region.re.size(), "--re", bounds);
        check_points(region.im.size(), "--im", bounds);
        if (region.map && region.steps > bounds.max_steps) {
            throw UsageError(fmt::format("--steps: {} steps a point; allowed: at most {} in this bounded run",
                                         region.steps, bounds.max_steps));
        }
        if (!opt.scene.given().empty()) {
            throw UsageError(fmt::format("{}: a {} is of a method, not a scene; allowed: odesim stability {} "
                                         "METHOD, or odesim stability {}",
                                         flag, region.map ? "map" : "region", flag, scene_names("|")));
        }
        return region.map ? run_map(region) : run_region(region);
    }
    if (opt.scene.given().empty()) {
        throw UsageError(fmt::format("stability: a scene or --region is required; allowed: odesim stability "
                                     "{}, or odesim stability --region METHOD",
                                     scene_names("|")));
    }
    return with_scene(opt, "stability", [&](const auto& setup) { return run_stability(setup, opt); });
}

} // namespace

Runner setup_stability(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    auto region = std::make_shared<RegionOptions>();
    // the methods list, but no steps: the steps are what the study finds
    add_study(app, *opt, {.methods = true, .dt = false, .dt_default = {}}, {});
    add_method_with_stability_function(app, "--region", region->method,
                                       "print |R(z)| on a grid for this Runge-Kutta method");
    add_optional_method(
        app, "--map", region->map,
        "measure the stable region of this method (any): a damped spring run at every z of a grid");
    add_grid(app, "--re", region->re,
             fmt::format("real axis of the grid, LO:HI:N (--map: {})", default_map_re), default_re);
    add_grid(app, "--im", region->im,
             fmt::format("imaginary axis of the grid, LO:HI:N (--map: {})", default_map_im), default_im);
    add_whole(app, "--steps", region->steps, "--map: steps of each point's run", 10, 1'000'000'000);
    add_path(app, "-o,--output", region->output_path, "CSV path for --region or --map; - is stdout");
    return study_runner(opt, [opt, region, &app](const RunBounds& bounds) {
        return run_stability_command(*opt, *region, given_in_order(app), bounds);
    });
}

} // namespace odesim::cli
