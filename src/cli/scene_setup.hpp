// Scene setups: a scene's flags, and what every command needs to run it and report on it.
#pragma once

#include "analysis/comparison.hpp"
#include "core/ground_impact.hpp"
#include "core/integrate.hpp"
#include "io/summary.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <CLI/CLI.hpp>

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace odesim::cli {

/// The flags of `odesim cannon` (and of every study of the cannon).
struct CannonFlags {
    CannonParams params;
    std::string target_xz;     ///< "X,Z" in metres; empty: none
    double hit_radius_m = 1.0; ///< a landing this close to the target is a hit
};
void add_cannon_flags(CLI::App& app, CannonFlags& flags);

/// The flags of `odesim spring` (and of every study of the spring).
struct SpringFlags {
    SpringParams params;
    double duration_s = 20.0;
};
void add_spring_flags(CLI::App& app, SpringFlags& flags);

/// A shot, with what the commands need of it: the horizon (to ground impact), its event, and its
/// summary fields. Built once, outside every loop.
struct CannonSetup {
    static constexpr std::string_view name = "cannon";
    using SceneType = Cannon;
    using EventType = GroundImpact;

    explicit CannonSetup(const CannonFlags& flags);

    Cannon scene;
    double flight_s; ///< exact flight time
    std::optional<std::array<double, 2>> target;
    double hit_radius_m;

    /// The time a run must cover (s), for step-count checks.
    double span_s() const { return flight_s; }
    std::string span_text() const;
    Horizon horizon(std::int64_t max_steps) const;
    EventType event() const { return {}; }
    /// Mean over n ≥ 1 of |p_n - p(t_n)| / |p(t_n)|, in percent.
    double mean_rel_error_pct(const Comparison<Cannon>& c) const { return 100.0 * c.mean_relative_error(); }
    /// muzzle_speed_mps, impact_*, range_m, apex_m, exact_impact_*, impact_error_m, miss_m and hit.
    void add_fields(Summary& s, const Outcome& outcome, const Comparison<Cannon>& c) const;
    /// The parameters as columns (for sweeps that concatenate).
    void add_params(Summary& s) const;
};

/// A release of the spring, to t = duration.
struct SpringSetup {
    static constexpr std::string_view name = "spring";
    using SceneType = Spring;
    using EventType = NoEvent;

    explicit SpringSetup(const SpringFlags& flags);

    Spring scene;
    double duration_s;

    double span_s() const { return duration_s; }
    std::string span_text() const;
    Horizon horizon(std::int64_t max_steps) const;
    EventType event() const { return {}; }
    /// The displacement passes through 0: mean over n ≥ 1 of |y_n - y(t_n)| / max_n |y(t_n)|, in percent.
    double mean_rel_error_pct(const Comparison<Spring>& c) const {
        return 100.0 * c.mean_error_m() / c.max_exact_norm_m();
    }
    /// energy_error_rel, period_s.
    void add_fields(Summary& s, const Outcome& outcome, const Comparison<Spring>& c) const;
    void add_params(Summary& s) const;
};

/// Refuses steps the scene cannot take: longer than the run (the flight, the duration), or more than
/// --max-steps of them.
template <class Setup>
void check_steps(const Setup& setup, const std::vector<double>& steps, std::int64_t max_steps);

} // namespace odesim::cli
