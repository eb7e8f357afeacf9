// `odesim cannon`: fire one shot and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"
#include "cli/validators.hpp"
#include "core/ground_impact.hpp"

#include <cmath>

namespace odesim::cli {

CLI::App* setup_cannon(CLI::App& parent, CannonOptions& opt) {
    CLI::App* app =
        parent.add_subcommand("cannon", "fire a projectile from the origin (Y up) until it lands");
    add_version_flag(*app);
    CannonParams& p = opt.params;
    app->add_option("--mass", p.mass_kg, "projectile mass (kg)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--powder", p.powder_kg, "powder mass (kg)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--force-per-kg", p.force_per_kg_n, "force one kilogram of powder produces (N/kg)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--contact-time", p.contact_time_s, "how long the powder's force acts (s)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--azimuth", p.azimuth_deg, "from +X toward +Z (deg)")
        ->check(number_in({}))
        ->capture_default_str();
    app->add_option("--elevation", p.elevation_deg, "above the ground plane (deg)")
        ->check(number_in({0.0, 90.0, true, false}))
        ->capture_default_str();
    app->add_option("--drag", p.drag_kg_per_s, "linear air friction, F = -drag*v (kg/s)")
        ->check(number_in(non_negative))
        ->capture_default_str();
    app->add_option("--gravity", p.gravity_mps2, "(m/s^2)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--target", opt.target_xz, "X,Z on the ground (m): the summary reports the miss distance")
        ->check(point_xz());
    add_run_options(*app, opt.run);
    return app;
}

int run_cannon(const CannonOptions& opt) {
    const Cannon cannon(opt.params);
    const double flight_s = cannon.exact_impact_time_s();
    check_step_count(flight_s, fmt::format("the {} s flight", flight_s), opt.run);
    Horizon horizon;
    horizon.max_steps = opt.run.max_steps;
    const auto target = parse_point_xz(opt.target_xz);

    auto mean_rel_error_pct = [](const RunResult<Cannon>& r) {
        // mean over n ≥ 1 of |p_n - p(t_n)| / |p(t_n)|
        return 100.0 * r.comparison.mean_relative_error();
    };
    auto fields = [&](Summary& s, const RunResult<Cannon>& r) {
        const bool landed = r.outcome.status == Status::landed;
        const State<3>& impact = r.comparison.final_state();
        const State<3> exact_impact = cannon.exact(flight_s);
        auto when_landed = [&](const char* key, double value) {
            landed ? s.add(key, value) : s.add(key, SummaryValue{});
        };
        s.add("muzzle_speed_mps", cannon.muzzle_speed_mps());
        when_landed("impact_t_s", r.outcome.t_end_s);
        when_landed("impact_x_m", impact.x(0));
        when_landed("impact_z_m", impact.x(2));
        when_landed("impact_speed_mps", impact.v.norm());
        when_landed("range_m", std::hypot(impact.x(0), impact.x(2)));
        s.add("apex_m", r.comparison.max_position_m()(1));
        s.add("exact_impact_t_s", flight_s);
        s.add("exact_impact_x_m", exact_impact.x(0));
        s.add("exact_impact_z_m", exact_impact.x(2));
        when_landed("impact_error_m",
                    std::hypot(impact.x(0) - exact_impact.x(0), impact.x(2) - exact_impact.x(2)));
        if (target) {
            when_landed("miss_m", std::hypot(impact.x(0) - (*target)[0], impact.x(2) - (*target)[1]));
        }
    };
    return run_scene("cannon", cannon, horizon, GroundImpact{}, opt.run, mean_rel_error_pct, fields);
}

} // namespace odesim::cli
