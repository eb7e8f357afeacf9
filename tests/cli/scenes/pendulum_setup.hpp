// A test-only scene setup: the tests' pendulum (tests/scenes/pendulum.hpp), whose acceleration is not
// affine, wired as a scene the way cli/scenes/spring_setup.hpp wires the spring. Its flag table is defined
// here and nowhere else: what the command line derives from a table (help, man page, completion, summary
// columns, the refusal of bad numbers) must show its flags with no other edit. Not shipped.
#pragma once

#include "analysis/comparison.hpp"
#include "cli/scenes/scene_setup.hpp"
#include "scenes/pendulum.hpp"

#include <fmt/format.h>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace odesim::test {

struct PendulumSetup {
    static constexpr std::string_view name = "pendulum";
    static constexpr std::string_view description = "release a pendulum from rest (a test scene, not affine)";
    static constexpr std::string_view sweep_key = "max_abs_error_m";
    using SceneType = Pendulum;
    using EventType = NoEvent;

    struct Flags {
        double omega0_per_s = 1.0;
        double theta0_rad = 1.0;
        double duration_s = 10.0;
    };
    static std::span<const cli::SceneFlag<Flags>> flags() {
        static constexpr std::array table{
            cli::SceneFlag<Flags>{"--omega0", &Flags::omega0_per_s, "1/s", cli::between(1e-3, 1e3, true),
                                  "small-swing angular frequency sqrt(g/L)", "omega0_per_s"},
            cli::SceneFlag<Flags>{"--theta0", &Flags::theta0_rad, "rad", cli::between(-3.0, 3.0),
                                  "release angle", "theta0_rad"},
            cli::SceneFlag<Flags>{"--duration", &Flags::duration_s, "s", cli::between(0.0, 1e6, true),
                                  "simulated time", "duration_s"},
        };
        return table;
    }

    explicit PendulumSetup(const Flags& f)
        : flags_given(f), scene{.omega0_per_s = f.omega0_per_s, .theta0_rad = f.theta0_rad} {}

    Flags flags_given;
    Pendulum scene;

    double span_s() const { return flags_given.duration_s; }
    std::string span_text() const { return fmt::format("--duration {} s", flags_given.duration_s); }
    Horizon horizon(std::int64_t max_steps) const {
        Horizon h;
        h.t_end_s = flags_given.duration_s;
        h.max_steps = max_steps;
        return h;
    }
    EventType event() const { return {}; }
    double mean_rel_error_pct(const Comparison<Pendulum>& c) const {
        return 100.0 * c.mean_error_m() / c.max_exact_norm_m();
    }
    void add_fields(Summary& /*s*/, const Outcome& /*o*/, const Comparison<Pendulum>& /*c*/) const {}
    std::optional<cli::ExtraNorm> extra_norm() const { return std::nullopt; }
    /// The amplitude (rad: the state is an angle).
    double motion_scale_m() const {
        return std::abs(scene.theta0_rad) > 0.0 ? std::abs(scene.theta0_rad) : 1.0;
    }
    static constexpr std::string_view motion_scale_text = "the release angle";
    double verdict_error_m(const Outcome& /*o*/, const Comparison<Pendulum>& c) const {
        return c.max_error_m();
    }
};

} // namespace odesim::test
