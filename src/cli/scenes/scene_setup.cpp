// The step checks every command makes of a scene's run.
#include "cli/scenes/scene_setup.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

std::string step_refusal(double span_s, const std::string& what, double dt_s, std::int64_t max_steps) {
    if (dt_s > span_s) {
        return fmt::format("--dt: {} s is longer than {}; allowed: a step no longer than the run", dt_s,
                           what);
    }
    const double steps = std::ceil(span_s / dt_s);
    if (steps > static_cast<double>(max_steps)) {
        return fmt::format("--dt: {} s needs {} steps for {}; allowed: at most --max-steps {} steps "
                           "(a longer step, or a larger --max-steps)",
                           dt_s, steps, what, max_steps);
    }
    return {};
}

} // namespace odesim::cli
