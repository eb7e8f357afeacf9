// Implicit (backward) Euler: first order, A-stable (L-stable); one evaluation and one solve per step.
#pragma once

#include "core/method.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

namespace odesim {

struct BackwardEuler {
    static constexpr std::string_view name = "backward-euler";
    static constexpr std::string_view summary = "implicit Euler, A-stable";
    static constexpr int order = 1;
    static constexpr int stages = 1;
    static constexpr bool implicit = true;
    static constexpr bool symplectic = false;

    /// R(z) = 1/(1 - z).
    static std::complex<double> stability(std::complex<double> z) { return 1.0 / (1.0 - z); }

    /// x_{n+1} = x_n + h·v_{n+1},  v_{n+1} = v_n + h·a(x_{n+1}, v_{n+1}).
    /// The scene is linear, a(x, v) = Ax·x + Av·v + a0, so substituting x_{n+1} leaves one D×D system
    ///   (I - h·Av - h²·Ax)·v_{n+1} = v_n + h·a(x_n, 0),
    /// solved directly: no iteration.
    template <AffineScene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        constexpr int d = S::dim;
        const Linearisation<d> lin = scene.linearisation();
        const Mat<d> lhs = Mat<d>::Identity() - h * lin.dadv - (h * h) * lin.dadx;
        const Vec<d> rhs = s.v + h * scene.acceleration(s.x, Vec<d>::Zero());
        s.v = lhs.partialPivLu().solve(rhs);
        s.x += h * s.v;
    }
};

} // namespace odesim
