// Spring scene: a mass hanging on a vertical spring under gravity, optional linear damping (1D).
#pragma once

#include "core/state.hpp"

#include <array>
#include <string_view>

namespace odesim {

/// Parameters of the hanging mass; y is measured upward from the spring's unstretched length.
struct SpringParams {
    double mass_kg = 5.0;        ///< > 0
    double k_n_per_m = 15.0;     ///< spring constant (kg/s²), > 0
    double damping_kg_per_s = 0; ///< linear damping c, >= 0
    double gravity_mps2 = 9.81;  ///< >= 0
    double y0_m = 0.0;           ///< initial displacement
    double v0_mps = 0.0;         ///< initial velocity
};

/// m·y'' = -k·y - c·y' - m·g.
class Spring {
public:
    static constexpr int dim = 1;
    using StateType = State<1>;
    static constexpr std::array<std::string_view, 1> position_names{"y_m"};
    static constexpr std::array<std::string_view, 1> velocity_names{"v_mps"};

    explicit Spring(const SpringParams& p);

    /// a = -(k/m)·y - (c/m)·v - g (m/s²).
    Vec<1> acceleration(const Vec<1>& y, const Vec<1>& v) const {
        return -omega2_ * y - gamma_ * v - Vec<1>::Constant(p_.gravity_mps2);
    }

    StateType initial_state() const;

    /// Closed form about the equilibrium y_eq = -m·g/k, with u = y - y_eq, α = c/(2m), D = k/m - α²:
    ///   u(t) = e^(-α·t)·(u0·C(t) + (v0 + α·u0)·S(t)),
    /// C = cos(√D·t), S = sin(√D·t)/√D under-damped (D > 0); C = 1, S = t critically damped (D = 0);
    /// C = cosh(√-D·t), S = sinh(√-D·t)/√-D over-damped (D < 0), evaluated as exponentials;
    /// near critical damping (|D|·t² < 0.1) by the power series both cases share.
    StateType exact(double t_s) const;

    /// Mechanical energy E = ½·m·v² + ½·k·y² + m·g·y (J); the zero of the potential is y = 0.
    /// Inline: the comparison takes it at every state, twice (the run's and the closed form's), and a call
    /// there would make the loop save its registers around it.
    double energy_j(const StateType& s) const {
        const double y = s.x(0);
        const double v = s.v(0);
        return 0.5 * p_.mass_kg * v * v + 0.5 * p_.k_n_per_m * y * y + p_.mass_kg * p_.gravity_mps2 * y;
    }

    /// Scale for energy errors, (m·g)²/k (J). Without gravity that is 0, and the scale is the energy of
    /// the initial oscillation, ½·k·y0² + ½·m·v0², or 1 J when the mass starts at rest at y = 0.
    double energy_scale_j() const;

    /// Amplitude of the motion about the equilibrium y_eq = -m·g/k, from its initial energy there:
    /// √(u0² + v0²·m/k), u0 = y0 - y_eq (m). The damped motion stays within it.
    double amplitude_m() const;

    /// Period of the undamped oscillation, 2π·√(m/k) (s).
    double period_s() const;

    /// a(y, v) = -(k/m)·y - (c/m)·v - g.
    Linearisation<1> linearisation() const;

private:
    SpringParams p_;
    double omega2_; ///< k/m (1/s²)
    double gamma_;  ///< c/m (1/s)
};

} // namespace odesim
