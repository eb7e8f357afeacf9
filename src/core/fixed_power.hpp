// x^p for an exponent p fixed for a run: the step-size controller's power of the error norm, without the
// logarithm and exponential that std::pow or exp(p·log x) wait on in sequence.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <deque>
#include <numbers>
#include <utility>

namespace odesim {

/// x^p for x in [2^min_exponent, 2^(max_exponent + 1)) (x outside is taken at the nearer end, a NaN at
/// the lower), to a relative error below 5·10⁻⁷ for |p| ≤ 1/2, 1.5·10⁻⁷ for |p| ≤ 1/4 (the controllers'
/// exponents; tests/core/fixed_power_test.cpp); x^0 is 1 exactly. With x = 2^e·m, m in [1, 2): x^p =
/// 2^(p·e)·m^p, the first a table over e, the second a polynomial in t = 2m − 3 ∈ [−1, 1), the degree-7
/// Chebyshev interpolant of ((t + 3)/2)^p written in powers of t and evaluated by Estrin's scheme (t², t⁴
/// and the pairs beside them), beside a load, where std::pow and exp(p·log x) take two library calls one
/// after the other. (Degree 10, one level deeper, was accurate to 2·10⁻⁹ and took dopri5's adaptive step
/// 4 ns longer: a step's size needs no more than a few digits; tests/bench/README.md.)
class FixedPower {
public:
    static constexpr int min_exponent = -80;
    static constexpr int max_exponent = 80;
    static constexpr int degree = 7;

    explicit FixedPower(double p = 0.0) {
        of_exponent_.fill(1.0);
        coefficient_[0] = 1.0;
        if (p == 0.0) {
            return;
        }
        coefficient_[0] = 0.0;
        // Chebyshev interpolation at the degree + 1 Chebyshev points, then its series summed into
        // powers of t (T_j = 2t·T_{j−1} − T_{j−2}), each coefficient fitted once, with std::pow.
        constexpr int n = degree + 1;
        std::array<double, n> cheb{};
        for (int j = 0; j < n; ++j) {
            double sum = 0.0;
            for (int k = 0; k < n; ++k) {
                const double theta = std::numbers::pi * (k + 0.5) / n;
                sum += std::pow((std::cos(theta) + 3.0) / 2.0, p) * std::cos(j * theta);
            }
            cheb[static_cast<std::size_t>(j)] = (j == 0 ? 1.0 : 2.0) * sum / n;
        }
        std::array<double, n> t_prev{}; // T_{j−2} in powers of t
        std::array<double, n> t_cur{};  // T_{j−1}
        t_prev[0] = 1.0;                // T_0
        t_cur[1] = 1.0;                 // T_1
        coefficient_[0] = cheb[0];
        for (int i = 0; i < n; ++i) {
            coefficient_[static_cast<std::size_t>(i)] += cheb[1] * t_cur[static_cast<std::size_t>(i)];
        }
        for (int j = 2; j < n; ++j) {
            std::array<double, n> t_next{};
            for (int i = 0; i < n; ++i) {
                const auto u = static_cast<std::size_t>(i);
                t_next[u] = (i > 0 ? 2.0 * t_cur[u - 1] : 0.0) - t_prev[u];
                coefficient_[u] += cheb[static_cast<std::size_t>(j)] * t_next[u];
            }
            t_prev = t_cur;
            t_cur = t_next;
        }
        for (int e = min_exponent; e <= max_exponent; ++e) {
            of_exponent_[static_cast<std::size_t>(e - min_exponent)] = std::exp2(p * e);
        }
    }

    /// The FixedPower of p, fitted once per thread and exponent (about a microsecond): an adaptive run's
    /// controller takes its two here, so that the runs of a sweep, or a run's timing repeats, fit none
    /// again.
    [[gnu::noinline]] static const FixedPower& of(double p) {
        thread_local std::deque<std::pair<double, FixedPower>> fitted; // a deque keeps references
        for (const auto& [q, power] : fitted) {
            if (q == p) {
                return power;
            }
        }
        return fitted.emplace_back(p, FixedPower(p)).second;
    }

    double operator()(double x) const {
        constexpr double lo = 0x1p-80;
        constexpr double hi = 0x1.fffffffffffffp80;
        // max(lo, min(x, hi)): a NaN or a negative x is taken as lo, so that the table is never read
        // outside.
        const auto bits = std::bit_cast<std::uint64_t>(std::max(lo, std::min(x, hi)));
        const auto e = static_cast<int>(bits >> 52) - 1023; // x is positive and normal
        const double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);
        const double t = 2.0 * m - 3.0;
        const auto& c = coefficient_;
        const double t2 = t * t;
        const double t4 = t2 * t2;
        const double low = (c[0] + c[1] * t) + (c[2] + c[3] * t) * t2;
        const double high = (c[4] + c[5] * t) + (c[6] + c[7] * t) * t2;
        return (low + high * t4) * of_exponent_[static_cast<std::size_t>(e - min_exponent)];
    }

private:
    std::array<double, degree + 1> coefficient_{};
    std::array<double, max_exponent - min_exponent + 1> of_exponent_{};
};

} // namespace odesim
