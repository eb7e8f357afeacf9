// A run's verdict and its reasons.
#include "analysis/verdict.hpp"

#include <fmt/format.h>

#include <numbers>

namespace odesim {

void set_time_scale(StepModes& modes, const std::vector<std::complex<double>>& lambdas, double h) {
    for (std::complex<double> l : lambdas) {
        if (!is_real(l)) {
            const double period = 2.0 * std::numbers::pi / std::abs(l.imag());
            if (period < modes.time_scale_s) {
                modes.time_scale_s = period;
                modes.time_scale_is_period = true;
            }
        }
        if (std::abs(l.real()) > 1e-12 * std::abs(l)) {
            const double decay = 1.0 / std::abs(l.real());
            if (decay < modes.time_scale_s) {
                modes.time_scale_s = decay;
                modes.time_scale_is_period = false;
            }
        }
    }
    modes.steps_per_time_scale = modes.time_scale_s / h;
}

bool AdaptiveSteps::stability_limited() const {
    return std::isfinite(stable_dt_max_s) && stable_dt_max_s > 0.0 &&
           dt_mean_s >= stability_limited_fraction * stable_dt_max_s && dt_max_s > stable_dt_max_s;
}

Verdict judge(double error_m, double scale_m, double threshold_pct, std::int64_t steps,
              const StepModes& modes, const AdaptiveSteps* adaptive) {
    Verdict v;
    v.error_pct =
        std::isfinite(error_m) ? 100.0 * error_m / scale_m : std::numeric_limits<double>::infinity();
    v.far = !(v.error_pct <= threshold_pct);
    if (!v.far) {
        return v;
    }
    if (steps < few_steps) {
        v.reasons |= ended_early;
    }
    if (adaptive != nullptr && adaptive->stability_limited()) {
        v.reasons |= stability_limited;
        return v;
    }
    if (modes.amplification_per_step > 1.0) {
        v.reasons |= growth;
    }
    if (modes.sign_flip) {
        v.reasons |= sign_flip;
    }
    if (modes.steps_per_time_scale < resolved_steps) {
        v.reasons |= under_resolved;
    }
    return v;
}

namespace {
constexpr std::pair<Reason, const char*> reason_names[] = {{growth, "growth"},
                                                           {sign_flip, "sign-flip"},
                                                           {under_resolved, "under-resolved"},
                                                           {ended_early, "few-steps"},
                                                           {stability_limited, "stability-limited"}};
} // namespace

std::string warning_code(const Verdict& v) {
    if (!v.far) {
        return {};
    }
    std::string code;
    for (const auto& [reason, name] : reason_names) {
        if ((v.reasons & reason) != 0U) {
            code += code.empty() ? "" : "+";
            code += name;
        }
    }
    return code.empty() ? "inaccurate" : code;
}

std::string explain_reasons(const Verdict& v, const StepModes& modes, std::int64_t steps, double dt_s,
                            bool has_stability_function, const std::string& stable_text,
                            const AdaptiveSteps* adaptive) {
    std::vector<std::string> parts;
    if ((v.reasons & growth) != 0U) {
        parts.push_back(fmt::format(
            "growth: {} = {:.6g} per step > 1{}",
            has_stability_function ? "|R(dt·λ)|" : "the amplification matrix's radius",
            modes.amplification_per_step, stable_text.empty() ? "" : fmt::format(" ({})", stable_text)));
    }
    if ((v.reasons & sign_flip) != 0U) {
        parts.push_back(
            std::isnan(modes.flip_lambda)
                ? fmt::format("sign-flip: the step map has the eigenvalue {:.4g} < 0, so a decaying "
                              "mode flips sign every step",
                              modes.flip_multiplier)
                : fmt::format("sign-flip: R(dt·λ) = {:.4g} < 0 on λ = {:.4g} 1/s, so a decaying "
                              "mode flips sign every step",
                              modes.flip_multiplier, modes.flip_lambda));
    }
    if ((v.reasons & under_resolved) != 0U) {
        parts.push_back(fmt::format("under-resolved: {:.3g} steps per {} of {:.4g} s (about {:.0f} needed)",
                                    modes.steps_per_time_scale,
                                    modes.time_scale_is_period ? "period" : "decay time", modes.time_scale_s,
                                    resolved_steps));
    }
    if ((v.reasons & ended_early) != 0U) {
        parts.push_back(fmt::format("few-steps: the run ended after {} step{} of {} s", steps,
                                    steps == 1 ? "" : "s", dt_s));
    }
    if ((v.reasons & stability_limited) != 0U && adaptive != nullptr) {
        parts.push_back(fmt::format("step limited by stability: the accepted steps average {:.3g} % of the "
                                    "stable limit, {:.4g} s, and reached {:.4g} s past it, where the "
                                    "tolerance alone led them",
                                    adaptive->dt_mean_of_stable_pct(), adaptive->stable_dt_max_s,
                                    adaptive->dt_max_s));
    }
    if (parts.empty()) {
        return modes.known ? "the linear theory names no cause: the step is stable and resolves the motion"
                           : "the scene is not affine, and has no linear theory to name a cause";
    }
    return fmt::format("{}", fmt::join(parts, "; "));
}

} // namespace odesim
