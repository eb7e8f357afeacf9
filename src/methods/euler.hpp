// Explicit (forward) Euler: first order, one evaluation per step.
#pragma once

#include "core/method.hpp"

namespace odesim {

struct Euler {
    static constexpr std::string_view name = "euler";
    static constexpr std::string_view summary = "explicit (forward) Euler";
    static constexpr int order = 1;
    static constexpr int stages = 1;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() { return make_tableau(name, summary, {{0}}, {1}); }

    /// R(z) = 1 + z.
    static std::complex<double> stability(std::complex<double> z) { return taylor_stability<order>(z); }

    /// x_{n+1} = x_n + h·v_n,  v_{n+1} = v_n + h·a(x_n, v_n).
    template <Scene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        const Vec<S::dim> a = scene.acceleration(s.x, s.v);
        s.x += h * s.v;
        s.v += h * a;
    }
};

} // namespace odesim
