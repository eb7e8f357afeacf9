// The closed form along a fixed-step run: the exact flow of one step applied to the last exact state, instead
// of the closed form evaluated anew at each.
#pragma once

#include "analysis/affine_step.hpp"
#include "core/scene.hpp"
#include "core/step_times.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace odesim {

/// p(t_n), the closed form at a run's states, as the comparison takes it.
///
/// By default the closed form is evaluated at every state (scene.exact). A path that follows a fixed-step
/// run of dt on an isotropic affine scene advances instead: on a linear scene the exact solution is itself
/// an affine map per step, p(t + h) = Φ(h)·p(t) + c(h) (exact_step, computed once), a few multiply-adds
/// where the closed form costs exponentials or sines. The increments are summed with compensation
/// (AxisStates), so that the path's round-off grows with the increments' size, not with the steps.
///
/// The path is anchored, p the closed form itself, at n = 0, every `anchor_every()` states and at any state
/// off the step grid t_n (a closed horizon's shortened last step, an event's state): the same states
/// whatever the run writes, so that a run's figures do not depend on its output options. Between two
/// anchors the path's own error is at most a few ulps of the state per step of h·ρ (ρ ≥ the spectral radius
/// of the scene's modes, √ω² + γ); anchors every ⌊8/(h·ρ)⌋ states, at most 4096, keep it within about ten
/// ulps of the state, below 10⁻¹⁴ relative on runs of any length (tests/analysis/exact_path_test.cpp).
/// Steps with h·ρ > 1 (fewer than 8 steps between anchors) evaluate the closed form at every state.
template <Scene S>
class ExactPath {
public:
    using St = typename S::StateType;

    /// The closed form at every state.
    explicit ExactPath(const S& scene) : scene_(&scene), times_(1.0) {}

    /// Follows a run of fixed steps dt_s.
    ExactPath(const S& scene, double dt_s) : scene_(&scene), times_(dt_s) {
        if constexpr (AffineScene<S>) {
            const auto lin = scene.linearisation();
            const std::optional<Eigen::Vector2d> rates = isotropic_rates(lin);
            if (!rates || !(dt_s > 0.0)) {
                return;
            }
            const double rho = std::sqrt(std::abs((*rates)(0))) + std::abs((*rates)(1));
            const double steps = rho > 0.0 ? 8.0 / (dt_s * rho) : max_anchor_every;
            if (steps >= 8.0) {
                anchor_every_ = static_cast<std::int64_t>(std::min(steps, double(max_anchor_every)));
                step_ = exact_step(dt_s, (*rates)(0), (*rates)(1));
                axes_.a0 = lin.a0.transpose();
            }
        }
    }

    /// p at state n of the run, at time t_s.
    [[gnu::always_inline]] const St& at(std::int64_t n, double t_s) {
        if (n == next_ && n != next_anchor_ && t_s == times_(n)) [[likely]] {
            axes_.advance(step_);
            state_ = axes_.state();
            next_ = n + 1;
            closed_form_ = false;
            return state_;
        }
        return anchor(n, t_s);
    }

    /// The path's states from state n on, as a value that a loop of the caller's advances (so that they stay
    /// in registers from state to state, where `at` keeps them in the path): states n, n+1, ... below `end`,
    /// the next anchor. Every state advanced to must be on the grid, t_m = t0 + m·dt (the caller's to know);
    /// resume() then takes the path on from the last. Empty (end = n) where `at` would not advance to n.
    struct Run {
        detail::AxisStates<S::dim> axes;
        AffineStep step;
        std::int64_t first; ///< the state the run starts from
        std::int64_t next;  ///< the state advance() gives
        std::int64_t end;
        [[gnu::always_inline]] St advance() {
            axes.advance(step);
            ++next;
            return axes.state();
        }
    };
    Run run_from(std::int64_t n) const {
        const bool advances = n == next_ && next_anchor_ > n;
        return {axes_, step_, n, n, advances ? next_anchor_ : n};
    }
    void resume(const Run& run) {
        if (run.next != run.first) {
            axes_ = run.axes;
            state_ = run.axes.state();
            next_ = run.next;
            closed_form_ = false;
        }
    }

    /// Whether the state `at` gave last is the closed form itself (an anchor).
    bool closed_form() const { return closed_form_; }

    /// States between anchors (0: the closed form at every state).
    std::int64_t anchor_every() const { return anchor_every_; }

private:
    static constexpr std::int64_t max_anchor_every = 4096;

    /// The closed form itself at state n; the path goes on from it if it is on the grid.
    [[gnu::noinline]] const St& anchor(std::int64_t n, double t_s) {
        state_ = scene_->exact(t_s);
        closed_form_ = true;
        next_ = -1;
        if (anchor_every_ > 0 && t_s == times_(n)) {
            axes_.w << state_.x.transpose(), state_.v.transpose();
            axes_.c.setZero();
            next_ = n + 1;
            next_anchor_ = n + anchor_every_;
        }
        return state_;
    }

    const S* scene_;
    StepTimes times_;
    std::int64_t anchor_every_ = 0;
    AffineStep step_{};
    detail::AxisStates<S::dim> axes_{};
    St state_{};
    std::int64_t next_ = -1;        ///< the state the path can advance to
    std::int64_t next_anchor_ = -1; ///< the next state evaluated as the closed form
    bool closed_form_ = true;
};

} // namespace odesim
