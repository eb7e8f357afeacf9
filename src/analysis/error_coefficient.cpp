// Theory's and the fit's error coefficients C (error ≈ C·dtᵖ).
#include "analysis/error_coefficient.hpp"

#include <cmath>

namespace odesim {

std::optional<double> spring_error_coefficient(const Spring& spring, double duration_s,
                                               std::optional<double> c, int p) {
    const Linearisation<1> lin = spring.linearisation();
    if (!c || lin.dadv(0, 0) != 0.0) {
        return std::nullopt;
    }
    const double omega = std::sqrt(-lin.dadx(0, 0));
    return spring.amplitude_m() * omega * duration_s * std::abs(*c) * std::pow(omega, p);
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
