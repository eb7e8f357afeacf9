// `odesim spring`: release the hanging mass and write its trajectory and summary.
#include "cli/commands.hpp"
#include "cli/run_scene.hpp"
#include "cli/validators.hpp"

#include <cmath>

namespace odesim::cli {

CLI::App* setup_spring(CLI::App& parent, SpringOptions& opt) {
    CLI::App* app = parent.add_subcommand(
        "spring", "release a mass on a vertical spring (y up from the unstretched length)");
    add_version_flag(*app);
    SpringParams& p = opt.params;
    app->add_option("--mass", p.mass_kg, "(kg)")->check(number_in(positive))->capture_default_str();
    app->add_option("--k", p.k_n_per_m, "spring constant (kg/s^2 = N/m)")
        ->check(number_in(positive))
        ->capture_default_str();
    app->add_option("--damping", p.damping_kg_per_s, "linear damping (kg/s)")
        ->check(number_in(non_negative))
        ->capture_default_str();
    app->add_option("--gravity", p.gravity_mps2, "(m/s^2)")
        ->check(number_in(non_negative))
        ->capture_default_str();
    app->add_option("--y0", p.y0_m, "initial displacement (m)")->check(number_in({}))->capture_default_str();
    app->add_option("--v0", p.v0_mps, "initial velocity (m/s)")->check(number_in({}))->capture_default_str();
    app->add_option("--duration", opt.duration_s, "simulated time (s)")
        ->check(number_in(positive))
        ->capture_default_str();
    add_run_options(*app, opt.run);
    return app;
}

int run_spring(const SpringOptions& opt) {
    if (opt.run.dt_s > opt.duration_s) {
        throw UsageError(
            fmt::format("--dt: {} is larger than --duration {}; allowed: a step no longer than the run",
                        opt.run.dt_s, opt.duration_s));
    }
    check_step_count(opt.duration_s, fmt::format("--duration {} s", opt.duration_s), opt.run);
    Horizon horizon;
    horizon.t_end_s = opt.duration_s;
    horizon.max_steps = opt.run.max_steps;
    const Spring spring(opt.params);

    auto mean_rel_error_pct = [](const RunResult<Spring>& r) {
        // The displacement passes through 0: mean over n ≥ 1 of |y_n - y(t_n)| / max_n |y(t_n)|.
        return 100.0 * r.comparison.mean_error_m() / r.comparison.max_exact_norm_m();
    };
    auto fields = [&](Summary& s, const RunResult<Spring>& r) {
        s.add("energy_error_rel", r.comparison.max_energy_error_j() / spring.energy_scale_j());
        s.add("period_s", spring.period_s());
    };
    return run_scene("spring", spring, horizon, NoEvent{}, opt.run, mean_rel_error_pct, fields);
}

} // namespace odesim::cli
