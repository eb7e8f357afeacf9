// Implicit trapezoidal rule (Crank–Nicolson): second order, A-stable; two evaluations and one solve per step.
#pragma once

#include "core/linear_algebra.hpp"
#include "core/method.hpp"

#include <Eigen/Core>

namespace odesim {

struct Trapezoid {
    static constexpr std::string_view name = "trapezoid";
    static constexpr std::string_view summary = "implicit trapezoidal rule, A-stable";
    static constexpr int order = 2;
    static constexpr int stages = 2;
    static constexpr bool implicit = true;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() { return make_tableau(name, summary, {{0, 0}, {0.5, 0.5}}, {0.5, 0.5}); }

    /// R(z) = (1 + z/2)/(1 - z/2).
    static std::complex<double> stability(std::complex<double> z) {
        return (1.0 + 0.5 * z) / (1.0 - 0.5 * z);
    }

    /// x_{n+1} = x_n + h/2·(v_n + v_{n+1}),  v_{n+1} = v_n + h/2·(a(x_n, v_n) + a(x_{n+1}, v_{n+1})).
    /// With a(x, v) = Ax·x + Av·v + a0, substituting x_{n+1} leaves one D×D system
    ///   (I - h/2·Av - h²/4·Ax)·v_{n+1} = v_n + h/2·(a(x_n, v_n) + a(x_n + h/2·v_n, 0)),
    /// solved directly: no iteration. Its matrix depends on h only, so a run factors and inverts it once
    /// (prepare): each step then multiplies by the inverse.
    template <AffineScene S>
    struct Prepared {
        double h;
        Mat<S::dim> inverse; ///< of I - h/2·Av - h²/4·Ax, from its LU factors
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            constexpr int d = S::dim;
            const Vec<d> x_half = s.x + (0.5 * h) * s.v;
            Vec<d> a_start = scene.acceleration(s.x, s.v);
            keep_scalar(a_start); // not paired with the second acceleration (core/state.hpp)
            const Vec<d> v_new =
                inverse * (s.v + (0.5 * h) * (a_start + scene.acceleration(x_half, Vec<d>::Zero())));
            s.x += (0.5 * h) * (s.v + v_new);
            s.v = v_new;
        }
    };

    template <AffineScene S>
    static Prepared<S> prepare(const S& scene, double h) {
        constexpr int d = S::dim;
        const Linearisation<d> lin = scene.linearisation();
        return {h, lu_inverse<d>(Mat<d>::Identity() - (0.5 * h) * lin.dadv - (0.25 * h * h) * lin.dadx)};
    }

    /// One step, with the matrix factored for it.
    template <AffineScene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        prepare(scene, h).step(scene, s);
    }
};

} // namespace odesim
