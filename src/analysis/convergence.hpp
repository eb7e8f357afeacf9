// Convergence order: the slope of log error against log dt over the range where the error is asymptotic.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace odesim {

/// What estimate_order found. Without an asymptotic range, `order` is empty and `note` says why.
struct OrderEstimate {
    std::optional<double> order; ///< least-squares slope of log e against log dt
    double dt_lo_s = 0.0;        ///< the range the fit used
    double dt_hi_s = 0.0;
    double r2 = 0.0; ///< of the fit
    int points = 0;  ///< in the fit
    std::string note;
};

/// Steps dt (any order) and their errors e. The asymptotic range is the longest run of consecutive
/// steps (at least 3) whose errors lie strictly between `floor` (round-off) and `ceiling` (saturation)
/// and whose local slopes log(e_i+1/e_i)/log(dt_i+1/dt_i) agree within 0.3; among equally long runs the
/// one at the smallest steps. Non-finite errors (diverged runs) are never in it.
OrderEstimate estimate_order(std::span<const double> dt_s, std::span<const double> error, double floor,
                             double ceiling);

/// Where the error stops falling as the step shrinks: the step of the smallest error and that error.
struct ErrorFloor {
    double dt_s = 0.0;
    double error = 0.0;
};

/// Steps dt (any order) and their errors e: the floor is the step of the smallest finite error when a
/// smaller step has a larger one — below it the error rises again or stays level, round-off having taken
/// over from truncation (a plain sum's round-off grows as the steps' count, ε·|y|·n; a compensated one's
/// stays near ε·|y|). Nothing when the error still falls at the smallest step (the floor lies below the
/// range) or no error is finite.
std::optional<ErrorFloor> error_floor(std::span<const double> dt_s, std::span<const double> error);

/// What fit_tolerance found: the slope s of log e = log C + s·log rtol (tolerance proportionality: ideally
/// 1) over the tolerances it used. Without 3 usable points, `slope` is empty and `note` says why.
struct ToleranceFit {
    std::optional<double> slope;
    double rtol_lo = 0.0; ///< the range the fit used
    double rtol_hi = 0.0;
    double r2 = 0.0;
    std::vector<std::size_t> used; ///< the indices of the points fitted
    std::string note;
};

/// Tolerances rtol (any order) and the errors e of the runs at them: the least-squares slope of log e
/// against log rtol over every point whose error is finite and lies strictly between its `floor` (the
/// round-off of that run) and `ceiling` (saturation). Unlike estimate_order, no window of agreeing local
/// slopes is sought: an adaptive run's error is proportional to its tolerance, or not, over the whole range
/// asked for.
ToleranceFit fit_tolerance(std::span<const double> rtol, std::span<const double> error,
                           std::span<const double> floor, double ceiling);

} // namespace odesim
