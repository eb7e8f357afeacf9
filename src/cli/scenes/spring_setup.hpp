// The spring as the commands see it: its flag table, and a release with its horizon and summary.
#pragma once

#include "cli/scenes/scene_setup.hpp"
#include "scenes/spring.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace odesim::cli {

/// A release of the spring, to t = duration.
struct SpringSetup {
    static constexpr std::string_view name = "spring";
    static constexpr std::string_view description =
        "release a mass on a vertical spring (y up from the unstretched length)";
    static constexpr std::string_view sweep_key = "energy_error_rel";
    using SceneType = Spring;
    using EventType = NoEvent;

    /// The values of the spring's flags: the mass and spring, and how long to run.
    struct Flags : SpringParams {
        double duration_s = 20.0;
    };
    static std::span<const SceneFlag<Flags>> flags();

    explicit SpringSetup(const Flags& flags);

    Flags flags_given;
    Spring scene;

    double span_s() const { return flags_given.duration_s; }
    std::string span_text() const;
    Horizon horizon(std::int64_t max_steps) const;
    EventType event() const { return {}; }
    /// The displacement passes through 0: mean over n ≥ 1 of |y_n - y(t_n)| / max_n |y(t_n)|, in percent.
    double mean_rel_error_pct(const Comparison<Spring>& c) const {
        return 100.0 * c.mean_error_m() / c.max_exact_norm_m();
    }
    /// energy_error_rel, period_s.
    void add_fields(Summary& s, const Outcome& outcome, const Comparison<Spring>& c) const;
    /// The scale of the motion a run's error is judged against: the amplitude about the equilibrium (m), or
    /// 1 m when the mass starts at rest there (nothing moves).
    double motion_scale_m() const { return scene.amplitude_m() > 0.0 ? scene.amplitude_m() : 1.0; }
    static constexpr std::string_view motion_scale_text = "the amplitude about the equilibrium";
    /// The error a verdict judges: max_abs_error_m.
    double verdict_error_m(const Outcome& /*outcome*/, const Comparison<Spring>& c) const {
        return c.max_error_m();
    }
    /// Theory's C of max_abs_error ≈ C·dtᵖ over the duration (analysis/error_coefficient.hpp) for the method, or
    /// nothing where theory has none.
    std::optional<double> error_coefficient(const AnyMethod& method) const;
    /// None: the trajectory's norm is the study's only one.
    std::optional<ExtraNorm> extra_norm() const { return std::nullopt; }
};

} // namespace odesim::cli
