// Ground impact: the event that ends a flight when y crosses 0, located inside the last step.
#pragma once

#include "core/hermite.hpp"
#include "core/scene.hpp"

#include <cmath>
#include <utility>

namespace odesim {

/// The flight ends at the first step whose end has y ≤ 0 (axis 1 is up). The impact time is the root
/// of the cubic Hermite interpolant of y between the step's ends (y and vy known at both), to adjacent
/// doubles: the first of the pair, s_lo, still above the ground, the second, s_hi, the impact. Newton's
/// method finds it inside a bracket it keeps ([s_lo, s_hi], the height positive at s_lo and not at s_hi),
/// a step that would leave the bracket halving it instead; once its steps are within a few doubles, it
/// walks a double at a time to the sign change; past twenty steps (a near-tangent touch, where Newton's
/// method converges only linearly) every other step halves. Where the arc meets the ground at a slant, 5
/// to 14 evaluations of the cubic, where bisection took 53 or more (tests/core/ground_impact_test.cpp).
/// x, z are interpolated the same way, the velocity with the accelerations at both ends as its
/// derivatives (the two evaluations this event costs). The impact state has y = 0.
struct GroundImpact {
    static constexpr int evaluations = 2;

    template <class St>
    static bool crossed(const St& /*before*/, const St& after) {
        return after.x(1) <= 0.0;
    }

    /// A double s_hi in (0, 1] with height(s_hi) ≤ 0 < height(s_lo), s_lo the double below it: the root of
    /// height, given as its value and derivative, height(0) > 0 ≥ height(1).
    template <class Height>
    static double first_at_or_below(const Height& height) {
        double lo = 0.0; // height(lo) > 0
        double hi = 1.0; // height(hi) <= 0
        const double h0 = height(0.0).first;
        const double h1 = height(1.0).first;
        double s = h0 / (h0 - h1); // the chord's root, inside [0, 1]
        for (int i = 0;; ++i) {
            // Past twenty steps Newton's is converging slowly (a near-tangent touch): every other step
            // halves.
            if (!(s > lo && s < hi) || (i >= 20 && i % 2 == 0)) {
                s = 0.5 * (lo + hi);
                if (s <= lo || s >= hi) {
                    break; // lo and hi are adjacent
                }
            }
            const auto [value, slope] = height(s);
            (value > 0.0 ? lo : hi) = s;
            if (std::nextafter(lo, 2.0) >= hi) {
                break;
            }
            const double next = s - value / slope;
            // Converged to within a few doubles: walk a double at a time towards the bracket's other end.
            const double ulp = std::nextafter(s, 2.0) - s;
            s = std::abs(next - s) > 4 * ulp ? next
                : value > 0.0                ? std::nextafter(s, 2.0)
                                             : std::nextafter(s, -1.0);
        }
        return hi;
    }

    template <Scene S>
    [[gnu::noinline]] static typename S::StateType locate(const S& scene, const typename S::StateType& before,
                                                          const typename S::StateType& after, double t0_s,
                                                          double h_s, double& t_event_s) {
        const double y0 = before.x(1);
        const double y1 = after.x(1);
        const double dy0 = before.v(1);
        const double dy1 = after.v(1);
        // From the ground (the first step, y0 = 0) the interpolant is s·q(s); the root sought is q's, which
        // is positive at s = 0 (q(0) = h·vy0 > 0), instead of p's, which vanishes there.
        auto height = [&](double s) -> std::pair<double, double> {
            if (y0 > 0.0) {
                return {hermite(y0, dy0, y1, dy1, h_s, s), hermite_slope(y0, dy0, y1, dy1, h_s, s)};
            }
            return {(s * s - 2 * s + 1) * h_s * dy0 + (-2 * s * s + 3 * s) * y1 + (s * s - s) * h_s * dy1,
                    (2 * s - 2) * h_s * dy0 + (-4 * s + 3) * y1 + (2 * s - 1) * h_s * dy1};
        };
        const double hi = first_at_or_below(height);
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
