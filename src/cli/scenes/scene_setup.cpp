// The step checks every command makes of a scene's run.
#include "cli/scenes/scene_setup.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

void check_step_count(double span_s, const std::string& what, double dt_s, std::int64_t max_steps) {
    const double steps = std::ceil(span_s / dt_s);
    if (steps > static_cast<double>(max_steps)) {
        throw UsageError(
            fmt::format("--dt: {} s needs {} steps for {}; allowed: at most --max-steps {} steps "
                        "(a longer step, or a larger --max-steps)",
                        dt_s, steps, what, max_steps));
    }
}

} // namespace odesim::cli
