// Convergence order: the slope of log error against log dt over the range where the error is asymptotic.
#pragma once

#include <optional>
#include <span>
#include <string>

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

} // namespace odesim
