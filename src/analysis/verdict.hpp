// A run's verdict: how far it ended from the closed form, against the scale of the motion, and, when that is
// too far, why, from what the linear theory says of its step on the scene's modes.
#pragma once

#include "analysis/stability.hpp"
#include "core/method.hpp"

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace odesim {

/// The threshold of a run's error, in percent of the motion's scale, above which it is flagged
/// (--warn-above).
inline constexpr double default_warn_above_pct = 10.0;

/// At least this many steps per period (or decay time) resolve a mode.
inline constexpr double resolved_steps = 10.0;

/// A run of fewer steps than this ended "within a few steps".
inline constexpr std::int64_t few_steps = 5;

/// What the linear theory says of one step h on the scene's modes y' = J·y (λ the eigenvalues of J).
struct StepModes {
    /// The step map's spectral radius: max |R(h·λ)|, or a partitioned method's amplification matrix's.
    double amplification_per_step = 0.0;
    /// A real decaying mode (λ < 0) whose multiplier is negative, so that the mode flips sign every step
    /// where the exact one decays monotonically: R(h·λ) < 0, or a negative real eigenvalue of the
    /// amplification matrix on a scene whose modes are all real.
    bool sign_flip = false;
    double flip_multiplier = 0.0; ///< that multiplier
    double flip_lambda = 0.0;     ///< and its λ (1/s); NaN for a partitioned method's matrix
    /// The scene's shortest time scale (s): over its nonzero λ, the period 2π/|Im λ| and the decay time
    /// 1/|Re λ|, whichever is shorter; infinite when every λ is 0.
    double time_scale_s = std::numeric_limits<double>::infinity();
    bool time_scale_is_period = false;
    /// time_scale_s / h.
    double steps_per_time_scale = std::numeric_limits<double>::infinity();
    /// False on a scene that is not affine: it has no linear theory, and these say nothing.
    bool known = true;
};

/// The shortest time scale of the modes λ, as StepModes defines it.
void set_time_scale(StepModes& modes, const std::vector<std::complex<double>>& lambdas, double h);

/// Whether λ is real, within round-off of the eigenvalue solver.
inline bool is_real(std::complex<double> l) {
    return std::abs(l.imag()) <= 1e-12 * std::abs(l);
}

/// StepModes of a method with stability function R(z) (`stability`) at step h.
template <class R>
StepModes step_modes_of(const std::vector<std::complex<double>>& lambdas, double h, const R& stability) {
    StepModes m;
    m.amplification_per_step = max_abs_r(lambdas, h, stability);
    for (std::complex<double> l : lambdas) {
        if (is_real(l) && l.real() < 0.0) {
            const double mu = stability(h * std::complex<double>(l.real(), 0.0)).real();
            if (mu < 0.0 && !m.sign_flip) {
                m.sign_flip = true;
                m.flip_multiplier = mu;
                m.flip_lambda = l.real();
            }
        }
    }
    set_time_scale(m, lambdas, h);
    return m;
}

/// StepModes of method M at step h on the scene's linearisation.
template <Method M, int D>
StepModes step_modes(const Linearisation<D>& lin, double h) {
    const std::vector<std::complex<double>> lambdas = eigenvalues(lin);
    if constexpr (HasStabilityFunction<M>) {
        return step_modes_of(lambdas, h, [](std::complex<double> z) { return M::stability(z); });
    } else {
        StepModes m;
        m.amplification_per_step = amplification_radius<M>(lin, h);
        bool all_real = true;
        for (std::complex<double> l : lambdas) {
            all_real = all_real && is_real(l);
        }
        if (all_real) {
            const double omega2 = -lin.dadx(0, 0);
            const double gamma = -lin.dadv(0, 0);
            for (std::complex<double> mu : eigenvalues2(M::stability_matrix(h, omega2, gamma))) {
                if (is_real(mu) && mu.real() < 0.0 && !m.sign_flip) {
                    m.sign_flip = true;
                    m.flip_multiplier = mu.real();
                    m.flip_lambda = std::numeric_limits<double>::quiet_NaN();
                }
            }
        }
        set_time_scale(m, lambdas, h);
        return m;
    }
}

/// The causes the theory can give for a run far from the exact solution.
enum Reason : unsigned {
    growth = 1U,             ///< amplification_per_step > 1
    sign_flip = 2U,          ///< StepModes::sign_flip
    under_resolved = 4U,     ///< fewer than resolved_steps steps per period or decay time
    ended_early = 8U,        ///< the run ended within fewer than few_steps steps
    stability_limited = 16U, ///< an adaptive run whose step stability bounded (AdaptiveSteps)
};

/// An adaptive run's accepted steps beside its pair's stable limit on the scene (stable_dt_max_s, the
/// largest step with |R(dt·λ)| ≤ 1 on every eigenvalue λ).
///
/// Its step is *limited by stability* when
///   dt_mean_s ≥ stability_limited_fraction · stable_dt_max_s   and   dt_max_s > stable_dt_max_s:
/// the run took at most 1/fraction (2) times the t_end/stable_dt_max_s steps that stability alone asks of
/// any run of the pair that stays bounded, so its cost is stability's; and the controller, led by the
/// tolerance alone, went past the limit (the mode it then amplifies pushes the step back: the steps
/// settle at the limit and oscillate about it). A run whose steps are set by its accuracy takes its small
/// steps over most of its span and meets the first condition only where accuracy happens to ask for the
/// limit; the second then says that the tolerance would have allowed more.
struct AdaptiveSteps {
    double dt_mean_s = 0.0;
    double dt_max_s = 0.0;
    double stable_dt_max_s = std::numeric_limits<double>::infinity(); ///< infinite: no limit known
    /// 100·dt_mean_s / stable_dt_max_s.
    double dt_mean_of_stable_pct() const { return 100.0 * dt_mean_s / stable_dt_max_s; }
    bool stability_limited() const;
};

/// AdaptiveSteps' fraction of the stable limit that the mean step reaches in a run limited by stability.
inline constexpr double stability_limited_fraction = 0.5;

/// A run judged against the closed form.
struct Verdict {
    /// The run's error as a percentage of the motion's scale; infinite when the error is not finite.
    double error_pct = 0.0;
    /// error_pct > the threshold: the run is far from the exact solution.
    bool far = false;
    /// When far: the Reasons that apply (none: the theory names no cause).
    unsigned reasons = 0;
};

/// Judges a run of `steps` steps whose error is error_m (m) on a motion of scale scale_m (> 0), against
/// the threshold in percent, with the theory of its step. An adaptive run (`adaptive`, its modes those of
/// its mean step) whose step stability limited has that reason instead of its mean step's growth,
/// sign-flip and under-resolved: the run did not take its mean step all along.
Verdict judge(double error_m, double scale_m, double threshold_pct, std::int64_t steps,
              const StepModes& modes, const AdaptiveSteps* adaptive = nullptr);

/// The verdict's word for a table: "" when the run is not far; else its reasons' names joined by '+'
/// (growth, sign-flip, under-resolved, few-steps, stability-limited), or "inaccurate" when the theory names
/// none.
std::string warning_code(const Verdict& v);

/// The verdict's reasons, spelt out for people: "growth: |R(dt·λ)| = 1.8 per step > 1; ...".
/// `stable_text` is what the theory says of the method's stable steps ("stable for dt ≤ 0.08 s"), or "".
/// `adaptive`: the steps of an adaptive run (for the reason stability_limited).
std::string explain_reasons(const Verdict& v, const StepModes& modes, std::int64_t steps, double dt_s,
                            bool has_stability_function, const std::string& stable_text,
                            const AdaptiveSteps* adaptive = nullptr);

} // namespace odesim
