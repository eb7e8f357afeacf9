// Theory's and the fit's error coefficients C (error ≈ C·dtᵖ).
#include "analysis/error_coefficient.hpp"

#include "analysis/tableau.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>

namespace odesim {

namespace {

/// Samples of the largest t·|u^(k)(t)| over [0, T]: 4,096 evenly spaced in a window and 1,024 log-spaced
/// over [10⁻¹²·T, T] (a fast decaying mode's peak near t = 1/|λ|). An oscillation's window is ±3 periods
/// about its envelope's peak, t = 1/α or T, where its largest value lies (1,024 samples a period: to
/// 2·10⁻⁵ of it); without oscillation the whole run.
double max_t_times_derivative(const Spring& spring, double duration_s, int k) {
    const Linearisation<1> lin = spring.linearisation();
    const double omega2 = -lin.dadx(0, 0);
    const double alpha = -0.5 * lin.dadv(0, 0);
    const double y_eq = lin.a0(0) / omega2;
    const auto at = [&](double t) {
        const State<1> s = spring.exact(t);
        double u = s.x(0) - y_eq;
        double du = s.v(0);
        for (int i = 0; i < k; ++i) { // w ↦ J·w: (u, u') ↦ (u', u'')
            const double ddu = lin.dadx(0, 0) * u + lin.dadv(0, 0) * du;
            u = du;
            du = ddu;
        }
        return t * std::abs(u);
    };
    const double d = omega2 - alpha * alpha; // ω_d²
    double lo = 0.0;
    double hi = duration_s;
    if (d > 0.0) {
        const double peak = alpha > 0.0 ? std::min(duration_s, 1.0 / alpha) : duration_s;
        const double period = 2.0 * std::numbers::pi / std::sqrt(d);
        lo = std::max(0.0, peak - 3.0 * period);
        hi = std::min(duration_s, peak + 3.0 * period);
    }
    constexpr int even = 4096;
    constexpr int logs = 1024;
    double largest = at(duration_s);
    for (int i = 0; i <= even; ++i) {
        largest = std::max(largest, at(lo + (hi - lo) * i / even));
    }
    for (int i = 0; i < logs; ++i) {
        largest = std::max(largest, at(duration_s * std::pow(1e-12, static_cast<double>(i) / logs)));
    }
    return largest;
}

} // namespace

std::optional<double> spring_error_coefficient(const Spring& spring, double duration_s,
                                               std::optional<double> c, int p) {
    if (!c) {
        return std::nullopt;
    }
    return std::abs(*c) * max_t_times_derivative(spring, duration_s, p + 1);
}

std::optional<double> spring_error_coefficient(const Spring& spring, double duration_s, const AnyMethod& method) {
    const int p = info(method).order;
    if (const std::optional<Tableau> t = tableau_of(method)) {
        return spring_error_coefficient(spring, duration_s, error_constant(*t, p), p);
    }
    const Linearisation<1> lin = spring.linearisation();
    if (lin.dadv(0, 0) != 0.0) {
        return std::nullopt; // damped: M(h) is no function of hJ, and no theory here
    }
    if (std::holds_alternative<Verlet>(method)) {
        return spring_error_coefficient(spring, duration_s, 1.0 / 24.0, 2);
    }
    assert(std::holds_alternative<SymplecticEuler>(method));
    const double omega = std::sqrt(-lin.dadx(0, 0));
    const double u0 = spring.initial_state().x(0) + lin.a0(0) / lin.dadx(0, 0);
    const double largest_sin = omega * duration_s >= std::numbers::pi / 2 ? 1.0 : std::sin(omega * duration_s);
    return omega * std::abs(u0) / 2.0 * largest_sin;
}

std::optional<double> cannon_error_coefficient(const Cannon& cannon, std::optional<double> c, int p) {
    if (!c || p < 1) {
        return std::nullopt;
    }
    const Linearisation<3> lin = cannon.linearisation();
    const double k = -lin.dadv(0, 0);
    const double flight_s = cannon.exact_impact_time_s();
    const double largest =
        k * flight_s <= 1.0 ? flight_s * std::exp(-k * flight_s) : 1.0 / (std::exp(1.0) * k);
    const Vec<3> kv0_minus_g = k * cannon.initial_state().v - lin.a0;
    const double k_power = p == 1 ? 1.0 : std::pow(k, p - 1);
    return std::abs(*c) * k_power * kv0_minus_g.norm() * largest;
}

std::optional<double> cannon_error_coefficient(const Cannon& cannon, const AnyMethod& method) {
    const std::optional<Tableau> t = tableau_of(method);
    if (!t) {
        return std::nullopt;
    }
    const int p = info(method).order;
    return cannon_error_coefficient(cannon, error_constant(*t, p), p);
}

std::optional<double> fitted_error_coefficient(std::span<const double> dt_s, std::span<const double> error,
                                               const OrderEstimate& e, int p) {
    if (!e.order) {
        return std::nullopt;
    }
    double sum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < dt_s.size(); ++i) {
        if (dt_s[i] >= e.dt_lo_s && dt_s[i] <= e.dt_hi_s && std::isfinite(error[i]) && error[i] > 0.0) {
            sum += std::log(error[i]) - p * std::log(dt_s[i]);
            ++n;
        }
    }
    return n > 0 ? std::optional<double>(std::exp(sum / n)) : std::nullopt;
}

} // namespace odesim
