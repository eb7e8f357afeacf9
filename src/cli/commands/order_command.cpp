// `odesim order cannon|spring`: each method's convergence order estimated from its errors over a range of
// steps, next to its declared order; and, with tolerances, each embedded pair's tolerance proportionality,
// the slope of its adaptive runs' errors against rtol.
#include "analysis/convergence.hpp"
#include "analysis/error_coefficient.hpp"
#include "analysis/stability.hpp"
#include "analysis/tableau.hpp"
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/run_options.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
    /// "" when no run was far; else "CODES at N of M steps (dt >= X s)", or with `tolerances`
    /// "CODES at N of M tolerances (rtol >= X)".
    std::string text(std::size_t steps, bool tolerances = false) const {
        if (far == 0) {
            return {};
        }
        Verdict all{0.0, true, reasons};
        std::string code =
            reasons == 0 ? "inaccurate" : warning_code(all) + (unexplained ? "+inaccurate" : "");
        return tolerances
                   ? fmt::format("{} at {} of {} tolerances (rtol >= {})", code, far, steps,
                                 smallest_far_dt_s)
                   : fmt::format("{} at {} of {} steps (dt >= {} s)", code, far, steps, smallest_far_dt_s);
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

/// A row of the order study. `tolerance_r2`: a pair's row against rtol, which has no order but the r² of
/// its fit.
Summary order_row(std::string_view scene, const MethodInfo& info, std::string_view norm,
                  const OrderEstimate& e, const PredictedAt& predicted,
                  const std::optional<ErrorFloor>& floor, const std::string& warning,
                  std::optional<double> tolerance_r2 = std::nullopt) {
    Summary row;
    row.add("scene", std::string(scene));
    row.add("method", std::string(info.name));
    row.add("norm", std::string(norm));
    row.add("declared_order", std::int64_t{info.order});
    row.add("estimated_order", e.order);
    row.add("dt_lo_s", only_if(e.order.has_value(), e.dt_lo_s));
    row.add("dt_hi_s", only_if(e.order.has_value(), e.dt_hi_s));
    row.add("r2", e.order.has_value() ? std::optional<double>(e.r2) : tolerance_r2);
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
        const Measured m =
            measure(setup, method, dt, opt.max_steps, c, none, 0.0, opt.warn_above_pct, Predict::yes);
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

/// The rows of one method over the steps: its max_abs error against dt, and the scene's extra norm when it
/// has one.
template <SceneSetup Setup>
void add_step_rows(std::vector<Summary>& rows, const Setup& setup, const AnyMethod& method,
                   const std::vector<double>& steps, const StudyOptions& opt,
                   const std::optional<ExtraNorm>& extra) {
    const Series r = measure_series(setup, method, steps, opt, extra);
    const std::string warning = r.verdicts.text(steps.size());
    const OrderEstimate e = estimate_order(steps, r.max_abs, floor_rel * r.scale_m, ceiling_rel * r.scale_m);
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

/// The columns a table with tolerances adds to every row, after the scene's parameters (empty on a
/// fixed-step row): the fit's range of tolerances, the slope of log error against log rtol, and the
/// largest error over the fit's points as a multiple of rtol·(the motion's scale).
void add_tolerance_columns(Summary& row, const ToleranceFit* fit, std::optional<double> error_per_tol_max) {
    const bool fitted = fit != nullptr && fit->slope.has_value();
    row.add("rtol_lo", only_if(fitted, fitted ? fit->rtol_lo : 0.0));
    row.add("rtol_hi", only_if(fitted, fitted ? fit->rtol_hi : 0.0));
    row.add("tolerance_slope", fitted ? fit->slope : std::nullopt);
    row.add("error_per_tol_max", fitted ? error_per_tol_max : std::nullopt);
}

/// An adaptive run's error is its truncation's only well above the round-off of its n accepted steps: the
/// random walk of n roundings of ε·(the motion's scale), √n·ε·scale, ten times over. (n·ε·scale, the
/// worst case, would drop heun-euler's tightest tolerances on the cannon, whose errors still fall as rtol.)
double roundoff_floor_m(std::int64_t steps, double scale_m) {
    return 10.0 * std::sqrt(static_cast<double>(steps)) * std::numeric_limits<double>::epsilon() * scale_m;
}

/// One pair's adaptive runs over the tolerances: their errors (NaN where a run diverged), the
/// round-off floor of each, and their verdicts.
struct ToleranceSeries {
    std::vector<double> max_abs;
    std::vector<double> extra_errors;
    std::vector<double> floor_m;
    std::vector<double> extra_floor_m;
    StepVerdicts verdicts;
};

template <SceneSetup Setup>
ToleranceSeries measure_tolerances(const Setup& setup, const AnyMethod& pair, const StudyOptions& opt,
                                   const std::optional<ExtraNorm>& extra) {
    using S = typename Setup::SceneType;
    ToleranceSeries r;
    for (double rtol : opt.tol.tolerances) {
        Comparison<S> c(setup.scene);
        RunOutput<S> none;
        AdaptiveStats stats;
        const Measured m = measure_adaptive(setup, adaptive_pair(pair), study_plan(opt, pair, rtol),
                                            opt.max_steps, c, none, 0.0, opt.warn_above_pct, stats);
        r.verdicts.add(rtol, m.verdict);
        const bool ok = m.outcome.status != Status::diverged;
        r.max_abs.push_back(ok ? number(m.summary, "max_abs_error_m") : NAN);
        r.floor_m.push_back(roundoff_floor_m(m.outcome.steps, setup.motion_scale_m()));
        if (extra) {
            r.extra_errors.push_back(ok ? number(m.summary, extra->key) : NAN);
            r.extra_floor_m.push_back(roundoff_floor_m(m.outcome.steps, extra->scale_m.value_or(0.0)));
        }
    }
    return r;
}

/// The note of a pair's row: the fit's, and whether --atol is too large for the tolerances asked (above a
/// tenth of the tightest rtol times the motion's scale, the step follows atol there, not rtol).
std::string tolerance_note(const ToleranceFit& fit, const StudyOptions& opt, double scale_m) {
    const double tightest = *std::min_element(opt.tol.tolerances.begin(), opt.tol.tolerances.end());
    std::string note = fit.note;
    if (opt.tol.atol > 0.1 * tightest * scale_m) {
        note +=
            fmt::format("{}--atol {} m is not below a tenth of rtol {} times the motion's scale ({:.4g} m): "
                        "there the step follows atol, not rtol",
                        note.empty() ? "" : "; ", opt.tol.atol, tightest, scale_m);
    }
    return note;
}

/// The rows of one pair over the tolerances: its max_abs error against rtol, and the scene's extra
/// norm when it has one.
template <SceneSetup Setup>
void add_tolerance_rows(std::vector<Summary>& rows, const Setup& setup, const AnyMethod& pair,
                        const StudyOptions& opt, const std::optional<ExtraNorm>& extra) {
    const ToleranceSeries r = measure_tolerances(setup, pair, opt, extra);
    const std::vector<double>& rtol = opt.tol.tolerances;
    const std::string warning = r.verdicts.text(rtol.size(), true);
    const auto add_row = [&](std::string_view norm, const std::vector<double>& errors,
                             const std::vector<double>& floor_m, double scale_m) {
        const ToleranceFit fit = fit_tolerance(rtol, errors, floor_m, ceiling_rel * scale_m);
        std::optional<double> worst;
        for (std::size_t i : fit.used) {
            worst = std::max(worst.value_or(0.0), errors[i] / (rtol[i] * scale_m));
        }
        OrderEstimate e; // against rtol: no order; the fit's points, and its r² below
        e.points = static_cast<int>(fit.used.size());
        e.note = tolerance_note(fit, opt, scale_m);
        rows.push_back(order_row(Setup::name, info(pair), norm, e, PredictedAt{}, std::nullopt, warning,
                                 fit.slope ? std::optional<double>(fit.r2) : std::nullopt));
        add_parameter_columns(rows.back(), setup);
        add_tolerance_columns(rows.back(), &fit, worst);
    };
    add_row("max_abs", r.max_abs, r.floor_m, setup.motion_scale_m());
    if (extra) {
        if (extra->scale_m) {
            add_row(extra->name, r.extra_errors, r.extra_floor_m, *extra->scale_m);
        } else {
            OrderEstimate none;
            none.note = std::string(extra->no_scale_note);
            Summary row =
                order_row(Setup::name, info(pair), extra->name, none, PredictedAt{}, std::nullopt, warning);
            add_parameter_columns(row, setup);
            add_tolerance_columns(row, nullptr, std::nullopt);
            rows.push_back(std::move(row));
        }
    }
}

template <SceneSetup Setup>
int run_order(const Setup& setup, const StudyOptions& opt) {
    const StudyMethods chosen = study_methods(opt);
    const std::vector<double> steps = opt.steps_or(default_steps(setup));
    if (chosen.fixed) {
        check_steps(setup, steps, opt.max_steps);
    }
    const bool tolerances = !opt.tol.tolerances.empty();
    const std::optional<ExtraNorm> extra = setup.extra_norm();
    std::vector<Summary> rows;
    for (const AnyMethod& method : chosen.methods) {
        if (chosen.fixed) {
            const std::size_t first = rows.size();
            add_step_rows(rows, setup, method, steps, opt, extra);
            for (std::size_t i = first; tolerances && i < rows.size(); ++i) {
                add_tolerance_columns(rows[i], nullptr, std::nullopt); // a table of both kinds
            }
        }
        if (tolerances && is_adaptive_pair(method)) {
            add_tolerance_rows(rows, setup, method, opt, extra);
        }
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

Runner setup_order(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    add_study(app, *opt,
              {.dt_default = "12 steps halving from tau/2",
               .verdict = true,
               .tolerances = true,
               .compensated = true});
    return study_runner(opt, [opt](const RunBounds&) {
        return with_scene(*opt, "order", [&](const auto& setup) { return run_order(setup, *opt); });
    });
}

} // namespace odesim::cli
