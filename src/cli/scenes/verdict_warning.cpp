// The warning a run gets on stderr when it ends far from the exact solution.
#include "cli/scenes/stability_limits.hpp"

#include <fmt/format.h>

namespace odesim::cli {

std::string stable_steps_text(const StabilityTheory& theory) {
    switch (theory.kind) {
    case StabilityKind::finite:
        return fmt::format("stable for dt ≤ {:.4g} s", theory.dt_max_s);
    case StabilityKind::none:
        return "stable at no step: it grows at every dt";
    case StabilityKind::unconditional:
        break;
    }
    return "stable at every step";
}

std::string verdict_warning(const MethodInfo& method, double dt_s, const Measured& m,
                            std::string_view stable_steps, double scale_m, std::string_view scale_text,
                            double warn_above_pct) {
    if (!m.verdict.far) {
        return {};
    }
    const std::string how_far = std::isfinite(m.verdict.error_pct) && m.verdict.error_pct < 1e6
                                    ? fmt::format("{:.3g} %", m.verdict.error_pct)
                                    : fmt::format("more than 10^6 %");
    return fmt::format(
        "odesim: warning: {} at dt {} s is far from the exact solution: its error is {} of the "
        "motion's scale, {:.4g} m ({}; --warn-above {} %); {}",
        method.name, dt_s, how_far, scale_m, scale_text, warn_above_pct,
        explain_reasons(m.verdict, m.modes, m.outcome.steps, dt_s, method.has_stability_function,
                        std::string(stable_steps), m.adaptive ? &*m.adaptive : nullptr));
}

} // namespace odesim::cli
