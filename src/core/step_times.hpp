// The times of a fixed-step run as a person writes them: t_n = 0.35, not 0.35000000000000003.
#pragma once

#include <cmath>
#include <cstdint>

namespace odesim {

/// t_n for n = 0, 1, 2, ... at a fixed step dt. The step is read as the shortest decimal d·10⁻ᵉ that is
/// the same double (the form fmt prints it in: 0.07 is 7·10⁻²), and t_n is the double nearest to the
/// decimal n·d·10⁻ᵉ, computed exactly: while n·d < 2⁵³ both n·d and 10ᵉ (e ≤ 22) are exact doubles, so
/// the one division (n·d)/10ᵉ is correctly rounded. Beyond that (more than 2⁵³/d steps), and for a step
/// no decimal of at most 22 places gives, t_n = n·dt. Either way t_n reads back exactly.
class StepTimes {
public:
    explicit StepTimes(double dt_s) : dt_s_(dt_s) {
        constexpr double limit = 9007199254740992.0; // 2^53
        double scale = 1.0;
        for (int e = 0; e <= 22; ++e, scale *= 10.0) {
            const double d = std::round(dt_s * scale);
            if (d >= 1.0 && d < limit && d / scale == dt_s) {
                digits_ = static_cast<std::int64_t>(d);
                scale_ = scale;
                exact_steps_ = static_cast<std::int64_t>(limit / d);
                return;
            }
        }
    }

    double operator()(std::int64_t n) const {
        return n < exact_steps_ ? static_cast<double>(n * digits_) / scale_ : static_cast<double>(n) * dt_s_;
    }

    /// The step as d·10⁻ᵉ: d (0 when no decimal of at most 22 places gives it).
    std::int64_t digits() const { return digits_; }

private:
    double dt_s_;
    std::int64_t digits_ = 0;
    double scale_ = 1.0;
    std::int64_t exact_steps_ = 0; ///< n·d < 2^53 for n below this
};

} // namespace odesim
