// `odesim order cannon|spring`: each method's convergence order estimated from its errors over a range of
// steps, next to its declared order.
#include "analysis/convergence.hpp"
#include "analysis/stability.hpp"
#include "cli/commands.hpp"
#include "cli/measure.hpp"
#include "cli/study_options.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cmath>

namespace odesim::cli {

namespace {

/// Errors relative to the solution's scale: below 1e-10 is round-off, above 0.1 saturation.
constexpr double floor_rel = 1e-10;
constexpr double ceiling_rel = 0.1;

/// 12 steps halving from τ/2, τ the scene's characteristic time (or the run's span, when that is
/// shorter: a step never exceeds the run).
template <class Setup>
std::vector<double> default_steps(const Setup& setup) {
    const double tau = characteristic_time_s(setup.scene.linearisation(), setup.span_s() / 10);
    const double top = std::min(tau, setup.span_s());
    std::vector<double> steps;
    for (int k = 1; k <= 12; ++k) {
        steps.push_back(top / std::pow(2.0, k));
    }
    return steps;
}

Summary order_row(std::string_view scene, const MethodInfo& info, const char* norm, const OrderEstimate& e) {
    Summary row;
    row.add("scene", std::string(scene));
    row.add("method", std::string(info.name));
    row.add("norm", norm);
    row.add("declared_order", std::int64_t{info.order});
    e.order ? row.add("estimated_order", *e.order) : row.add("estimated_order", SummaryValue{});
    e.order ? row.add("dt_lo_s", e.dt_lo_s) : row.add("dt_lo_s", SummaryValue{});
    e.order ? row.add("dt_hi_s", e.dt_hi_s) : row.add("dt_hi_s", SummaryValue{});
    e.order ? row.add("r2", e.r2) : row.add("r2", SummaryValue{});
    row.add("points", std::int64_t{e.points});
    row.add("note", e.note);
    return row;
}

/// A summary's number, or NaN where it has none.
double number(const Summary& s, const char* key) {
    const SummaryValue* v = s.find(key);
    return v != nullptr && std::holds_alternative<double>(*v) ? std::get<double>(*v) : NAN;
}

template <class Setup>
int run_order(const Setup& setup, const StudyOptions& opt) {
    using S = typename Setup::SceneType;
    const std::vector<double> steps = opt.steps(default_steps(setup));
    check_steps(setup, steps, opt.max_steps);
    std::vector<Summary> rows;
    for (const std::string& name : opt.method_names()) {
        std::visit(
            [&]<Method M>(M) {
                std::vector<double> max_abs;
                std::vector<double> impact;
                double scale_m = 0.0;
                for (double dt : steps) {
                    // the same errors a run's summary reports, untimed
                    Comparison<S> c(setup.scene);
                    NullObserver none;
                    const Measured m = measure<M>(setup, dt, opt.max_steps, c, none, 0.0);
                    const bool ok = m.outcome.status != Status::diverged;
                    max_abs.push_back(ok ? number(m.summary, "max_abs_error_m") : NAN);
                    scale_m = std::max(scale_m, c.max_exact_norm_m());
                    if constexpr (std::is_same_v<S, Cannon>) {
                        impact.push_back(ok ? number(m.summary, "impact_error_m") : NAN);
                    }
                }
                const MethodInfo& info = method_infos[AnyMethod(M{}).index()];
                rows.push_back(
                    order_row(Setup::name, info, "max_abs",
                              estimate_order(steps, max_abs, floor_rel * scale_m, ceiling_rel * scale_m)));
                if constexpr (std::is_same_v<S, Cannon>) {
                    const State<3> exact = setup.scene.exact(setup.flight_s);
                    const double range_m = std::hypot(exact.x(0), exact.x(2));
                    OrderEstimate e;
                    if (range_m > 0.0) {
                        e = estimate_order(steps, impact, floor_rel * range_m, ceiling_rel * range_m);
                    } else {
                        e.note = "no impact norm: the exact shot lands at the gun";
                    }
                    rows.push_back(order_row(Setup::name, info, "impact", e));
                }
            },
            *method_by_name(name));
    }
    write_table(rows, opt.output_path);
    return exit_ok;
}

} // namespace

void setup_order(CLI::App& app, StudyOptions& opt) {
    add_study(app, opt, {});
}

int run_order(const StudyOptions& opt) {
    return with_scene(opt, "order", [&](const auto& setup) { return run_order(setup, opt); });
}

} // namespace odesim::cli
