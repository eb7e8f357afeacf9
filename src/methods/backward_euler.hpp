// Implicit (backward) Euler: first order, A-stable (L-stable); one evaluation and one solve per step.
#pragma once

#include "core/linear_algebra.hpp"
#include "core/method.hpp"

#include <Eigen/Core>

namespace odesim {

struct BackwardEuler {
    static constexpr std::string_view name = "backward-euler";
    static constexpr std::string_view summary = "implicit Euler, A-stable";
    static constexpr int order = 1;
    static constexpr int stages = 1;
    static constexpr bool implicit = true;
    static constexpr bool symplectic = false;

    /// The method as a Butcher tableau, for the tableau analysis (`odesim methods`).
    static Tableau tableau() { return make_tableau(name, summary, {{1}}, {1}); }

    /// R(z) = 1/(1 - z).
    static std::complex<double> stability(std::complex<double> z) { return 1.0 / (1.0 - z); }

    /// x_{n+1} = x_n + h·v_{n+1},  v_{n+1} = v_n + h·a(x_{n+1}, v_{n+1}).
    /// The scene is linear, a(x, v) = Ax·x + Av·v + a0, so substituting x_{n+1} leaves one D×D system
    ///   (I - h·Av - h²·Ax)·v_{n+1} = v_n + h·a(x_n, 0),
    /// solved directly: no iteration. Its matrix depends on h only, so a run factors and inverts it once
    /// (prepare): each step then multiplies by the inverse.
    template <AffineScene S>
    struct Prepared {
        double h;
        Mat<S::dim> inverse; ///< of I - h·Av - h²·Ax, from its LU factors
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            s.v = inverse * (s.v + h * scene.acceleration(s.x, Vec<S::dim>::Zero()));
            s.x += h * s.v;
        }
    };

    template <AffineScene S>
    static Prepared<S> prepare(const S& scene, double h) {
        constexpr int d = S::dim;
        const Linearisation<d> lin = scene.linearisation();
        return {h, lu_inverse<d>(Mat<d>::Identity() - h * lin.dadv - (h * h) * lin.dadx)};
    }

    /// One step, with the matrix factored for it.
    template <AffineScene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        prepare(scene, h).step(scene, s);
    }
};

} // namespace odesim
