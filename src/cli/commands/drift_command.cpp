// `odesim drift spring`: every method on the undamped spring for many periods — the energy's drift and
// oscillation and the phase error per period — beside what theory says of them (analysis/drift.hpp).
#include "analysis/drift.hpp"
#include "cli/base/command.hpp"
#include "cli/base/errors.hpp"
#include "cli/commands/study.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/scenes.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace odesim::cli {
namespace {

/// The drift's only scene: the spring (the cannon has no oscillation to keep).
using SpringOnly = SceneChoiceOf<SceneList<SpringSetup>>;

struct DriftOptions {
    SpringOnly scene;
    std::vector<AnyMethod> methods = all_methods();
    std::vector<double> steps; ///< --dt; empty: 0.1 s
    std::string output_path = "-";
    std::string series_path; ///< --series; empty: none
    std::int64_t periods = 1000;
    std::int64_t max_steps = 1'000'000'000;
    const CLI::App* app = nullptr; ///< drift spring's, for the flags given
};

/// Refuses what drift cannot measure: a damped spring, a --duration (its length is --periods), a mass that
/// does not move, more steps than allowed.
void check_drift(const SpringSetup& setup, const DriftOptions& opt, const std::vector<double>& steps) {
    const SpringSetup::Flags& f = setup.flags_given;
    if (f.damping_kg_per_s != 0.0) {
        throw UsageError(fmt::format("--damping: {} kg/s; allowed: 0 (drift runs the undamped spring, whose "
                                     "energy is kept)",
                                     f.damping_kg_per_s));
    }
    const std::vector<std::string> given = given_in_order(*opt.app);
    // on the command line, or another value from a scenario file
    if (std::find(given.begin(), given.end(), "--duration") != given.end() ||
        f.duration_s != SpringSetup::Flags{}.duration_s) {
        throw UsageError(fmt::format("--duration: {} s; drift runs for --periods periods instead; allowed: "
                                     "--periods N",
                                     f.duration_s));
    }
    if (setup.scene.amplitude_m() == 0.0) {
        throw UsageError("--y0: 0 m with --v0 0 and --gravity 0: nothing moves; allowed: a displacement, a "
                         "velocity or gravity");
    }
    const double shortest = *std::min_element(steps.begin(), steps.end());
    const double needed = std::round(static_cast<double>(opt.periods) * setup.scene.period_s() / shortest);
    if (needed > static_cast<double>(opt.max_steps)) {
        throw UsageError(fmt::format("--periods: {} periods of {:.6g} s need {:.0f} steps at --dt {} s; "
                                     "allowed: at most --max-steps {}",
                                     opt.periods, setup.scene.period_s(), needed, shortest, opt.max_steps));
    }
}

Summary drift_row(const SpringSetup& setup, const AnyMethod& method, double dt, std::int64_t periods) {
    const DriftMeasured m = measure_drift(method, setup.scene, dt, periods);
    const DriftTheory t = drift_theory(method, setup.scene, dt);
    Summary row;
    row.add("scene", std::string(SpringSetup::name));
    row.add("method", std::string(info(method).name));
    row.add("dt_s", dt);
    row.add("periods", periods);
    row.add("steps", m.steps);
    row.add("status", m.diverged ? "diverged" : "completed");
    row.add("energy_drift_per_period", m.energy_drift_per_period);
    row.add("theory_energy_drift_per_period", t.energy_drift_per_period);
    row.add("energy_oscillation", m.energy_oscillation);
    row.add("theory_energy_oscillation", t.energy_oscillation);
    row.add("energy_error_max_rel", m.energy_error_max_rel);
    row.add("phase_error_per_period_rad", m.phase_error_per_period_rad);
    row.add("theory_phase_error_per_period_rad", t.phase_error_per_period_rad);
    add_parameter_columns(row, setup); // what ran, as a sweep's rows say it
    return row;
}

/// --series: each run's samples, a row each (scripts/plots/drift.gp plots them).
void add_series(std::vector<Summary>& rows, const SpringSetup& setup, const AnyMethod& method, double dt,
                std::int64_t periods) {
    for (const DriftSample& d : drift_series(method, setup.scene, dt, periods)) {
        Summary row;
        row.add("scene", std::string(SpringSetup::name));
        row.add("method", std::string(info(method).name));
        row.add("dt_s", dt);
        row.add("period", d.period);
        row.add("t_s", d.t_s);
        row.add("energy_error_rel", d.energy_error_rel);
        row.add("phase_error_rad", d.phase_error_rad);
        rows.push_back(std::move(row));
    }
}

int run_drift(const SpringSetup& setup, const DriftOptions& opt) {
    const std::vector<double> steps = opt.steps.empty() ? std::vector<double>{0.1} : opt.steps;
    check_drift(setup, opt, steps);
    std::vector<Summary> rows;
    std::vector<Summary> series;
    for (const AnyMethod& method : opt.methods) {
        for (double dt : steps) {
            rows.push_back(drift_row(setup, method, dt, opt.periods));
            if (!opt.series_path.empty()) {
                add_series(series, setup, method, dt, opt.periods);
            }
        }
    }
    if (!opt.series_path.empty()) {
        write_table(series, opt.series_path);
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_drift(CLI::App& drift) {
    auto opt = std::make_shared<DriftOptions>();
    at_most_one_subcommand(drift);
    opt->scene.add_subcommands(drift, [opt](CLI::App& app) {
        opt->app = &app;
        add_methods(app, opt->methods);
        add_steps(app, opt->steps, "0.1");
        add_whole(app, "--periods", opt->periods, "periods of the undamped oscillation to run", 1,
                  10'000'000);
        add_path(app, "-o,--output", opt->output_path, "CSV path; - is stdout");
        add_path(app, "--series", opt->series_path,
                 "also write each run's energy and phase error at log-spaced periods to this CSV");
        add_whole(app, "--max-steps", opt->max_steps, "refuse runs longer than this many steps", 1);
        hide_if_declared(app, "--duration"); // --periods says how long: refused in check_drift
    });
    return {[opt] { return opt->scene.given(); },
            [opt](const RunBounds& bounds) {
                opt->max_steps = std::min(opt->max_steps, bounds.max_steps);
                check_points(opt->steps.size(), "--dt", bounds);
                if (const std::optional<int> code =
                        opt->scene.visit([&](const SpringSetup& setup) { return run_drift(setup, *opt); })) {
                    return *code;
                }
                throw UsageError("drift: a scene is required; allowed: odesim drift spring [flags]");
            }};
}

} // namespace odesim::cli
