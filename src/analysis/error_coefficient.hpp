// The constant C of a run's error, max_abs_error ≈ C·dtᵖ: theory's from a Runge–Kutta method's error
// constant c, or a partitioned method's one-step matrix M(h), on each scene; and the one fitted to measured
// errors over the order study's range.
#pragma once

#include "analysis/convergence.hpp"
#include "methods/registry.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <optional>
#include <span>

namespace odesim {

/// The spring over duration T, any damping: its motion about the equilibrium, w = (u, u'), obeys w' = J·w,
/// and a Runge–Kutta step is R(hJ) = e^(hJ)·(I + c·(hJ)^(p+1) + …), so after n = t/h steps
/// R(hJ)ⁿ − e^(tJ) = c·t·hᵖ·J^(p+1)·e^(tJ) + …: the position is off by c·hᵖ·t·u^(p+1)(t), and
///   C = |c|·max over t in [0, T] of t·|u^(p+1)(t)|
/// (u^(p+1) = (J^(p+1)·w)₀ on the closed form's state; undamped its envelope is A·ω^(p+1)·t, so
/// C ≤ A·ω·T·|c|·ωᵖ, reached within the last half period; damped, the envelope A₀·ω^(p+1)·t·e^(−ζωt) of
/// the eigenvalues −ζω ± iω_d, |λ| = ω, peaks at t = 1/(ζω) or at T). Nothing without c.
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

/// Theory's C for `method` on the spring over T: a Runge–Kutta method's from its error constant; on the
/// undamped spring (u0 = y0 − y_eq, ω) also the partitioned methods', from their M(h), whose eigenvalues
/// e^(±iθ) share cos θ = 1 − (ωh)²/2, a frequency θ/h = 2·asin(ωh/2)/h = ω·(1 + (ωh)²/24 + …):
/// - Verlet: x_n = u0·cos(nθ) + h·v0·sin(nθ)/sin θ, the phase error ω·(ωh)²/24·t its whole growing error,
///   as a Runge–Kutta method's of p = 2 and |c| = 1/24: C = max t·|u'''(t)|/24 (≤ A·ω³·T/24; the bounded
///   amplitude error (v0/ω)·(ωh)²/8 is left out);
/// - symplectic Euler: x_n = u0·cos(nθ) + (h·v0 − (ωh)²·u0/2)·sin(nθ)/sin θ, whose first-order error does
///   not grow, −(ωh/2)·u0·sin(ωt): C = ω·|u0|/2·max |sin(ωt)| (its phase error is of second order).
/// Nothing for the partitioned methods on a damped spring.
std::optional<double> spring_error_coefficient(const Spring& spring, double duration_s, const AnyMethod& method);

/// Theory's C for a Runge–Kutta `method` on the cannon; nothing for the partitioned ones (Verlet's
/// position update is not the trapezoid rule its velocity's is: no invariant x + v/k).
std::optional<double> cannon_error_coefficient(const Cannon& cannon, const AnyMethod& method);

/// The C fitted to the errors over the estimate's range [dt_lo_s, dt_hi_s] with the order p: the geometric
/// mean of e/dtᵖ there. Nothing without an estimate.
std::optional<double> fitted_error_coefficient(std::span<const double> dt_s, std::span<const double> error,
                                               const OrderEstimate& e, int p);

} // namespace odesim
