// Convergence order over the asymptotic range.
#include "analysis/convergence.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <vector>

namespace odesim {

namespace {
/// The least-squares line y = a + s·x through the n points (x(k), y(k)): its slope s and r².
struct Line {
    double slope = 0.0;
    double r2 = 0.0;
};
template <class X, class Y>
Line least_squares(std::size_t n_points, const X& x_of, const Y& y_of) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (std::size_t k = 0; k < n_points; ++k) {
        const double x = x_of(k);
        const double y = y_of(k);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
    }
    const double n = static_cast<double>(n_points);
    const double cov = n * sxy - sx * sy;
    const double var_x = n * sxx - sx * sx;
    const double var_y = n * syy - sy * sy;
    return {cov / var_x, var_y > 0 ? cov * cov / (var_x * var_y) : 1.0};
}
} // namespace

OrderEstimate estimate_order(std::span<const double> dt_s, std::span<const double> error, double floor,
                             double ceiling) {
    assert(dt_s.size() == error.size());
    std::vector<std::size_t> idx(dt_s.size());
    std::iota(idx.begin(), idx.end(), std::size_t{0});
    std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return dt_s[a] < dt_s[b]; });
    auto usable = [&](std::size_t i) {
        return std::isfinite(error[i]) && error[i] > floor && error[i] < ceiling;
    };
    auto local_slope = [&](std::size_t a, std::size_t b) {
        return std::log(error[b] / error[a]) / std::log(dt_s[b] / dt_s[a]);
    };

    // Longest window [first, last] of sorted positions: all usable, local slopes within 0.3 of each other.
    std::size_t best_first = 0;
    std::size_t best_len = 0;
    for (std::size_t first = 0; first < idx.size(); ++first) {
        if (!usable(idx[first])) {
            continue;
        }
        double lo = INFINITY;
        double hi = -INFINITY;
        std::size_t last = first;
        while (last + 1 < idx.size() && usable(idx[last + 1])) {
            const double s = local_slope(idx[last], idx[last + 1]);
            if (std::max(hi, s) - std::min(lo, s) > 0.3) {
                break;
            }
            lo = std::min(lo, s);
            hi = std::max(hi, s);
            ++last;
        }
        const std::size_t len = last - first + 1;
        if (len > best_len) { // strict: the earliest (smallest-step) window wins ties
            best_len = len;
            best_first = first;
        }
    }

    OrderEstimate est;
    if (best_len < 3) {
        const auto n_usable = std::count_if(idx.begin(), idx.end(), usable);
        est.note = n_usable < 3 ? "no asymptotic range: fewer than 3 errors between round-off and saturation"
                                : "no asymptotic range: the local slopes never agree over 3 steps";
        return est;
    }
    const Line fit = least_squares(
        best_len, [&](std::size_t k) { return std::log(dt_s[idx[best_first + k]]); },
        [&](std::size_t k) { return std::log(error[idx[best_first + k]]); });
    est.order = fit.slope;
    est.r2 = fit.r2;
    est.dt_lo_s = dt_s[idx[best_first]];
    est.dt_hi_s = dt_s[idx[best_first + best_len - 1]];
    est.points = static_cast<int>(best_len);
    return est;
}

std::optional<ErrorFloor> error_floor(std::span<const double> dt_s, std::span<const double> error) {
    std::optional<std::size_t> best; // the smallest error; of equal ones, the largest step's
    for (std::size_t i = 0; i < dt_s.size(); ++i) {
        if (std::isfinite(error[i]) &&
            (!best || error[i] < error[*best] || (error[i] == error[*best] && dt_s[i] > dt_s[*best]))) {
            best = i;
        }
    }
    if (!best) {
        return std::nullopt;
    }
    for (std::size_t i = 0; i < dt_s.size(); ++i) {
        if (dt_s[i] < dt_s[*best] && std::isfinite(error[i])) {
            return ErrorFloor{dt_s[*best], error[*best]};
        }
    }
    return std::nullopt; // still falling at the smallest step
}

ToleranceFit fit_tolerance(std::span<const double> rtol, std::span<const double> error,
                           std::span<const double> floor, double ceiling) {
    assert(rtol.size() == error.size() && rtol.size() == floor.size());
    ToleranceFit fit;
    for (std::size_t i = 0; i < rtol.size(); ++i) {
        if (std::isfinite(error[i]) && error[i] > floor[i] && error[i] < ceiling) {
            fit.used.push_back(i);
        }
    }
    if (fit.used.size() < 3) {
        fit.note = "no fit: fewer than 3 errors between round-off and saturation";
        fit.used.clear();
        return fit;
    }
    const Line line = least_squares(
        fit.used.size(), [&](std::size_t k) { return std::log(rtol[fit.used[k]]); },
        [&](std::size_t k) { return std::log(error[fit.used[k]]); });
    fit.slope = line.slope;
    fit.r2 = line.r2;
    const auto [lo, hi] = std::minmax_element(
        fit.used.begin(), fit.used.end(), [&](std::size_t a, std::size_t b) { return rtol[a] < rtol[b]; });
    fit.rtol_lo = rtol[*lo];
    fit.rtol_hi = rtol[*hi];
    return fit;
}

} // namespace odesim
