// Fire control: the elevation (or powder) that lands a shot on a target, on the simulated flight and on the
// closed form, and the maximum range that separates the low arc from the high one.
#pragma once

#include "core/ground_impact.hpp"
#include "core/integrate.hpp"
#include "core/method.hpp"
#include "scenes/cannon.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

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

} // namespace odesim
