// Ground impact: the event that ends a flight when y crosses 0, located inside the last step.
#pragma once

#include "core/hermite.hpp"
#include "core/scene.hpp"

namespace odesim {

/// The flight ends at the first step whose end has y ≤ 0 (axis 1 is up). The impact time is the root
/// of the cubic Hermite interpolant of y between the step's ends (y and vy known at both), found by
/// bisection to round-off; x, z are interpolated the same way, the velocity with the accelerations
/// at both ends as its derivatives (the two evaluations this event costs). The impact state has y = 0.
struct GroundImpact {
    static constexpr int evaluations = 2;

    template <class St>
    static bool crossed(const St& /*before*/, const St& after) {
        return after.x(1) <= 0.0;
    }

    template <Scene S>
    static typename S::StateType locate(const S& scene, const typename S::StateType& before,
                                        const typename S::StateType& after, double t0_s, double h_s,
                                        double& t_event_s) {
        const double y0 = before.x(1);
        const double y1 = after.x(1);
        const double dy0 = before.v(1);
        const double dy1 = after.v(1);
        // From the ground (the first step, y0 = 0) the interpolant is s·q(s); bisect q, which is
        // positive at s = 0 (q(0) = h·vy0 > 0), instead of p, which vanishes there.
        auto height = [&](double s) {
            if (y0 > 0.0) {
                return hermite(y0, dy0, y1, dy1, h_s, s);
            }
            return (s * s - 2 * s + 1) * h_s * dy0 + (-2 * s * s + 3 * s) * y1 + (s * s - s) * h_s * dy1;
        };
        double lo = 0.0; // height(lo) > 0
        double hi = 1.0; // height(hi) <= 0
        for (;;) {
            const double mid = 0.5 * (lo + hi);
            if (mid <= lo || mid >= hi) {
                break;
            }
            (height(mid) > 0.0 ? lo : hi) = mid;
        }
        using V = Vec<S::dim>;
        const V a0 = scene.acceleration(before.x, before.v);
        const V a1 = scene.acceleration(after.x, after.v);
        typename S::StateType impact;
        impact.x = hermite<V>(before.x, before.v, after.x, after.v, h_s, hi);
        impact.v = hermite<V>(before.v, a0, after.v, a1, h_s, hi);
        impact.x(1) = 0.0;
        t_event_s = t0_s + hi * h_s;
        return impact;
    }
};

} // namespace odesim
