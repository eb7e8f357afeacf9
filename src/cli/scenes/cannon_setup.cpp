// The cannon's flag table, horizon and summary fields; its run loops (runs, timing, stability) are compiled
// here.
#include "cli/scenes/cannon_setup.hpp"

#include "analysis/error_coefficient.hpp"
#include "cli/scenes/measure_loops.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace odesim::cli {

namespace {
using Flags = CannonSetup::Flags;
// Bounds: wide enough for any physical case, narrow enough that no intermediate quantity (muzzle speed,
// the closed forms) overflows.
constexpr std::array flag_table{
    SceneFlag<Flags>{"--mass", &Flags::mass_kg, "kg", between(1e-6, 1e6), "projectile mass", "mass_kg"},
    SceneFlag<Flags>{"--powder", &Flags::powder_kg, "kg", between(1e-6, 1e6), "powder mass", "powder_kg"},
    SceneFlag<Flags>{"--force-per-kg", &Flags::force_per_kg_n, "N/kg", between(1.0, 1e9),
                     "force one kilogram of powder produces", "force_per_kg_n"},
    SceneFlag<Flags>{"--contact-time", &Flags::contact_time_s, "s", between(1e-9, 1.0),
                     "how long the powder's force acts", "contact_time_s"},
    SceneFlag<Flags>{"--azimuth", &Flags::azimuth_deg, "deg", between(-360.0, 360.0), "from +X toward +Z",
                     "azimuth_deg"},
    SceneFlag<Flags>{"--elevation", &Flags::elevation_deg, "deg", between(0.0, 90.0, true),
                     "above the ground plane", "elevation_deg"},
    SceneFlag<Flags>{"--drag", &Flags::drag_kg_per_s, "kg/s", between(0.0, 1e6),
                     "linear air friction, F = -drag*v", "drag_kg_per_s"},
    SceneFlag<Flags>{"--gravity", &Flags::gravity_mps2, "m/s^2", between(1e-3, 1e3),
                     "gravitational acceleration", "gravity_mps2"},
    SceneFlag<Flags>{"--target",
                     &Flags::target,
                     "",
                     {},
                     "X,Z on the ground (m): the summary reports the miss distance",
                     ""},
    SceneFlag<Flags>{"--hit-radius", &Flags::hit_radius_m, "m", between(0.0, max_point_m),
                     "with --target: a landing this close is a hit", "", "--target"},
};
} // namespace

std::span<const SceneFlag<Flags>> CannonSetup::flags() {
    return flag_table;
}

CannonSetup::CannonSetup(const Flags& flags)
    : flags_given(flags), scene(flags), flight_s(scene.exact_impact_time_s()) {
    const State<3> impact = scene.exact(flight_s);
    motion_scale_m_ = std::max(std::hypot(impact.x(0), impact.x(2)), scene.exact_apex_m());
}

double CannonSetup::verdict_error_m(const Outcome& outcome, const Comparison<Cannon>& c) const {
    double error = c.max_error_m();
    if (outcome.status == Status::landed) {
        const State<3>& impact = c.final_state();
        const State<3> exact_impact = scene.exact(flight_s);
        error = std::max(error, std::hypot(impact.x(0) - exact_impact.x(0), impact.x(2) - exact_impact.x(2)));
    }
    return error;
}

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
    s.add("muzzle_speed_mps", scene.muzzle_speed_mps());
    s.add("impact_t_s", only_if(landed, outcome.t_end_s));
    s.add("impact_x_m", only_if(landed, impact.x(0)));
    s.add("impact_z_m", only_if(landed, impact.x(2)));
    s.add("impact_speed_mps", only_if(landed, impact.v.norm()));
    s.add("range_m", only_if(landed, std::hypot(impact.x(0), impact.x(2))));
    s.add("apex_m", c.max_position_m()(1));
    s.add("exact_impact_t_s", flight_s);
    s.add("exact_impact_x_m", exact_impact.x(0));
    s.add("exact_impact_z_m", exact_impact.x(2));
    s.add("impact_error_m",
          only_if(landed, std::hypot(impact.x(0) - exact_impact.x(0), impact.x(2) - exact_impact.x(2))));
    if (const std::optional<PointXz>& target = flags_given.target) {
        const double miss_m = std::hypot(impact.x(0) - (*target)[0], impact.x(2) - (*target)[1]);
        s.add("miss_m", only_if(landed, miss_m));
        s.add("hit", only_if(landed, miss_m <= flags_given.hit_radius_m));
        s.add("hit_radius_m", flags_given.hit_radius_m);
    }
}

std::optional<double> CannonSetup::error_coefficient(const AnyMethod& method) const {
    return cannon_error_coefficient(scene, method);
}

std::optional<ExtraNorm> CannonSetup::extra_norm() const {
    const State<3> exact = scene.exact(flight_s);
    const double range_m = std::hypot(exact.x(0), exact.x(2));
    return ExtraNorm{"impact", "impact_error_m", only_if(range_m > 0.0, range_m),
                     "no impact norm: the exact shot lands at the gun"};
}

template Measured measure_adaptive(const CannonSetup&, const TableauRk&, const AdaptivePlan&, std::int64_t,
                                   Comparison<Cannon>&, RunOutput<Cannon>&, double, double, AdaptiveStats&);
template Measured measure(const CannonSetup&, const AnyMethod&, double, std::int64_t, Comparison<Cannon>&,
                          RunOutput<Cannon>&, double, double, Predict);
template StepModes step_modes(const CannonSetup&, const AnyMethod&, double);
template std::optional<Prediction> predicted_errors(const CannonSetup&, const AnyMethod&, double,
                                                    const Horizon&);
template StabilityLimits stability_limits(const CannonSetup&, const AnyMethod&, double,
                                          const StabilityCriterion&);
template StepStability step_stability(const CannonSetup&, const AnyMethod&, double);
template Outcome timed_loop(const CannonSetup&, const AnyMethod&, double, const Horizon&,
                            FinalState<Cannon::StateType>&);
template Outcome eventless_loop(const CannonSetup&, const AnyMethod&, double, const Horizon&,
                                FinalState<Cannon::StateType>&);

} // namespace odesim::cli
