// The constant C of a run's error, max_abs_error ≈ C·dtᵖ: theory's from a Runge–Kutta method's error
// constant c on each scene, and the one fitted to measured errors over the order study's range.
#pragma once

#include "analysis/convergence.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <optional>
#include <span>

namespace odesim {

/// The undamped spring over duration T with amplitude A about the equilibrium and frequency ω: one step
/// multiplies the oscillation by R(iωh) = e^(iωh)·(1 + c·(iωh)^(p+1) + …), so after the T/h steps it is off
/// by (T/h)·|c|·(ωh)^(p+1) of A, growing linearly to its largest at T:
///   C = A·ω·T·|c|·ωᵖ.
/// Nothing for a damped spring, or without c.
std::optional<double> spring_error_coefficient(const Spring& spring, double duration_s,
                                               std::optional<double> c, int p);

/// The cannon with drag rate k, a0 = g and flight time T: a Runge–Kutta step keeps the linear invariant
/// x + v/k, so after n steps v − v∞ = R(−kh)ⁿ·(v0 − v∞) and the position error is −1/k times the
/// velocity's, with R(−kh)ⁿ − e^(−kt) = e^(−kt)·n·c·(−kh)^(p+1) + …:
///   |e(t)| ≈ |c|·k^(p−1)·|k·v0 − g|·t·e^(−kt)·hᵖ,
/// largest at t = 1/k, or at T if the flight ends first:
///   C = |c|·k^(p−1)·|k·v0 − g|·(T·e^(−kT) when k·T ≤ 1, else 1/(e·k)).
/// Drag-free (k → 0) it is |c|·|g|·T for p = 1 (Euler's g·t·h/2) and 0 for p ≥ 2 (the parabola is exact).
std::optional<double> cannon_error_coefficient(const Cannon& cannon, std::optional<double> c, int p);

/// The C fitted to the errors over the estimate's range [dt_lo_s, dt_hi_s] with the order p: the geometric
/// mean of e/dtᵖ there. Nothing without an estimate.
std::optional<double> fitted_error_coefficient(std::span<const double> dt_s, std::span<const double> error,
                                               const OrderEstimate& e, int p);

} // namespace odesim
