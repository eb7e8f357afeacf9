// Velocity Verlet: second order, time-reversible and symplectic without drag; two evaluations per step.
#pragma once

#include "core/linear_algebra.hpp"
#include "core/method.hpp"

#include <Eigen/Core>

namespace odesim {

struct Verlet {
    static constexpr std::string_view name = "verlet";
    static constexpr std::string_view summary =
        "velocity Verlet, velocity update solved exactly for linear drag";
    static constexpr int order = 2;
    static constexpr int stages = 2;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = true;

    /// Amplification matrix on x'' = -ω²·x - γ·x', acting on (x, v):
    ///   x' = (1 - h²ω²/2)·x + h·(1 - hγ/2)·v,
    ///   (1 + hγ/2)·v' = -(h/2)·ω²·(x + x') + (1 - hγ/2)·v.
    /// Undamped, its determinant is 1 and it is stable for ω·h ≤ 2.
    static Eigen::Matrix2d stability_matrix(double h, double omega2, double gamma) {
        const double a = 1.0 - 0.5 * h * h * omega2;
        const double b = h * (1.0 - 0.5 * h * gamma);
        const double d = 1.0 + 0.5 * h * gamma;
        Eigen::Matrix2d m;
        m << a, b, -0.5 * h * omega2 * (1.0 + a) / d, (1.0 - 0.5 * h * gamma - 0.5 * h * omega2 * b) / d;
        return m;
    }

    /// The step's response to a constant acceleration a0 (x'' = −ω²·x − γ·x' + a0): one step is
    /// w ↦ M·w + d·a0 with d_x = h²/2 (from x's update) and, a0 entering a(x_n, v_n) once and a(x_{n+1}, 0)
    /// once directly and once through x_{n+1}'s h²/2·a0,
    ///   (1 + hγ/2)·d_v = (h/2)·(2 − ω²·h²/2) = h·(1 − ω²·h²/4).
    static Eigen::Vector2d forcing_response(double h, double omega2, double gamma) {
        return {0.5 * h * h, h * (1.0 - 0.25 * omega2 * h * h) / (1.0 + 0.5 * h * gamma)};
    }

    /// x_{n+1} = x_n + h·v_n + h²/2·a(x_n, v_n),
    /// v_{n+1} = v_n + h/2·(a(x_n, v_n) + a(x_{n+1}, v_{n+1})).
    /// The second line is implicit in v_{n+1} because drag makes a depend on v. The scene's
    /// acceleration is affine in v, a(x, v) = a(x, 0) + Av·v, so the update is solved exactly,
    ///   (I - h/2·Av)·v_{n+1} = v_n + h/2·(a(x_n, v_n) + a(x_{n+1}, 0)),
    /// which keeps second order; the usual explicit fallback (a evaluated at v_n) would drop to first.
    /// The matrix depends on h only, so a run factors and inverts it once (prepare):
    /// each step then multiplies by the inverse.
    template <AffineScene S>
    struct Prepared {
        double h;
        Mat<S::dim> inverse; ///< of I - h/2·Av, from its LU factors
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            constexpr int d = S::dim;
            const Vec<d> a = scene.acceleration(s.x, s.v);
            s.x += h * s.v + (0.5 * h * h) * a;
            s.v = inverse * (s.v + (0.5 * h) * (a + scene.acceleration(s.x, Vec<d>::Zero())));
        }
    };

    template <AffineScene S>
    static Prepared<S> prepare(const S& scene, double h) {
        constexpr int d = S::dim;
        return {h, lu_inverse<d>(Mat<d>::Identity() - (0.5 * h) * scene.linearisation().dadv)};
    }

    /// One step, with the matrix factored for it.
    template <AffineScene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        prepare(scene, h).step(scene, s);
    }
};

} // namespace odesim
