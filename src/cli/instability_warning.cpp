// The warning a run gets when its step is beyond what its method can hold on its scene.
#include "cli/stability_limits.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

std::string instability_warning(std::string_view method, double dt_s, const StepStability& st,
                                std::int64_t steps, bool has_stability_function) {
    const double r = st.amplification_per_step;
    // The amplification over the run, r^steps, in decimal digits (r^steps overflows long before it matters).
    const double digits = static_cast<double>(steps) * std::log10(r);
    if (!(r > 1.0) || !(digits > std::log10(2.0))) {
        return {};
    }
    const std::string measure =
        has_stability_function ? "|R(dt·λ)|" : "the amplification matrix's spectral radius";
    const std::string stable = st.theory.kind == StabilityKind::finite
                                   ? fmt::format("stable for dt ≤ {:.3g} s", st.theory.dt_max_s)
                                   : "stable at no step: it grows at every dt";
    const std::string growth = digits <= 6.0 ? fmt::format("{:.3g}", std::pow(10.0, digits))
                                             : fmt::format("about 10^{:.0f}", std::floor(digits));
    return fmt::format("odesim: warning: {} at dt {} s is unstable on this scene ({} = {:.4g} per step; {}): "
                       "over the run's {} step{} an error grows {}-fold",
                       method, dt_s, measure, r, stable, steps, steps == 1 ? "" : "s", growth);
}

} // namespace odesim::cli
