// Scene setups: flags, horizons and summary fields of the cannon and the spring.
#include "cli/scene_setup.hpp"

#include "cli/run_options.hpp"
#include "cli/validators.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

namespace {
// Bounds of the scene flags: wide enough for any physical case, narrow enough that no intermediate
// quantity (muzzle speed, energies, the closed forms) overflows.
constexpr Interval mass_kg = between(1e-6, 1e6);
} // namespace

void add_cannon_flags(CLI::App& app, CannonFlags& flags) {
    CannonParams& p = flags.params;
    app.add_option("--mass", p.mass_kg, "projectile mass (kg)")
        ->check(number_in(mass_kg))
        ->capture_default_str();
    app.add_option("--powder", p.powder_kg, "powder mass (kg)")
        ->check(number_in(mass_kg))
        ->capture_default_str();
    app.add_option("--force-per-kg", p.force_per_kg_n, "force one kilogram of powder produces (N/kg)")
        ->check(number_in(between(1.0, 1e9)))
        ->capture_default_str();
    app.add_option("--contact-time", p.contact_time_s, "how long the powder's force acts (s)")
        ->check(number_in(between(1e-9, 1.0)))
        ->capture_default_str();
    app.add_option("--azimuth", p.azimuth_deg, "from +X toward +Z (deg)")
        ->check(number_in(between(-360.0, 360.0)))
        ->capture_default_str();
    app.add_option("--elevation", p.elevation_deg, "above the ground plane (deg)")
        ->check(number_in(between(0.0, 90.0, true)))
        ->capture_default_str();
    app.add_option("--drag", p.drag_kg_per_s, "linear air friction, F = -drag*v (kg/s)")
        ->check(number_in(between(0.0, 1e6)))
        ->capture_default_str();
    app.add_option("--gravity", p.gravity_mps2, "(m/s^2)")
        ->check(number_in(between(1e-3, 1e3)))
        ->capture_default_str();
    app.add_option("--target", flags.target_xz,
                   "X,Z on the ground (m): the summary reports the miss distance")
        ->check(point_xz());
    app.add_option("--hit-radius", flags.hit_radius_m, "with --target: a landing this close is a hit (m)")
        ->check(number_in(between(0.0, max_point_m)))
        ->capture_default_str();
}

void add_spring_flags(CLI::App& app, SpringFlags& flags) {
    SpringParams& p = flags.params;
    app.add_option("--mass", p.mass_kg, "(kg)")->check(number_in(mass_kg))->capture_default_str();
    app.add_option("--k", p.k_n_per_m, "spring constant (kg/s^2 = N/m)")
        ->check(number_in(between(1e-6, 1e9)))
        ->capture_default_str();
    app.add_option("--damping", p.damping_kg_per_s, "linear damping (kg/s)")
        ->check(number_in(between(0.0, 1e9)))
        ->capture_default_str();
    app.add_option("--gravity", p.gravity_mps2, "(m/s^2)")
        ->check(number_in(between(0.0, 1e3)))
        ->capture_default_str();
    app.add_option("--y0", p.y0_m, "initial displacement (m)")
        ->check(number_in(between(-1e6, 1e6)))
        ->capture_default_str();
    app.add_option("--v0", p.v0_mps, "initial velocity (m/s)")
        ->check(number_in(between(-1e6, 1e6)))
        ->capture_default_str();
    app.add_option("--duration", flags.duration_s, "simulated time (s)")
        ->check(number_in(between(0.0, 1e9, true)))
        ->capture_default_str();
}

CannonSetup::CannonSetup(const CannonFlags& flags)
    : scene(flags.params), flight_s(scene.exact_impact_time_s()), target(parse_point_xz(flags.target_xz)),
      hit_radius_m(flags.hit_radius_m) {}

std::string CannonSetup::span_text() const {
    return fmt::format("the {} s flight", flight_s);
}

