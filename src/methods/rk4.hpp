// Classical fourth-order Runge–Kutta: four evaluations per step.
#pragma once

#include "core/method.hpp"

namespace odesim {

struct Rk4 {
    static constexpr std::string_view name = "rk4";
    static constexpr std::string_view summary = "classical Runge-Kutta";
    static constexpr int order = 4;
    static constexpr int stages = 4;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() {
        return make_tableau(name, summary, {{0, 0, 0, 0}, {0.5, 0, 0, 0}, {0, 0.5, 0, 0}, {0, 0, 1, 0}},
                            {1.0 / 6, 1.0 / 3, 1.0 / 3, 1.0 / 6});
    }

    /// R(z) = 1 + z + z²/2 + z³/6 + z⁴/24.
    static std::complex<double> stability(std::complex<double> z) { return taylor_stability<order>(z); }

    /// On y = (x, v), y' = (v, a(x, v)):
    ///   k1 = f(y), k2 = f(y + h/2·k1), k3 = f(y + h/2·k2), k4 = f(y + h·k3),
    ///   y_{n+1} = y + h/6·(k1 + 2·k2 + 2·k3 + k4).
    /// The position slopes are velocities: k_i,x = v of the stage, k_i,v = a of the stage.
    template <Scene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        using V = Vec<S::dim>;
        const double h2 = 0.5 * h;
        const V a1 = scene.acceleration(s.x, s.v);
        const V v2 = s.v + h2 * a1;
        const V a2 = scene.acceleration(s.x + h2 * s.v, v2);
        const V v3 = s.v + h2 * a2;
        const V a3 = scene.acceleration(s.x + h2 * v2, v3);
        const V v4 = s.v + h * a3;
        const V a4 = scene.acceleration(s.x + h * v3, v4);
        const double h6 = h / 6.0;
        const double h3 = h / 3.0;
        s.x += h6 * (s.v + 2.0 * (v2 + v3) + v4);
        // a4 is the last slope the step computes: everything else is summed while it is evaluated, so
        // that only one multiply-add follows it on the step's critical path.
        const V v_early = s.v + h6 * a1 + h3 * (a2 + a3);
        s.v = v_early + h6 * a4;
    }
};

} // namespace odesim
