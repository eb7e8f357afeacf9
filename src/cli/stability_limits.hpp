// A method's largest stable step on a scene, from theory and measured: what `odesim stability` reports per
// method, compiled once per scene, in its setup file (cli/measure_loops.hpp has the definition), like the
// scene's other run loops.
#pragma once

#include "analysis/stability.hpp"
#include "methods/registry.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace odesim::cli {

struct StabilityLimits {
    StabilityTheory theory;
    StabilityMeasurement measured;
};

/// theory_limit and measured_limit of `method` on the setup's scene, τ = tau_s its characteristic time.
template <class Setup>
StabilityLimits stability_limits(const Setup& setup, const AnyMethod& method, double tau_s,
                                 const StabilityCriterion& criterion);

/// What the theory says of one run's step: the amplification per step on the scene's linear part (max
/// |R(dt·λ)| over its eigenvalues λ; the amplification matrix's spectral radius for the partitioned
/// methods) and the largest stable step (theory_limit).
struct StepStability {
    double amplification_per_step;
    StabilityTheory theory;
};

/// The StepStability of `method` at dt_s on the setup's scene.
template <class Setup>
StepStability step_stability(const Setup& setup, const AnyMethod& method, double dt_s);

/// The warning a run of `steps` steps deserves, or "" when none: when the amplification over the run,
/// amplification_per_step^steps, exceeds 2 (the instability at least doubles an error over the run).
std::string instability_warning(std::string_view method, double dt_s, const StepStability& st,
                                std::int64_t steps, bool has_stability_function);

} // namespace odesim::cli
