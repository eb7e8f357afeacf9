// A test scene that is not affine: the pendulum θ'' = -ω0²·sin θ, released from rest at θ0, with its
// closed form in Jacobi elliptic functions. It meets Scene but not AffineScene.
#pragma once

#include "core/scene.hpp"

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include <array>
#include <cmath>
#include <string_view>

namespace odesim::test {

struct Pendulum {
    static constexpr int dim = 1;
    using StateType = State<1>;
    static constexpr std::array<std::string_view, 1> position_names{"theta_rad"};
    static constexpr std::array<std::string_view, 1> velocity_names{"omega_radps"};

    double omega0_per_s = 1.0; ///< √(g/L)
    double theta0_rad = 1.0;   ///< released from rest here, |θ0| < π

    /// θ'' = -ω0²·sin θ (rad/s²).
    Vec<1> acceleration(const Vec<1>& theta, const Vec<1>& /*omega*/) const {
        return Vec<1>::Constant(-omega0_per_s * omega0_per_s * std::sin(theta(0)));
    }

    StateType initial_state() const {
        StateType s;
        s.x(0) = theta0_rad;
        return s;
    }

    /// With k = sin(θ0/2), K = K(k) and u = K - ω0·t:
    ///   θ(t) = 2·asin(k·sn(u, k)),  θ'(t) = -2·k·ω0·cn(u, k).
    /// (sn(K) = 1, cn(K) = 0: θ(0) = θ0, θ'(0) = 0; and θ'' = -2·k·ω0²·sn·dn = -ω0²·sin θ.)
    StateType exact(double t_s) const {
        const double k = std::sin(0.5 * theta0_rad);
        const double u = boost::math::ellint_1(k) - omega0_per_s * t_s;
        double cn = 0.0;
        double dn = 0.0;
        const double sn = boost::math::jacobi_elliptic(k, u, &cn, &dn);
        StateType s;
        s.x(0) = 2.0 * std::asin(k * sn);
        s.v(0) = -2.0 * k * omega0_per_s * cn;
        return s;
    }
};

} // namespace odesim::test
