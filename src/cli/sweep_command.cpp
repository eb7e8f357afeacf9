// `odesim sweep cannon|spring`: one tidy row per (method, dt): error, cost and the scene's parameters,
// the data of a work-precision diagram.
#include "cli/command.hpp"
#include "cli/measure.hpp"
#include "cli/study.hpp"

namespace odesim::cli {

namespace {

/// The seed report's accuracy steps.
const std::vector<double> seed_steps{0.01, 0.05, 0.1};

/// Timing per row: at least this long (s), so a sweep of the seed's cases stays well under a second.
constexpr double sweep_timing_s = 0.005;

template <SceneSetup Setup>
int run_sweep(const Setup& setup, const StudyOptions& opt) {
    using S = typename Setup::SceneType;
    const std::vector<double>& steps = opt.steps_or(seed_steps);
    check_steps(setup, steps, opt.max_steps);
    std::vector<Summary> rows;
    for (const AnyMethod& method : opt.methods) {
        for (double dt : steps) {
            Comparison<S> comparison(setup.scene);
            RunOutput<S> none;
            const Measured m = measure(setup, method, dt, opt.max_steps, comparison, none,
                                       opt.no_timing ? 0.0 : sweep_timing_s);
            Summary row;
            for (const char* key :
                 {"scene", "method", "dt_s", "steps", "rhs_evals", "status", "mean_rel_error_pct",
                  "max_abs_error_m", "rms_error_m", "final_error_m", "ns_per_step"}) {
                copy_field(row, m.summary, key);
            }
            // cost of one simulated second: the run's time over the time it covered
            const SummaryValue* ns = m.summary.find("ns_per_step");
            std::optional<double> ns_per_sim_s;
            if (std::holds_alternative<double>(*ns) && m.outcome.t_end_s > 0.0) {
                ns_per_sim_s =
                    std::get<double>(*ns) * static_cast<double>(m.outcome.steps) / m.outcome.t_end_s;
            }
            row.add("ns_per_sim_s", ns_per_sim_s);
            copy_field(row, m.summary, Setup::sweep_key);
            add_parameter_columns(row, setup);
            rows.push_back(std::move(row));
        }
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_sweep(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    add_study(app, *opt, {.dt_default = fmt::format("{}", fmt::join(seed_steps, ","))});
    return study_runner(opt, [opt](const RunBounds&) {
        return with_scene(*opt, "sweep", [&](const auto& setup) { return run_sweep(setup, *opt); });
    });
}

} // namespace odesim::cli
