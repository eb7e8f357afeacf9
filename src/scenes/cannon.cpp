// Cannon scene: muzzle velocity, closed-form flight with linear drag, exact impact time.
#include "scenes/cannon.hpp"

#include <boost/math/special_functions/lambert_w.hpp>

#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

namespace odesim {

namespace detail {

double phi1(double u) {
    if (u == 0.0) {
        return 1.0;
    }
    return -std::expm1(-u) / u;
}

double phi2(double u) {
    if (u == 0.0) {
        return 0.5; // what the series gives, without its 19 divisions (a drag-free flight's every step)
    }
    if (std::abs(u) < 0.5) {
        // φ2(u) = Σ_{n≥0} (-u)^n / (n+2)!; 20 terms leave < 1e-25 for |u| < 0.5.
        double term = 0.5;
        double sum = 0.5;
        for (int n = 1; n < 20; ++n) {
            term *= -u / (n + 2);
            sum += term;
        }
        return sum;
    }
    return (std::expm1(-u) + u) / (u * u);
}

} // namespace detail

Cannon::Cannon(const CannonParams& p)
    : p_(p), muzzle_speed_mps_(p.powder_kg * p.force_per_kg_n * p.contact_time_s / p.mass_kg),
      drag_rate_(p.drag_kg_per_s / p.mass_kg), gravity_(0.0, -p.gravity_mps2, 0.0) {
    constexpr double rad_per_deg = std::numbers::pi / 180.0;
    const double el = p.elevation_deg * rad_per_deg;
    const double az = p.azimuth_deg * rad_per_deg;
    v0_ = muzzle_speed_mps_ * Vec<3>(std::cos(el) * std::cos(az), std::sin(el), std::cos(el) * std::sin(az));
}

Cannon::StateType Cannon::exact(double t_s) const {
    const double u = drag_rate_ * t_s;
    const double e = u == 0.0 ? 1.0 : std::exp(-u); // exp(0) = 1 exactly: a drag-free flight skips the call
    const double p1 = detail::phi1(u);
    const double p2 = detail::phi2(u);
    StateType s;
    s.v = v0_ * e + gravity_ * (t_s * p1);
    s.x = v0_ * (t_s * p1) + gravity_ * (t_s * t_s * p2);
    return s;
}

double Cannon::exact_impact_time_s() const {
    const double vy0 = v0_.y();
    const double g = p_.gravity_mps2;
    const double k = drag_rate_;
    const double u = k * vy0 / g; // drag's strength over the flight, dimensionless
    double t;
    if (u < 1e-3) {
        // T = (2·vy0/g)·(1 - u/3 + O(u²)); the Lambert W argument sits on its branch point here.
        t = 2.0 * vy0 / g * (1.0 - u / 3.0);
    } else {
        const double beta = 1.0 + u;
        t = (beta + boost::math::lambert_w0(-beta * std::exp(-beta))) / k;
    }
    // Newton on y(T) = 0 from that estimate: y'(T) = vy(T) < 0 at the descending root.
    for (int i = 0; i < 50; ++i) {
        const StateType s = exact(t);
        const double step = s.x.y() / s.v.y();
        t -= step;
        if (std::abs(step) <= 4.0 * std::numeric_limits<double>::epsilon() * t) {
            break;
        }
    }
    return t;
}

double Cannon::exact_apex_m() const {
    const double vy0 = v0_.y();
    const double g = p_.gravity_mps2;
    const double k = drag_rate_;
    const double t = k == 0.0 ? vy0 / g : std::log1p(k * vy0 / g) / k;
    return exact(t).x.y();
}

Linearisation<3> Cannon::linearisation() const {
    Linearisation<3> lin;
    lin.dadv = -drag_rate_ * Mat<3>::Identity();
    lin.a0 = gravity_;
    return lin;
}

} // namespace odesim
