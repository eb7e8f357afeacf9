// The Hermite interpolants of a step: cubic from values and derivatives at both ends, quintic with the
// second derivatives too.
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

/// The cubic Hermite interpolant's derivative in s (per unit of s, not per second).
template <class T>
T hermite_slope(const T& p0, const T& d0, const T& p1, const T& d1, double h, double s) {
    const double s2 = s * s;
    return (6 * s2 - 6 * s) * p0 + ((3 * s2 - 4 * s + 1) * h) * d0 + (-6 * s2 + 6 * s) * p1 +
           ((3 * s2 - 2 * s) * h) * d1;
}

/// Quintic Hermite interpolant on s ∈ [0, 1] of a quantity with values p0, p1, derivatives d0, d1 and second
/// derivatives c0, c1 (per second, per second²) at the ends of a step of h seconds:
///   p(s) = H0·p0 + H1·h·d0 + H2·h²·c0 + H3·p1 + H4·h·d1 + H5·h²·c1,
///   H0 = 1 − 10s³ + 15s⁴ − 6s⁵,  H1 = s − 6s³ + 8s⁴ − 3s⁵,  H2 = (s² − 3s³ + 3s⁴ − s⁵)/2,
///   H3 = 10s³ − 15s⁴ + 6s⁵,      H4 = −4s³ + 7s⁴ − 3s⁵,     H5 = (s³ − 2s⁴ + s⁵)/2.
/// Exact for quintics; for a smooth p its error is p⁽⁶⁾(ξ)/720·h⁶·s³(1 − s)³: at most h⁶/46080·max|p⁽⁶⁾|.
template <class T>
T quintic_hermite(const T& p0, const T& d0, const T& c0, const T& p1, const T& d1, const T& c1, double h,
                  double s) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    const double s4 = s3 * s;
    const double s5 = s4 * s;
    const double hh = h * h;
    return (1 - 10 * s3 + 15 * s4 - 6 * s5) * p0 + ((s - 6 * s3 + 8 * s4 - 3 * s5) * h) * d0 +
           ((s2 - 3 * s3 + 3 * s4 - s5) * 0.5 * hh) * c0 + (10 * s3 - 15 * s4 + 6 * s5) * p1 +
           ((-4 * s3 + 7 * s4 - 3 * s5) * h) * d1 + ((s3 - 2 * s4 + s5) * 0.5 * hh) * c1;
}

} // namespace odesim
