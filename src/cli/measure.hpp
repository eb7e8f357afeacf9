// Measuring one run: integrate with the closed-form comparison (and any other observer), optionally time
// the integration alone, and summarise. Shared by `odesim cannon|spring` and the sweep.
#pragma once

#include "analysis/comparison.hpp"
#include "analysis/timing.hpp"
#include "core/integrate.hpp"
#include "io/summary.hpp"
#include "methods/method.hpp"

#include <string>

namespace odesim::cli {

/// Where timing runs leave a result, so that the compiler must compute it.
inline volatile double timing_sink = 0.0;

struct Measured {
    Outcome outcome;
    Summary summary;
};

/// Runs method M on the setup's scene at dt_s. `comparison` (of the setup's scene) observes the run,
/// then `extra` (a CSV writer that may read the comparison's exact state, or NullObserver). With timing_s >
/// 0, the integration alone is then timed for at least that long (median ns per step); a diverged run is not
/// timed. The summary holds the common keys in their documented order, then the setup's scene fields.
template <Method M, class Setup, class Extra>
Measured measure(const Setup& setup, double dt_s, std::int64_t max_steps,
                 Comparison<typename Setup::SceneType>& comparison, Extra& extra, double timing_s) {
    using S = typename Setup::SceneType;
    const Horizon horizon = setup.horizon(max_steps);
    Tee<Comparison<S>, Extra> observers{comparison, extra};
    Measured m;
    m.outcome = integrate<M>(setup.scene, dt_s, horizon, setup.event(), observers);
    const Outcome& out = m.outcome;
    const bool timed = timing_s > 0.0 && out.status != Status::diverged;
    const double ns_per_step =
        timed ? median_ns_per_step(
                    [&] {
                        FinalState<typename S::StateType> last;
                        const std::int64_t steps =
                            integrate<M>(setup.scene, dt_s, horizon, setup.event(), last).steps;
                        timing_sink = last.state.x(0);
                        return steps;
                    },
                    timing_s)
              : 0.0;
    Summary& s = m.summary;
    s.add("scene", std::string(Setup::name));
    s.add("method", std::string(M::name));
    s.add("dt_s", dt_s);
    s.add("steps", out.steps);
    s.add("rhs_evals", out.rhs_evals);
    s.add("status", to_string(out.status));
    s.add("t_end_s", out.t_end_s);
    const bool compared = comparison.count() > 0;
    auto add_error = [&](const char* key, double value) {
        compared ? s.add(key, value) : s.add(key, SummaryValue{});
    };
    add_error("mean_rel_error_pct", setup.mean_rel_error_pct(comparison));
    add_error("max_abs_error_m", comparison.max_error_m());
    add_error("rms_error_m", comparison.rms_error_m());
    add_error("final_error_m", comparison.error_m());
    timed ? s.add("ns_per_step", ns_per_step) : s.add("ns_per_step", SummaryValue{});
    setup.add_fields(s, out, comparison);
    return m;
}

} // namespace odesim::cli
