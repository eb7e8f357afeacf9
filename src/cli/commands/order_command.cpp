// `odesim order cannon|spring`: each method's convergence order estimated from its errors over a range of
// steps, next to its declared order.
#include "analysis/convergence.hpp"
#include "analysis/error_coefficient.hpp"
#include "analysis/stability.hpp"
#include "analysis/tableau.hpp"
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/scenes/measure.hpp"

#include <algorithm>
#include <cmath>

namespace odesim::cli {

namespace {

/// Errors relative to the solution's scale: below 1e-10 is round-off, above 0.1 saturation.
constexpr double floor_rel = 1e-10;
constexpr double ceiling_rel = 0.1;

/// 12 steps halving from τ/2, τ the scene's characteristic time (or the run's span, when that is
/// shorter: a step never exceeds the run).
template <SceneSetup Setup>
std::vector<double> default_steps(const Setup& setup) {
    const double tau = characteristic_time_s(setup.scene.linearisation(), setup.span_s() / 10);
    const double top = std::min(tau, setup.span_s());
    std::vector<double> steps;
    for (int k = 1; k <= 12; ++k) {
        steps.push_back(top / std::pow(2.0, k));
    }
    return steps;
}

/// The verdicts of one method's runs over the steps: which steps were far from the exact solution, why.
struct StepVerdicts {
    std::size_t far = 0;
    double smallest_far_dt_s = 0.0;
    unsigned reasons = 0;
    bool unexplained = false; ///< a far run whose reasons the theory does not name

    void add(double dt_s, const Verdict& v) {
        if (!v.far) {
            return;
        }
        smallest_far_dt_s = far == 0 ? dt_s : std::min(smallest_far_dt_s, dt_s);
        ++far;
        reasons |= v.reasons;
        unexplained = unexplained || v.reasons == 0;
    }
    /// "" when no run was far; else "CODES at N of M steps (dt >= X s)".
    std::string text(std::size_t steps) const {
        if (far == 0) {
            return {};
        }
        Verdict all{0.0, true, reasons};
        std::string code =
            reasons == 0 ? "inaccurate" : warning_code(all) + (unexplained ? "+inaccurate" : "");
        return fmt::format("{} at {} of {} steps (dt >= {} s)", code, far, steps, smallest_far_dt_s);
    }
};

/// The predicted errors of the run at the fit's finest step, dt_lo_s (none without a fit), and the error
/// coefficient C of e ≈ C·dtᵖ fitted over the range and the one theory gives.
struct PredictedAt {
    std::optional<double> max_abs_error_m;
    std::optional<double> final_error_m;
    std::optional<double> fitted_c;
    std::optional<double> theory_c;
};

Summary order_row(std::string_view scene, const MethodInfo& info, std::string_view norm,
                  const OrderEstimate& e, const PredictedAt& predicted, const std::optional<ErrorFloor>& floor,
                  const std::string& warning) {
    Summary row;
    row.add("scene", std::string(scene));
    row.add("method", std::string(info.name));
    row.add("norm", std::string(norm));
    row.add("declared_order", std::int64_t{info.order});
    row.add("estimated_order", e.order);
    row.add("dt_lo_s", only_if(e.order.has_value(), e.dt_lo_s));
    row.add("dt_hi_s", only_if(e.order.has_value(), e.dt_hi_s));
    row.add("r2", only_if(e.order.has_value(), e.r2));
    row.add("points", std::int64_t{e.points});
    row.add("predicted_max_abs_error_m", predicted.max_abs_error_m);
    row.add("predicted_final_error_m", predicted.final_error_m);
    row.add("fitted_error_coefficient", predicted.fitted_c);
    row.add("theory_error_coefficient", predicted.theory_c);
    row.add("floor_dt_s", only_if(floor.has_value(), floor ? floor->dt_s : 0.0));
    row.add("floor_error_m", only_if(floor.has_value(), floor ? floor->error : 0.0));
    row.add("note", e.note);
    row.add("warning", warning);
    return row;
}

/// A summary's number, or NaN where it has none.
double number(const Summary& s, std::string_view key) {
    const SummaryValue* v = s.find(key);
    return v != nullptr && std::holds_alternative<double>(*v) ? std::get<double>(*v) : NAN;
}

/// One method's runs over the steps: their errors (NaN where a run diverged), predicted and measured, and
/// their verdicts.
struct Series {
    std::vector<double> max_abs;
    std::vector<double> extra_errors;
    std::vector<double> predicted_max_abs;
    std::vector<double> predicted_final;
    double scale_m = 0.0;
    StepVerdicts verdicts;

