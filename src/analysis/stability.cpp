// The stability analysis' eigenvalues and searches, compiled once.
#include "analysis/stability.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace odesim {

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& m) {
    const Eigen::VectorXcd values = m.eigenvalues();
    return {values.data(), values.data() + values.size()};
}

double spectral_radius(const Eigen::Matrix2d& m) {
    const double half_trace = 0.5 * (m(0, 0) + m(1, 1));
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    const double disc = half_trace * half_trace - det;
    if (disc < 0.0) {
        return std::sqrt(det); // |λ|² = λ·conj(λ) = det
    }
    return std::abs(half_trace) + std::sqrt(disc);
}

double partitioned_excess(const Eigen::Matrix2d& m, bool zero_mode, bool imaginary_modes) {
    const double half_trace = 0.5 * (m(0, 0) + m(1, 1));
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    const double disc = half_trace * half_trace - det;
    const double tolerance = imaginary_modes ? radius_tolerance : 0.0;
    if (disc < 0.0) {
        return std::sqrt(det) - 1.0 - tolerance;
    }
    double mu[2] = {half_trace + std::sqrt(disc), half_trace - std::sqrt(disc)};
    if (zero_mode) {
        // the zero mode's multiplier, 1 but for round-off: the eigenvalue nearer 1
        (std::abs(mu[0] - 1.0) <= std::abs(mu[1] - 1.0) ? mu[0] : mu[1]) = 0.0;
    }
    return std::max(std::abs(mu[0]), std::abs(mu[1])) - 1.0 - tolerance;
}

StabilityTheory largest_stable_step(const std::function<double(double)>& excess, double tau_s) {
    auto stable = [&](double h) { return excess(h) <= 0.0; };
    double lo = 1e-6 * tau_s;
    if (!stable(lo)) {
        return {StabilityKind::none, 0.0};
    }
    double hi = lo;
    while (stable(hi)) {
        lo = hi;
        hi *= 1.1;
        if (hi > 1e8 * tau_s) {
            return {StabilityKind::unconditional, 0.0};
        }
    }
    // to machine precision: until no double lies between the bounds
    for (double mid = 0.5 * (lo + hi); mid > lo && mid < hi; mid = 0.5 * (lo + hi)) {
        (stable(mid) ? lo : hi) = mid;
    }
    return {StabilityKind::finite, lo};
}

StabilityMeasurement largest_bounded_step(const std::function<bool(double)>& bounded, double tau_s) {
    double lo = 1e-3 * tau_s;
    if (!bounded(lo)) {
        return {lo, false};
    }
    double hi = lo;
    while (bounded(hi)) {
        lo = hi;
        hi *= 2.0;
        if (hi > 1e4 * tau_s) {
            return {lo, true};
        }
    }
    while (hi - lo > 1e-3 * lo) {
        const double mid = 0.5 * (lo + hi);
        (bounded(mid) ? lo : hi) = mid;
    }
    return {lo, false};
}

} // namespace odesim
