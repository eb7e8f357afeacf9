// `odesim aim`: the elevation (or the powder) that lands a shot on --target, solved on the simulated flight
// of the chosen method and step, with the closed form's answer beside it.
#include "analysis/fire_control.hpp"
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/run_options.hpp"
#include "cli/scenes/stability_limits.hpp"

#include <fmt/format.h>

#include <algorithm>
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
    double warn_above_pct = default_warn_above_pct;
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

/// The shot of a row, fired with the method and judged against its closed form: the row's verdict, and
/// its warning on stderr when it is far from the exact solution.
Verdict judge_shot(const AimOptions& opt, const CannonParams& p, std::string_view which) {
    CannonSetup::Flags flags = opt.scene;
    static_cast<CannonParams&>(flags) = p;
    const CannonSetup setup(flags);
    Comparison<Cannon> comparison(setup.scene);
    RunOutput<Cannon> none;
    const Measured m =
        measure(setup, opt.method, opt.dt_s, opt.max_steps, comparison, none, 0.0, opt.warn_above_pct);
    const std::string warning =
        verdict_warning(info(opt.method), opt.dt_s, m,
                        stable_steps_text(step_stability(setup, opt.method, opt.dt_s).theory),
                        setup.motion_scale_m(), CannonSetup::motion_scale_text, opt.warn_above_pct);
    if (!warning.empty()) {
        fmt::print(stderr, "{} ({}, elevation {:.4f} deg, powder {} kg)\n", warning, which, p.elevation_deg,
                   p.powder_kg);
    }
    return m.verdict;
}

/// Refuses the flags aim would otherwise accept and not use, naming each and why.
void refuse_unused(const AimOptions& opt, const std::vector<std::string>& given) {
    auto was_given = [&](std::string_view name) {
        return std::find(given.begin(), given.end(), name) != given.end();
    };
    if (was_given("--azimuth")) {
        throw UsageError("--azimuth: aim computes the azimuth from --target; allowed: --target X,Z alone");
    }
    if (was_given("--hit-radius")) {
        throw UsageError(
            "--hit-radius: aim reports each solution's miss_m, not a hit; allowed: odesim cannon "
            "--target X,Z --hit-radius R to judge one shot");
    }
    if (opt.solve == "elevation" && was_given("--elevation")) {
        throw UsageError("--elevation: an elevation solve finds the elevation; allowed: --elevation with "
                         "--solve powder (the elevation it holds)");
    }
    if (opt.solve == "powder" && was_given("--arc")) {
        throw UsageError("--arc: the arcs are an elevation solve's (a powder solve has one answer); allowed: "
                         "--arc with --solve elevation");
    }
}

/// One aim: the target, the shot it starts from (azimuth toward the target), and the range of a shot as a
/// function of the parameter solved for, simulated by the method and in closed form.
struct Aim {
    const AimOptions& opt;
    PointXz target;
    double target_m;
    CannonParams base;
    std::string method;

    explicit Aim(const AimOptions& o)
        : opt(o), target(*o.scene.target), target_m(std::hypot(target[0], target[1])), base(o.scene),
          method(info(o.method).name) {
        base.azimuth_deg = target_m > 0.0 ? std::atan2(target[1], target[0]) * deg_per_rad : 0.0;
    }
    /// The base shot with the solved-for parameter (elevation or powder) set.
    CannonParams with(double value) const {
        CannonParams p = base;
        (opt.solve == "powder" ? p.powder_kg : p.elevation_deg) = value;
        return p;
    }
    RangeOf simulated() const {
        return [this](double v) {
            const Landing l = landing(opt.method, with(v), opt.dt_s, opt.max_steps);
            return l.landed ? l.range_m() : 0.0;
        };
    }
    RangeOf exact() const {
        return [this](double v) { return exact_landing(with(v)).range_m(); };
    }
};

/// The elevation solve: a row per arc asked for, or why it has none; exit_unreachable when no arc has one.
std::optional<int> solve_elevation(const Aim& aim, std::vector<Solution>& found) {
    const RangeOf simulated = aim.simulated();
    const RangeOf exact = aim.exact();
    const Maximum best = scan_maximum(simulated, min_elevation_deg, 90.0);
    if (aim.target_m == 0.0) {
        found.push_back({"vertical", 90.0, aim.base.powder_kg, 90.0, std::nullopt});
        return std::nullopt;
    }
    if (aim.target_m > best.range_m) {
        // The range is flat at its maximum: the elevation is known to about 1e-6 deg, so 4 decimals.
        fmt::print(stderr,
                   "odesim: unreachable: target at {} m, maximum range {} m at elevation {:.4f} deg\n",
                   aim.target_m, best.range_m, best.at);
        judge_shot(aim.opt, aim.with(best.at), "the shot of the maximum range");
        return exit_unreachable;
    }
    const Arcs arcs = arcs_of(crossings(simulated, aim.target_m, min_elevation_deg, 90.0, best), best.at);
    const Maximum best_exact = scan_maximum(exact, min_elevation_deg, 90.0);
    const Arcs exact_arcs =
        arcs_of(crossings(exact, aim.target_m, min_elevation_deg, 90.0, best_exact), best_exact.at);
    std::vector<std::string> missing; // why each arc asked for has no row
    for (const bool low : {true, false}) {
        const char* arc = low ? "low" : "high";
        if (aim.opt.arc != "both" && aim.opt.arc != arc) {
            continue;
        }
        if (const std::optional<double> el = low ? arcs.low : arcs.high) {
            found.push_back(
                {arc, *el, aim.base.powder_kg, low ? exact_arcs.low : exact_arcs.high, std::nullopt});
        } else {
            missing.push_back(fmt::format(
                "no {}-arc solution for {} at dt {} s: its simulated flight reaches {} m "
                "only at elevations {} that of its maximum range ({} m at {:.4f} deg)",
                arc, aim.method, aim.opt.dt_s, aim.target_m, low ? "above" : "below", best.range_m, best.at));
        }
    }
    // Some rows: each arc missing is a warning. None: the target is unreachable with this method.
    for (const std::string& why : missing) {
        fmt::print(stderr, "odesim: {}: {}\n", found.empty() ? "unreachable" : "warning", why);
    }
    return found.empty() ? std::optional<int>(exit_unreachable) : std::nullopt;
}