    /// The predicted errors at the fit's finest step.
    PredictedAt at(const std::vector<double>& steps, const OrderEstimate& e) const {
        const auto i =
            static_cast<std::size_t>(std::find(steps.begin(), steps.end(), e.dt_lo_s) - steps.begin());
        const bool fitted = e.order.has_value() && i < steps.size() && std::isfinite(predicted_max_abs[i]);
        return {only_if(fitted, fitted ? predicted_max_abs[i] : 0.0),
                only_if(fitted, fitted ? predicted_final[i] : 0.0), std::nullopt, std::nullopt};
    }
};

template <SceneSetup Setup>
Series measure_series(const Setup& setup, const AnyMethod& method, const std::vector<double>& steps,
                      const StudyOptions& opt, const std::optional<ExtraNorm>& extra) {
    using S = typename Setup::SceneType;
    Series r;
    for (double dt : steps) {
        // the same errors a run's summary reports, untimed
        Comparison<S> c(setup.scene);
        RunOutput<S> none;
        const Measured m = measure(setup, method, dt, opt.max_steps, c, none, 0.0, opt.warn_above_pct, Predict::yes);
        r.verdicts.add(dt, m.verdict);
        const bool ok = m.outcome.status != Status::diverged;
        r.max_abs.push_back(ok ? number(m.summary, "max_abs_error_m") : NAN);
        r.predicted_max_abs.push_back(ok ? number(m.summary, "predicted_max_abs_error_m") : NAN);
        r.predicted_final.push_back(ok ? number(m.summary, "predicted_final_error_m") : NAN);
        r.scale_m = std::max(r.scale_m, c.max_exact_norm_m());
        if (extra) {
            r.extra_errors.push_back(ok ? number(m.summary, extra->key) : NAN);
        }
    }
    return r;
}

template <SceneSetup Setup>
int run_order(const Setup& setup, const StudyOptions& opt) {
    const std::vector<double> steps = opt.steps_or(default_steps(setup));
    check_steps(setup, steps, opt.max_steps);
    const std::optional<ExtraNorm> extra = setup.extra_norm();
    std::vector<Summary> rows;
    for (const AnyMethod& method : opt.methods) {
        const Series r = measure_series(setup, method, steps, opt, extra);
        const std::string warning = r.verdicts.text(steps.size());
        const OrderEstimate e =
            estimate_order(steps, r.max_abs, floor_rel * r.scale_m, ceiling_rel * r.scale_m);
        const int p = info(method).order;
        PredictedAt at = r.at(steps, e);
        at.fitted_c = fitted_error_coefficient(steps, r.max_abs, e, p);
        at.theory_c = setup.error_coefficient(method);
        rows.push_back(
            order_row(Setup::name, info(method), "max_abs", e, at, error_floor(steps, r.max_abs), warning));
        add_parameter_columns(rows.back(), setup); // what ran, as a sweep's rows say it
        if (extra) {
            OrderEstimate x;
            if (extra->scale_m) {
                x = estimate_order(steps, r.extra_errors, floor_rel * *extra->scale_m,
                                   ceiling_rel * *extra->scale_m);
            } else {
                x.note = std::string(extra->no_scale_note);
            }
            // the prediction is of the trajectory's error, not of the extra norm's
            rows.push_back(order_row(Setup::name, info(method), extra->name, x, PredictedAt{},
                                     error_floor(steps, r.extra_errors), warning));
            add_parameter_columns(rows.back(), setup);
        }
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_order(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    add_study(app, *opt, {.dt_default = "12 steps halving from tau/2", .verdict = true, .compensated = true});
    return study_runner(opt, [opt](const RunBounds&) {
        return with_scene(*opt, "order", [&](const auto& setup) { return run_order(setup, *opt); });
    });
}

} // namespace odesim::cli
