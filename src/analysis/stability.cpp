// The stability analysis' eigenvalues and searches, compiled once.
#include "analysis/stability.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace odesim {

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& m) {
    const Eigen::VectorXcd values = m.eigenvalues();
    return {values.data(), values.data() + values.size()};
}

double spectral_radius(const Eigen::Matrix2d& m) {
    double r = 0.0;
    for (std::complex<double> l : eigenvalues(Eigen::MatrixXd(m))) {
        r = std::max(r, std::abs(l));
    }
    return r;
}

StabilityTheory largest_stable_step(const std::function<double(double)>& radius, double tau_s) {
    constexpr double tol = 1e-10;
    auto stable = [&](double h) { return radius(h) <= 1.0 + tol; };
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
    while (hi - lo > 1e-13 * hi) {
        const double mid = 0.5 * (lo + hi);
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
