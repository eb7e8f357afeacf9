// Explicit midpoint rule (RK2): second order, two evaluations per step.
#pragma once

#include "core/method.hpp"

namespace odesim {

struct Midpoint {
    static constexpr std::string_view name = "midpoint";
    static constexpr std::string_view summary = "explicit midpoint (RK2)";
    static constexpr int order = 2;
    static constexpr int stages = 2;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() { return make_tableau(name, summary, {{0, 0}, {0.5, 0}}, {0, 1}); }

    /// R(z) = 1 + z + z²/2.
    static std::complex<double> stability(std::complex<double> z) { return taylor_stability<order>(z); }

    /// Half an Euler step to t + h/2, then the full step with the slope found there:
    ///   x_m = x + h/2·v,  v_m = v + h/2·a(x, v),  x_{n+1} = x + h·v_m,  v_{n+1} = v + h·a(x_m, v_m).
    template <Scene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        using V = Vec<S::dim>;
        const V xm = s.x + (0.5 * h) * s.v;
        const V vm = s.v + (0.5 * h) * scene.acceleration(s.x, s.v);
        s.x += h * vm;
        s.v += h * scene.acceleration(xm, vm);
    }
};

} // namespace odesim
