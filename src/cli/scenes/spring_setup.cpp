// The spring's flag table, horizon and summary fields; its run loops (runs, timing, stability) are compiled
// here.
#include "cli/scenes/spring_setup.hpp"

#include "analysis/error_coefficient.hpp"
#include "cli/scenes/measure_loops.hpp"

#include <fmt/format.h>

#include <array>

namespace odesim::cli {

namespace {
using Flags = SpringSetup::Flags;
// Bounds: wide enough for any physical case, narrow enough that no intermediate quantity (the energies,
// the closed form) overflows.
constexpr std::array flag_table{
    SceneFlag<Flags>{"--mass", &Flags::mass_kg, "kg", between(1e-6, 1e6), "the hanging mass", "mass_kg"},
    SceneFlag<Flags>{"--k", &Flags::k_n_per_m, "kg/s^2 = N/m", between(1e-6, 1e9), "spring constant",
                     "k_n_per_m"},
    SceneFlag<Flags>{"--damping", &Flags::damping_kg_per_s, "kg/s", between(0.0, 1e9), "linear damping",
                     "damping_kg_per_s"},
    SceneFlag<Flags>{"--gravity", &Flags::gravity_mps2, "m/s^2", between(0.0, 1e3),
                     "gravitational acceleration", "gravity_mps2"},
    SceneFlag<Flags>{"--y0", &Flags::y0_m, "m", between(-1e6, 1e6), "initial displacement", "y0_m"},
    SceneFlag<Flags>{"--v0", &Flags::v0_mps, "m/s", between(-1e6, 1e6), "initial velocity", "v0_mps"},
    SceneFlag<Flags>{"--duration", &Flags::duration_s, "s", between(0.0, 1e9, true), "simulated time",
                     "duration_s"},
};
} // namespace

std::span<const SceneFlag<Flags>> SpringSetup::flags() {
    return flag_table;
}

SpringSetup::SpringSetup(const Flags& flags) : flags_given(flags), scene(flags) {}

std::string SpringSetup::span_text() const {
    return fmt::format("--duration {} s", flags_given.duration_s);
}

Horizon SpringSetup::horizon(std::int64_t max_steps) const {
    Horizon h;
    h.t_end_s = flags_given.duration_s;
    h.max_steps = max_steps;
    return h;
}

std::optional<double> SpringSetup::error_coefficient(const AnyMethod& method) const {
    return spring_error_coefficient(scene, flags_given.duration_s, method);
}

void SpringSetup::add_fields(Summary& s, const Outcome& /*outcome*/, const Comparison<Spring>& c) const {
    s.add("energy_error_rel", c.max_energy_error_j() / scene.energy_scale_j());
    s.add("period_s", scene.period_s());
}

template Measured measure_adaptive(const SpringSetup&, const TableauRk&, const AdaptivePlan&, std::int64_t,
                                   Comparison<Spring>&, RunOutput<Spring>&, double, double, AdaptiveStats&);
template Measured measure(const SpringSetup&, const AnyMethod&, double, std::int64_t, Comparison<Spring>&,
                          RunOutput<Spring>&, double, double, Predict);
template StepModes step_modes(const SpringSetup&, const AnyMethod&, double);
template std::optional<Prediction> predicted_errors(const SpringSetup&, const AnyMethod&, double,
                                                    const Horizon&);
template StabilityLimits stability_limits(const SpringSetup&, const AnyMethod&, double,
                                          const StabilityCriterion&);
template StepStability step_stability(const SpringSetup&, const AnyMethod&, double);
template Outcome timed_loop(const SpringSetup&, const AnyMethod&, double, const Horizon&,
                            FinalState<Spring::StateType>&);
template Outcome eventless_loop(const SpringSetup&, const AnyMethod&, double, const Horizon&,
                                FinalState<Spring::StateType>&);

} // namespace odesim::cli
