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

std::array<std::complex<double>, 2> axis_modes(double omega2, double gamma) {
    // Each "+ 0.0" turns a −0 into 0 (the undamped spring's real parts, the free fall's modes).
    const double half = 0.5 * gamma;
    const double disc = half * half - omega2;
    if (disc < 0.0) {
        const double im = std::sqrt(-disc);
        return {std::complex<double>(-half + 0.0, im), std::complex<double>(-half + 0.0, -im)};
    }
    const double large = -(half + std::copysign(std::sqrt(disc), half)) + 0.0;
    const double small = large != 0.0 ? omega2 / large + 0.0 : 0.0;
    return {large, small};
}

std::array<std::complex<double>, 2> eigenvalues2(const Eigen::Matrix2d& m) {
    const double half_trace = 0.5 * (m(0, 0) + m(1, 1));
    const double det = m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
    const std::complex<double> root = std::sqrt(std::complex<double>(half_trace * half_trace - det, 0.0));
    return {half_trace + root, half_trace - root};
}

double partitioned_excess(const Eigen::Matrix2d& m, bool zero_mode, bool imaginary_modes) {
    const double tolerance = imaginary_modes ? radius_tolerance : 0.0;
    const std::array<std::complex<double>, 2> mu = eigenvalues2(m);
    if (!zero_mode || mu[0].imag() != 0.0) {
        return spectral_radius(m) - 1.0 - tolerance;
    }
    // the zero mode's multiplier, 1 but for round-off, is the eigenvalue nearer 1: the other one counts
    const bool first_is_zero_mode = std::abs(mu[0].real() - 1.0) <= std::abs(mu[1].real() - 1.0);
    return std::abs((first_is_zero_mode ? mu[1] : mu[0]).real()) - 1.0 - tolerance;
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
