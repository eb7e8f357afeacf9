// A method's largest stable step on a scene, from theory and measured: what `odesim stability` reports per
// method, compiled once per scene, in its setup file (cli/measure_loops.hpp has the definition), like the
// scene's other run loops.
#pragma once

#include "analysis/stability.hpp"
#include "methods/registry.hpp"

namespace odesim::cli {

struct StabilityLimits {
    StabilityTheory theory;
    StabilityMeasurement measured;
};

/// theory_limit and measured_limit of `method` on the setup's scene, τ = tau_s its characteristic time.
template <class Setup>
StabilityLimits stability_limits(const Setup& setup, const AnyMethod& method, double tau_s,
                                 const StabilityCriterion& criterion);

} // namespace odesim::cli
