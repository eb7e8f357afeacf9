// `odesim aim`: the elevation (or the powder) that lands a shot on --target, solved on the simulated flight
// of the chosen method and step, with the closed form's answer beside it.
#include "analysis/fire_control.hpp"
#include "cli/cannon_setup.hpp"
#include "cli/command.hpp"
#include "cli/flags.hpp"
#include "cli/run_options.hpp"
#include "cli/stability_limits.hpp"
#include "cli/study.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace odesim::cli {

namespace {

constexpr double deg_per_rad = 180.0 / std::numbers::pi;
/// Elevations are searched in [min_elevation_deg, 90]: at 0 the shot never leaves the ground.
constexpr double min_elevation_deg = 1e-6;

struct AimOptions {
    CannonSetup::Flags scene;
    std::string solve = "elevation";
    std::string arc = "low";
    AnyMethod method = Rk4{};
    double dt_s = 0.01;
    std::string output_path = "-";
    std::int64_t max_steps = 1'000'000'000;
};

struct Solution {
    std::string arc;
    double elevation_deg;
    double powder_kg;
    std::optional<double> exact_elevation_deg;
    std::optional<double> exact_powder_kg;
};

/// Where the simulated flight of `method` at dt_s lands (its loop is the only part of the solve that
/// depends on the method).
Landing landing(const AnyMethod& method, const CannonParams& p, double dt_s, std::int64_t max_steps) {
    return simulated_landing(p, dt_s, max_steps,
                             [&](const Cannon& cannon, double h, const Horizon& horizon, LastRow& last) {
                                 return integrate(method, cannon, h, horizon, GroundImpact{}, last);
                             });
}

/// The warning of a run whose step its method cannot hold, for a flight of flight_s (or, when 0, the exact
/// flight of the shot as given): the scene's eigenvalues do not depend on the aim.
void warn_if_unstable(const AimOptions& opt, double flight_s) {
    const CannonSetup setup(opt.scene);
    const StepStability st = step_stability(setup, opt.method, opt.dt_s);
    const double span_s = flight_s > 0.0 ? flight_s : setup.flight_s;
    const auto steps = static_cast<std::int64_t>(std::ceil(span_s / opt.dt_s));
    const std::string warning = instability_warning(info(opt.method).name, opt.dt_s, st, steps,
                                                    info(opt.method).has_stability_function);
    if (!warning.empty()) {
        fmt::print(stderr, "{}\n", warning);
    }
}

int run_aim(const AimOptions& opt) {
    const PointXz target = *opt.scene.target; // a required flag
    const double target_m = std::hypot(target[0], target[1]);
    CannonParams base = opt.scene;
    base.azimuth_deg = target_m > 0.0 ? std::atan2(target[1], target[0]) * deg_per_rad : 0.0;

    // range as a function of the solved-for parameter, simulated and closed-form
    auto with = [&](double value) {
        CannonParams p = base;
        (opt.solve == "powder" ? p.powder_kg : p.elevation_deg) = value;
        return p;
    };
    const RangeOf simulated = [&](double v) {
        const Landing l = landing(opt.method, with(v), opt.dt_s, opt.max_steps);
        return l.landed ? l.range_m() : 0.0;
    };
    const RangeOf exact = [&](double v) { return exact_landing(with(v)).range_m(); };

    std::vector<Solution> found;
    if (opt.solve == "elevation") {
        const Maximum best = maximise(simulated, min_elevation_deg, 90.0);
        const Maximum best_exact = maximise(exact, min_elevation_deg, 90.0);
        if (target_m == 0.0) {
            found.push_back({"vertical", 90.0, base.powder_kg, 90.0, std::nullopt});
        } else if (target_m > best.range_m) {
            // The range is flat at its maximum: the elevation is known to about 1e-6 deg, so 4 decimals.
            fmt::print(stderr,
                       "odesim: unreachable: target at {} m, maximum range {} m at elevation {:.4f} deg\n",
                       target_m, best.range_m, best.at);
            warn_if_unstable(opt, 0.0);
            return exit_unreachable;
        } else {
            const bool low = opt.arc != "high";
            const bool high = opt.arc != "low";
            auto add = [&](const char* arc, double lo, double hi, double lo_exact, double hi_exact) {
                if (const std::optional<double> el = solve(simulated, target_m, lo, hi)) {
                    found.push_back(
                        {arc, *el, base.powder_kg, solve(exact, target_m, lo_exact, hi_exact), std::nullopt});
                }
            };
            if (low) {
                add("low", min_elevation_deg, best.at, min_elevation_deg, best_exact.at);
            }
            if (high) {
                add("high", best.at, 90.0, best_exact.at, 90.0);
            }
        }
    } else {
        // Range grows with the powder: bracket it by doubling from the given powder.
        double lo = base.powder_kg * 1e-9;
        double hi = base.powder_kg;
        double range_hi = simulated(hi);
        for (int doublings = 0; range_hi < target_m && doublings < 60; ++doublings) {
            lo = hi;
            hi *= 2.0;
            range_hi = simulated(hi);
        }
        if (range_hi < target_m) {
            fmt::print(stderr,
                       "odesim: unreachable: target at {} m, beyond the {} m of {} kg of powder at elevation "
                       "{} deg\n",
                       target_m, range_hi, hi, base.elevation_deg);
            warn_if_unstable(opt, 0.0);
            return exit_unreachable;
        }
        if (const std::optional<double> powder = solve(simulated, target_m, lo, hi)) {
            double hi_exact = hi;
            for (int i = 0; i < 60 && exact(hi_exact) < target_m; ++i) {
                hi_exact *= 2.0;
            }
            found.push_back(
                {"powder", base.elevation_deg, *powder, std::nullopt, solve(exact, target_m, lo, hi_exact)});
        }
    }

    std::vector<Summary> rows;
    double longest_flight_s = 0.0;
    for (const Solution& s : found) {
        CannonParams p = base;
        p.elevation_deg = s.elevation_deg;
        p.powder_kg = s.powder_kg;
        const Landing l = landing(opt.method, p, opt.dt_s, opt.max_steps);
        Summary row;
        row.add("arc", s.arc);
        row.add("azimuth_deg", base.azimuth_deg);
        row.add("elevation_deg", s.elevation_deg);
        row.add("powder_kg", s.powder_kg);
        row.add("time_of_flight_s", l.time_s);
        row.add("impact_x_m", l.x_m);
        row.add("impact_z_m", l.z_m);
        row.add("miss_m", std::hypot(l.x_m - target[0], l.z_m - target[1]));
        row.add("exact_elevation_deg", s.exact_elevation_deg);
        row.add("exact_powder_kg", s.exact_powder_kg);
        rows.push_back(std::move(row));
        longest_flight_s = std::max(longest_flight_s, l.time_s);
    }
    write_table(rows, opt.output_path);
    warn_if_unstable(opt, longest_flight_s);
    return exit_ok;
}

} // namespace

Runner setup_aim(CLI::App& app) {
    auto opt = std::make_shared<AimOptions>();
    add_scene_flags<CannonSetup>(app, opt->scene);
    require(app, "--target");
    add_choice(app, "--solve", opt->solve, "what to solve for", {"elevation", "powder"});
    add_choice(app, "--arc", opt->arc, "which solutions of an elevation solve", {"low", "high", "both"});
    add_method(app, opt->method, "integration method of the simulated flight");
    add_number(app, "--dt", opt->dt_s, "time step (s)", step_s);
    add_path(app, "-o,--output", opt->output_path, "CSV path; - is stdout");
    add_whole(app, "--max-steps", opt->max_steps, "refuse flights longer than this many steps", 1);
    return {[] { return CannonSetup::name; },
            [opt](const RunBounds& bounds) {
                opt->max_steps = std::min(opt->max_steps, bounds.max_steps);
                const CannonSetup setup(opt->scene);
                check_steps(setup, {opt->dt_s}, opt->max_steps);
                return run_aim(*opt);
            }};
}

} // namespace odesim::cli
