// A measured stability map: for z in the complex plane, run the damped, gravity-free spring whose
// eigenvalues are λ, λ̄ = z/dt (m = 1 kg, dt = 1 s, k = |λ|², c = -2·Re λ) from a unit displacement, and
// measure how much the state grows per step. Where a method has a stability function the theory is |R(z)|;
// for the partitioned methods (symplectic Euler, Verlet) the measured map is the only one there is.
#pragma once

#include "core/integrate.hpp"
#include "scenes/spring.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>

namespace odesim {

/// A growth per step at most this far above 1 counts as bounded.
inline constexpr double map_bound_tolerance = 1e-3;

struct MapPoint {
    double growth_per_step; ///< (max |state| over the last tenth ÷ over the first tenth)^(1/(0.9·N))
    bool bounded;           ///< growth_per_step <= 1 + map_bound_tolerance
};

/// The spring of the map at z (Re z <= 0).
inline Spring map_spring(std::complex<double> z) {
    SpringParams p;
    p.mass_kg = 1.0;
    p.k_n_per_m = std::norm(z);
    p.damping_kg_per_s = -2.0 * z.real();
    p.gravity_mps2 = 0.0;
    p.y0_m = 1.0;
    p.v0_mps = 0.0;
    return Spring(p);
}

/// The largest |(y, v)| over the first and the last tenth of an N-step run, and where the run stopped.
struct TenthsObserver {
    std::int64_t steps;
    double initial = 0.0; ///< |state| at n = 0
    double first = 0.0;
    double last = 0.0;
    std::int64_t last_n = 0;
    double last_norm = 0.0;
    void operator()(std::int64_t n, double /*t_s*/, const State<1>& s) {
        const double norm = std::hypot(s.x(0), s.v(0));
        if (n == 0) {
            initial = norm;
        }
        if (10 * n <= steps) {
            first = std::max(first, norm);
        }
        if (10 * n >= 9 * steps) {
            last = std::max(last, norm);
        }
        last_n = n;
        last_norm = norm;
    }
    void finish(std::int64_t, double, const State<1>&) {}
};

/// The measured growth per step at z after `steps` steps (>= 10) of dt 1 s; `run(spring, horizon, observer)`
/// integrates the method. A run that diverges (its state beyond the loop's bound) before the end is
/// unbounded, its growth per step that of its last state over the initial one.
template <class Run>
MapPoint measure_map_point(std::complex<double> z, std::int64_t steps, const Run& run) {
    const Spring spring = map_spring(z);
    Horizon horizon;
    horizon.t_end_s = static_cast<double>(steps);
    horizon.max_steps = steps;
    TenthsObserver obs{steps};
    const Outcome out = run(spring, horizon, obs);
    double growth = 0.0;
    if (out.status == Status::diverged) {
        growth = std::pow(obs.last_norm / obs.initial,
                          1.0 / static_cast<double>(std::max<std::int64_t>(obs.last_n, 1)));
        growth = std::isfinite(growth) ? std::max(growth, 1.0 + 2.0 * map_bound_tolerance) : 1e300;
    } else {
        growth = std::pow(obs.last / obs.first, 1.0 / (0.9 * static_cast<double>(steps)));
    }
    return {growth, growth <= 1.0 + map_bound_tolerance};
}

} // namespace odesim
