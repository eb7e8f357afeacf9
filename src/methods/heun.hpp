// Heun's method (explicit trapezoid): second order, two evaluations per step.
#pragma once

#include "core/method.hpp"

namespace odesim {

struct Heun {
    static constexpr std::string_view name = "heun";
    static constexpr std::string_view summary = "Heun's method (explicit trapezoid)";
    static constexpr int order = 2;
    static constexpr int stages = 2;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() { return make_tableau(name, summary, {{0, 0}, {1, 0}}, {0.5, 0.5}); }

    /// R(z) = 1 + z + z²/2.
    static std::complex<double> stability(std::complex<double> z) { return taylor_stability<order>(z); }

    /// Euler predictor (x_p, v_p), then the mean of the slopes at both ends:
    ///   x_{n+1} = x + h/2·(v + v_p),  v_{n+1} = v + h/2·(a(x, v) + a(x_p, v_p)).
    template <Scene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        using V = Vec<S::dim>;
        const V a = scene.acceleration(s.x, s.v);
        const V xp = s.x + h * s.v;
        const V vp = s.v + h * a;
        s.x += (0.5 * h) * (s.v + vp);
        s.v += (0.5 * h) * (a + scene.acceleration(xp, vp));
    }
};

} // namespace odesim