/// The powder solve: its row, or exit_unreachable and why.
std::optional<int> solve_powder(const Aim& aim, std::vector<Solution>& found) {
    const RangeOf simulated = aim.simulated();
    const PowderBracket b = bracket_powder(simulated, aim.target_m, aim.base.powder_kg);
    if (!b.reached) {
        fmt::print(
            stderr,
            "odesim: unreachable: target at {} m, beyond the {} m of {} kg of powder at elevation {} deg\n",
            aim.target_m, b.range_hi_m, b.hi, aim.base.elevation_deg);
        judge_shot(aim.opt, aim.with(b.hi), "the shot of the most powder tried");
        return exit_unreachable;
    }
    const std::optional<double> powder = solve(simulated, aim.target_m, b.lo, b.hi);
    if (!powder) {
        fmt::print(stderr,
                   "odesim: unreachable: the simulated range of {} at dt {} s does not cross {} m between {} "
                   "and {} kg "
                   "of powder\n",
                   aim.method, aim.opt.dt_s, aim.target_m, b.lo, b.hi);
        return exit_unreachable;
    }
    const PowderBracket e = bracket_powder(aim.exact(), aim.target_m, b.hi);
    found.push_back({"powder", aim.base.elevation_deg, *powder, std::nullopt,
                     solve(aim.exact(), aim.target_m, b.lo, e.hi)});
    return std::nullopt;
}

/// A solution's row: the shot, where the method lands it, the closed form's answer, and the shot's verdict.
Summary solution_row(const Aim& aim, const Solution& s) {
    CannonParams p = aim.base;
    p.elevation_deg = s.elevation_deg;
    p.powder_kg = s.powder_kg;
    const Landing l = landing(aim.opt.method, p, aim.opt.dt_s, aim.opt.max_steps);
    const Verdict v = judge_shot(aim.opt, p, fmt::format("the {} row's shot", s.arc));
    Summary row;
    row.add("arc", s.arc);
    row.add("azimuth_deg", aim.base.azimuth_deg);
    row.add("elevation_deg", s.elevation_deg);
    row.add("powder_kg", s.powder_kg);
    row.add("time_of_flight_s", l.time_s);
    row.add("impact_x_m", l.x_m);
    row.add("impact_z_m", l.z_m);
    row.add("miss_m", std::hypot(l.x_m - aim.target[0], l.z_m - aim.target[1]));
    row.add("exact_elevation_deg", s.exact_elevation_deg);
    row.add("exact_powder_kg", s.exact_powder_kg);
    row.add("error_of_scale_pct", v.error_pct);
    row.add("warning", warning_code(v));
    return row;
}

int run_aim(const AimOptions& opt) {
    const Aim aim(opt);
    std::vector<Solution> found;
    if (const std::optional<int> failed =
            opt.solve == "elevation" ? solve_elevation(aim, found) : solve_powder(aim, found)) {
        return *failed;
    }
    std::vector<Summary> rows;
    for (const Solution& s : found) {
        rows.push_back(solution_row(aim, s));
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_aim(CLI::App& app) {
    auto opt = std::make_shared<AimOptions>();
    add_scene_flags<CannonSetup>(app, opt->scene);
    require(app, "--target");
    // aim computes the azimuth, and reports a miss rather than a hit: refused with the reason (refuse_unused)
    hide(app, "--azimuth");
    hide(app, "--hit-radius");
    add_choice(app, "--solve", opt->solve, "what to solve for", {"elevation", "powder"});
    add_choice(app, "--arc", opt->arc, "which solutions of an elevation solve", {"low", "high", "both"});
    add_method(app, opt->method, "integration method of the simulated flight");
    add_number(app, "--dt", opt->dt_s, "time step (s)", step_s);
    add_path(app, "-o,--output", opt->output_path, "CSV path; - is stdout");
    add_whole(app, "--max-steps", opt->max_steps, "refuse flights longer than this many steps", 1);
    add_warn_above(app, opt->warn_above_pct);
    return {[] { return CannonSetup::name; },
            [opt, &app](const RunBounds& bounds) {
                refuse_unused(*opt, given_in_order(app));
                opt->max_steps = std::min(opt->max_steps, bounds.max_steps);
                const CannonSetup setup(opt->scene);
                check_steps(setup, {opt->dt_s}, opt->max_steps);
                return run_aim(*opt);
            }};
}

} // namespace odesim::cli
