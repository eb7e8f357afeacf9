// Long-time behaviour on the undamped spring: the energy's drift and oscillation and the phase error per
// period, measured over many periods, and what theory says of them from R(iy) or the one-step matrix M(h).
#pragma once

#include "methods/registry.hpp"
#include "scenes/spring.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace odesim {

/// What a long run shows. The oscillation about the equilibrium has energy E ∝ (ω·u)² + v², u = y − y_eq;
/// with ε(t) = ln(E(t)/E(0)) (ΔE/E to first order, and linear in t where E grows or decays geometrically):
struct DriftMeasured {
    double energy_drift_per_period = 0.0; ///< the slope of the least-squares line of ε(t), times the period
    double energy_oscillation = 0.0;      ///< half the range of ε about that line
    double energy_error_max_rel = 0.0;    ///< max |E/E(0) − 1|
    /// The slope of the least-squares line of θ(t) − ω·t, θ the oscillation's unwrapped phase angle
    /// atan2(−v, ω·u) (positive: the numerical oscillation runs fast), times the period.
    double phase_error_per_period_rad = 0.0;
    std::int64_t steps = 0;
    bool diverged = false; ///< the fits are over the states before it
};

/// The undamped spring (the caller checks γ = 0 and a moving mass) run with `method` at dt_s for
/// `periods` periods.
DriftMeasured measure_drift(const AnyMethod& method, const Spring& spring, double dt_s, std::int64_t periods);

/// A long run's state at the end of a period: for log-log plots of its energy and phase error.
struct DriftSample {
    std::int64_t period = 0;
    double t_s = 0.0;              ///< of the first step at or after period·P
    double energy_error_rel = 0.0; ///< E/E(0) − 1
    double phase_error_rad = 0.0;  ///< θ − θ(0) − ω·t
};

/// The same run as measure_drift's, sampled at the ends of the periods round(10^(j/10)), j = 0, 1, …:
/// 1, 2, 3, 4, 5, 6, 8, 10, 13, 16, 20, …, about 10 a decade, up to `periods`.
std::vector<DriftSample> drift_series(const AnyMethod& method, const Spring& spring, double dt_s,
                                      std::int64_t periods);

/// Theory, per period of P/h steps, y = ω·h:
/// - a Runge–Kutta method multiplies the oscillation by R(iy) each step, in the coordinates (ω·u, v) a
///   rotation scaled by |R(iy)|: drift (P/h)·ln|R(iy)|², no oscillation, phase (P/h)·(arg R(iy) − y);
/// - a partitioned method's M(h) (det 1 undamped) keeps the form Q(w) = w × M·w (the symplectic product
///   of w and its image), so E/Q stays between the extreme eigenvalues λ₋, λ₊ of Q's matrix in (ω·u, v): an
///   oscillation of half-range ½·ln(λ₊/λ₋) (Verlet ½·ln(1/(1 − y²/4)), symplectic Euler
///   ½·ln((1 + y/2)/(1 − y/2))), drift (P/h)·ln det M = 0, phase (P/h)·(acos(tr M/2) − y), 2·asin(y/2) − y
///   per step for both.
/// Nothing where the step is unstable (|R(iy)| > 1 is still drift; for M, |tr M| ≥ 2).
struct DriftTheory {
    std::optional<double> energy_drift_per_period;
    std::optional<double> energy_oscillation;
    std::optional<double> phase_error_per_period_rad;
};

DriftTheory drift_theory(const AnyMethod& method, const Spring& spring, double dt_s);

} // namespace odesim
