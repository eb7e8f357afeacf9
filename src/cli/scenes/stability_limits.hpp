// A method's largest stable step on a scene, from theory and measured: what `odesim stability` reports per
// method, compiled once per scene, in its setup file (cli/measure_loops.hpp has the definition), like the
// scene's other run loops.
#pragma once

#include "analysis/stability.hpp"
#include "cli/scenes/measure.hpp"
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

/// What the theory says of the method's stable steps, for people: "stable for dt ≤ 0.08 s".
std::string stable_steps_text(const StabilityTheory& theory);

/// The one-line warning a run far from the exact solution gets on stderr, or "" when it is not far: how far
/// (its error against the motion's scale, scale_m, described by scale_text) and why (the verdict's reasons,
/// with `stable_steps`, what the theory says of the method's stable steps: stable_steps_text).
std::string verdict_warning(const MethodInfo& method, double dt_s, const Measured& m,
                            std::string_view stable_steps, double scale_m, std::string_view scale_text,
                            double warn_above_pct);

} // namespace odesim::cli
