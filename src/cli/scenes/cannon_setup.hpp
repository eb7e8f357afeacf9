// The cannon as the commands see it: its flag table, and a shot with its horizon, event and summary.
#pragma once

#include "cli/scenes/scene_setup.hpp"
#include "core/ground_impact.hpp"
#include "scenes/cannon.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace odesim::cli {

/// A shot, with what the commands need of it: the horizon (to ground impact), its event, and its
/// summary fields.
struct CannonSetup {
    static constexpr std::string_view name = "cannon";
    static constexpr std::string_view description = "fire a projectile from the origin (Y up) until it lands";
    static constexpr std::string_view sweep_key = "impact_error_m";
    using SceneType = Cannon;
    using EventType = GroundImpact;

    /// The values of the cannon's flags: the shot's parameters, and a target to report the miss of.
    struct Flags : CannonParams {
        std::optional<PointXz> target;
        double hit_radius_m = 1.0; ///< a landing this close to the target is a hit
    };
    static std::span<const SceneFlag<Flags>> flags();

    explicit CannonSetup(const Flags& flags);

    Flags flags_given;
    Cannon scene;
    double flight_s; ///< exact flight time
    /// The scale of the motion a run's error is judged against: the larger of the exact range and apex (m).
    double motion_scale_m_;

    /// The time a run must cover (s), for step-count checks.
    double span_s() const { return flight_s; }
    std::string span_text() const;
    Horizon horizon(std::int64_t max_steps) const;
    EventType event() const { return {}; }
    /// Mean over n ≥ 1 of |p_n - p(t_n)| / |p(t_n)|, in percent.
    double mean_rel_error_pct(const Comparison<Cannon>& c) const { return 100.0 * c.mean_relative_error(); }
    /// muzzle_speed_mps, impact_*, range_m, apex_m, exact_impact_*, impact_error_m, miss_m and hit.
    void add_fields(Summary& s, const Outcome& outcome, const Comparison<Cannon>& c) const;
    double motion_scale_m() const { return motion_scale_m_; }
    static constexpr std::string_view motion_scale_text = "the larger of the exact range and apex";
    /// The error a verdict judges: the largest of max_abs_error_m and, when the run landed, impact_error_m.
    double verdict_error_m(const Outcome& outcome, const Comparison<Cannon>& c) const;
    /// Theory's C of max_abs_error ≈ C·dtᵖ over the flight (analysis/error_coefficient.hpp) for the method, or
    /// nothing where theory has none.
    std::optional<double> error_coefficient(const AnyMethod& method) const;
    /// The landing point's error, against the exact range.
    std::optional<ExtraNorm> extra_norm() const;
};

} // namespace odesim::cli
