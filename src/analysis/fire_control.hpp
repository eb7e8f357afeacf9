// Fire control: the elevation (or powder) that lands a shot on a target, on the simulated flight and on the
// closed form, and the maximum range that separates the low arc from the high one.
#pragma once

#include "core/ground_impact.hpp"
#include "core/integrate.hpp"
#include "core/method.hpp"
#include "scenes/cannon.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace odesim {

/// Where a shot lands.
struct Landing {
    bool landed = false;
    double time_s = 0.0;
    double x_m = 0.0;
    double z_m = 0.0;
    double range_m() const { return std::hypot(x_m, z_m); }
};

/// Keeps the last state the loop reports: the impact row of a flight.
struct LastRow {
    double t_s = 0.0;
    State<3> state;
    void operator()(std::int64_t /*n*/, double t, const State<3>& s) {
        t_s = t;
        state = s;
    }
    void finish(std::int64_t, double, const State<3>&) {}
};

/// The simulated flight at dt_s of the method whose loop is run(cannon, dt_s, horizon, observer) -> Outcome
/// (a method chosen at run time), impact located as in `odesim cannon`.
template <class Run>
Landing simulated_landing(const CannonParams& p, double dt_s, std::int64_t max_steps, const Run& run) {
    const Cannon cannon(p);
    Horizon h;
    h.max_steps = max_steps;
    LastRow last;
    const Outcome out = run(cannon, dt_s, h, last);
    return {out.status == Status::landed, last.t_s, last.state.x(0), last.state.x(2)};
}

/// The simulated flight of method M.
template <Method M>
Landing simulated_landing(const CannonParams& p, double dt_s, std::int64_t max_steps) {
    return simulated_landing(p, dt_s, max_steps,
                             [](const Cannon& cannon, double h, const Horizon& horizon, LastRow& last) {
                                 return integrate<M>(cannon, h, horizon, GroundImpact{}, last);
                             });
}

/// The closed form's landing.
inline Landing exact_landing(const CannonParams& p) {
    const Cannon cannon(p);
    const double t = cannon.exact_impact_time_s();
    const State<3> s = cannon.exact(t);
    return {true, t, s.x(0), s.x(2)};
}

/// A range function: landing distance (m) of the shot with one parameter (elevation or powder) set.
using RangeOf = std::function<double(double)>;

/// The largest value of range on [lo, hi] and where it is (Brent's method; the range of a shot is
/// unimodal in its elevation).
struct Maximum {
    double at = 0.0;
    double range_m = 0.0;
};
inline Maximum maximise(const RangeOf& range, double lo, double hi) {
    const auto [at, neg] =
        boost::math::tools::brent_find_minima([&](double e) { return -range(e); }, lo, hi, 40);
    return {at, -neg};
}

/// The parameter in [lo, hi] where range(parameter) = target_m, when range - target changes sign there
/// (TOMS 748, to round-off of the parameter).
inline std::optional<double> solve(const RangeOf& range, double target_m, double lo, double hi) {
    auto f = [&](double e) { return range(e) - target_m; };
    const double f_lo = f(lo);
    const double f_hi = f(hi);
    if (f_lo == 0.0) {
        return lo;
    }
    if (f_hi == 0.0) {
        return hi;
    }
    if ((f_lo > 0) == (f_hi > 0)) {
        return std::nullopt;
    }
    std::uintmax_t iterations = 200;
    const auto [a, b] = boost::math::tools::toms748_solve(
        f, lo, hi, f_lo, f_hi, boost::math::tools::eps_tolerance<double>(52), iterations);
    return std::abs(f(a)) <= std::abs(f(b)) ? a : b;
}

/// Elevations a scan samples range at: evenly spaced, so that a simulated range that is not unimodal (a
/// coarse step lands a shot one step early or late, so its range jumps) is searched everywhere.
inline constexpr int scan_points = 181;

/// The largest value of range on [lo, hi] found by a scan of scan_points evenly spaced values, refined by
/// Brent's method between the best sample's neighbours: robust where range has several local maxima.
inline Maximum scan_maximum(const RangeOf& range, double lo, double hi) {
    const double step = (hi - lo) / (scan_points - 1);
    int best = 0;
    double best_range = -1.0;
    for (int i = 0; i < scan_points; ++i) {
        const double r = range(lo + i * step);
        if (r > best_range) {
            best = i;
            best_range = r;
        }
    }
    const double a = lo + std::max(best - 1, 0) * step;
    const double b = std::min(hi, lo + (best + 1) * step);
    Maximum refined = maximise(range, a, b);
    if (refined.range_m < best_range) {
        refined = {lo + best * step, best_range};
    }
    return refined;
}

/// Every parameter in [lo, hi] where range crosses target_m, in increasing order: the sign changes of
/// range - target_m between scan_points evenly spaced samples and the maximum `peak` (a sample, so that
/// two crossings on either side of a narrow peak are both seen), each refined by `solve`.
inline std::vector<double> crossings(const RangeOf& range, double target_m, double lo, double hi,
                                     const Maximum& peak) {
    std::vector<double> xs;
    const double step = (hi - lo) / (scan_points - 1);
    for (int i = 0; i < scan_points; ++i) {
        xs.push_back(lo + i * step);
    }
    xs.push_back(peak.at);
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
    std::vector<double> f;
    for (double x : xs) {
        f.push_back(x == peak.at ? peak.range_m - target_m : range(x) - target_m);
    }
    std::vector<double> roots;
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        if (f[i] != 0.0 && f[i + 1] != 0.0 && (f[i] > 0.0) == (f[i + 1] > 0.0)) {
            continue; // no crossing between these two samples (solve would evaluate them again)
        }
        if (const std::optional<double> r = solve(range, target_m, xs[i], xs[i + 1])) {
            if (roots.empty() || *r > roots.back()) {
                roots.push_back(*r);
            }
        }
    }
    return roots;
}

/// The arcs of an elevation solve, from the crossings of the target's distance in increasing elevation and
/// the elevation of the maximum range: the low arc is the smallest crossing at or below it, the high arc the
/// largest at or above it (a jagged simulated range may cross more often; these are the two a gunner means).
struct Arcs {
    std::optional<double> low;
    std::optional<double> high;
};
inline Arcs arcs_of(const std::vector<double>& crossing, double peak) {
    Arcs a;
    if (!crossing.empty() && crossing.front() <= peak) {
        a.low = crossing.front();
    }
    if (!crossing.empty() && crossing.back() >= peak) {
        a.high = crossing.back();
    }
    return a;
}

/// A bracket [lo, hi] of powders whose ranges straddle target_m: doubling from `from` (range grows with the
/// powder), at most 60 times; `reached` says whether hi's range reached the target.
struct PowderBracket {
    double lo;
    double hi;
    double range_hi_m;
    bool reached;
};
inline PowderBracket bracket_powder(const RangeOf& range, double target_m, double from) {
    PowderBracket b{from * 1e-9, from, range(from), false};
    for (int doublings = 0; b.range_hi_m < target_m && doublings < 60; ++doublings) {
        b.lo = b.hi;
        b.hi *= 2.0;
        b.range_hi_m = range(b.hi);
    }
    b.reached = b.range_hi_m >= target_m;
    return b;
}

} // namespace odesim
