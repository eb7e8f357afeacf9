// Rows at fixed times from an adaptive run: an observer of its accepted states that hands on, instead, the
// states at t = n·T, each interpolated inside the accepted step that holds it.
#pragma once

#include "core/hermite.hpp"
#include "core/scene.hpp"
#include "core/step_times.hpp"

#include <cstdint>

namespace odesim {

/// Observes an adaptive run's accepted states (n, t, y) and calls `inner` with (k, t_k, y(t_k)) for the
/// times t_k = k·T (StepTimes: the double nearest the decimal k·T) up to the run's end, then its last state
/// (a ground impact, or t_end) when that is no multiple of T. Inside an accepted step [t0, t1] of
/// h = t1 − t0, s = (t_k − t0)/h, y(t_k) is the quintic Hermite interpolant of each half of the state from
/// its value and first two derivatives at both ends, all known without solving anything on an affine scene:
///   x(t) from x, x' = v, x'' = a(x, v);   v(t) from v, v' = a, v'' = ∂a/∂x·v + ∂a/∂v·a.
/// Its error is at most h⁶/46080·max|y⁽⁶⁾| (fifth order, as dopri5's solution; a cubic from x, v and v, a
/// alone is third order, and erred 5 × dopri5's steps on the spring at rtol 10⁻¹⁰), beside the run's own
/// error at the ends. A scene that is not affine gets the cubic. f costs one evaluation at each accepted
/// state, output's, which rhs_evals does not count (as it does not count the CSV's formatting). A time that
/// is an accepted state's own is that state, not interpolated.
template <Scene S, class Inner>
class RowsAtTimes {
public:
    using St = typename S::StateType;

    RowsAtTimes(const S& scene, double output_dt_s, Inner& inner)
        : scene_(scene), times_(output_dt_s), inner_(inner) {
        if constexpr (AffineScene<S>) {
            lin_ = scene.linearisation();
        }
    }

    void operator()(std::int64_t n, double t_s, const St& y) {
        const St f = derivative(scene_, y);
        const Vec<S::dim> jerk = jerk_of(y, f);
        if (n > 0) {
            const double h = t_s - t0_;
            for (double t = times_(next_); t < t_s; t = times_(next_)) {
                St row;
                const double s = (t - t0_) / h;
                if constexpr (AffineScene<S>) {
                    row.x = quintic_hermite(y0_.x, y0_.v, f0_.v, y.x, y.v, f.v, h, s);
                    row.v = quintic_hermite(y0_.v, f0_.v, jerk0_, y.v, f.v, jerk, h, s);
                } else {
                    row.x = hermite(y0_.x, y0_.v, y.x, y.v, h, s);
                    row.v = hermite(y0_.v, f0_.v, y.v, f.v, h, s);
                }
                emit(t, row);
            }
        }
        if (times_(next_) == t_s) { // n = 0, and any accepted state at a multiple of T
            emit(t_s, y);
        }
        t0_ = t_s;
        y0_ = y;
        f0_ = f;
        jerk0_ = jerk;
    }

    /// The run's last state as the last row (unless it was one already), then the inner observer's finish.
    void finish(std::int64_t /*n*/, double t_s, const St& y) {
        if (!(next_ > 0 && last_t_ == t_s)) {
            inner_(next_, t_s, y);
            last_t_ = t_s;
            ++next_;
        }
        inner_.finish(next_ - 1, t_s, y);
    }

private:
    /// v'' = da/dt = ∂a/∂x·v + ∂a/∂v·a on an affine scene (zero, unused, on any other).
    Vec<S::dim> jerk_of(const St& y, const St& f) const {
        if constexpr (AffineScene<S>) {
            return lin_.dadx * y.v + lin_.dadv * f.v;
        } else {
            return Vec<S::dim>::Zero();
        }
    }

    void emit(double t_s, const St& y) {
        inner_(next_, t_s, y);
        last_t_ = t_s;
        ++next_;
    }

    const S& scene_;
    StepTimes times_;
    Inner& inner_;
    std::int64_t next_ = 0; ///< the next row's k
    double last_t_ = 0.0;   ///< the last row's time
    double t0_ = 0.0;       ///< the last accepted state: its time, state and derivative
    St y0_;
    St f0_;
    Vec<S::dim> jerk0_ = Vec<S::dim>::Zero();
    Linearisation<S::dim> lin_; ///< an affine scene's
};

} // namespace odesim