Horizon CannonSetup::horizon(std::int64_t max_steps) const {
    Horizon h;
    h.max_steps = max_steps;
    return h;
}

void CannonSetup::add_fields(Summary& s, const Outcome& outcome, const Comparison<Cannon>& c) const {
    const bool landed = outcome.status == Status::landed;
    const State<3>& impact = c.final_state();
    const State<3> exact_impact = scene.exact(flight_s);
    auto when_landed = [&](const char* key, double value) {
        landed ? s.add(key, value) : s.add(key, SummaryValue{});
    };
    s.add("muzzle_speed_mps", scene.muzzle_speed_mps());
    when_landed("impact_t_s", outcome.t_end_s);
    when_landed("impact_x_m", impact.x(0));
    when_landed("impact_z_m", impact.x(2));
    when_landed("impact_speed_mps", impact.v.norm());
    when_landed("range_m", std::hypot(impact.x(0), impact.x(2)));
    s.add("apex_m", c.max_position_m()(1));
    s.add("exact_impact_t_s", flight_s);
    s.add("exact_impact_x_m", exact_impact.x(0));
    s.add("exact_impact_z_m", exact_impact.x(2));
    when_landed("impact_error_m",
                std::hypot(impact.x(0) - exact_impact.x(0), impact.x(2) - exact_impact.x(2)));
    if (target) {
        const double miss_m = std::hypot(impact.x(0) - (*target)[0], impact.x(2) - (*target)[1]);
        when_landed("miss_m", miss_m);
        landed ? s.add("hit", miss_m <= hit_radius_m) : s.add("hit", SummaryValue{});
    }
}

void CannonSetup::add_params(Summary& s) const {
    const CannonParams& p = scene.params();
    s.add("mass_kg", p.mass_kg);
    s.add("powder_kg", p.powder_kg);
    s.add("force_per_kg_n", p.force_per_kg_n);
    s.add("contact_time_s", p.contact_time_s);
    s.add("azimuth_deg", p.azimuth_deg);
    s.add("elevation_deg", p.elevation_deg);
    s.add("drag_kg_per_s", p.drag_kg_per_s);
    s.add("gravity_mps2", p.gravity_mps2);
}

SpringSetup::SpringSetup(const SpringFlags& flags) : scene(flags.params), duration_s(flags.duration_s) {}

std::string SpringSetup::span_text() const {
    return fmt::format("--duration {} s", duration_s);
}

Horizon SpringSetup::horizon(std::int64_t max_steps) const {
    Horizon h;
    h.t_end_s = duration_s;
    h.max_steps = max_steps;
    return h;
}

void SpringSetup::add_fields(Summary& s, const Outcome& /*outcome*/, const Comparison<Spring>& c) const {
    s.add("energy_error_rel", c.max_energy_error_j() / scene.energy_scale_j());
    s.add("period_s", scene.period_s());
}

void SpringSetup::add_params(Summary& s) const {
    const SpringParams& p = scene.params();
    s.add("mass_kg", p.mass_kg);
    s.add("k_n_per_m", p.k_n_per_m);
    s.add("damping_kg_per_s", p.damping_kg_per_s);
    s.add("gravity_mps2", p.gravity_mps2);
    s.add("y0_m", p.y0_m);
    s.add("v0_mps", p.v0_mps);
    s.add("duration_s", duration_s);
}

template <class Setup>
void check_steps(const Setup& setup, const std::vector<double>& steps, std::int64_t max_steps) {
    for (double dt : steps) {
        if (dt > setup.span_s()) {
            throw UsageError(
                fmt::format("--dt: {} s is longer than {}; allowed: a step no longer than the run", dt,
                            setup.span_text()));
        }
        check_step_count(setup.span_s(), setup.span_text(), dt, max_steps);
    }
}
template void check_steps(const CannonSetup&, const std::vector<double>&, std::int64_t);
template void check_steps(const SpringSetup&, const std::vector<double>&, std::int64_t);

} // namespace odesim::cli
