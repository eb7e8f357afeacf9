// The cubic Hermite interpolant of a step: values and derivatives at both ends.
#pragma once

namespace odesim {

/// Cubic Hermite interpolant on s ∈ [0, 1] of a quantity with values p0, p1 and derivatives (per second)
/// d0, d1 at the ends of a step of h seconds:
///   p(s) = h00·p0 + h10·h·d0 + h01·p1 + h11·h·d1,
///   h00 = 2s³ - 3s² + 1, h10 = s³ - 2s² + s, h01 = -2s³ + 3s², h11 = s³ - s².
/// Exact for cubics; for a smooth p its error is at most h⁴/384 · max |p⁗| over the step.
template <class T>
T hermite(const T& p0, const T& d0, const T& p1, const T& d1, double h, double s) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + ((s3 - 2 * s2 + s) * h) * d0 + (-2 * s3 + 3 * s2) * p1 +
           ((s3 - s2) * h) * d1;
}

} // namespace odesim
