// Semi-implicit (symplectic) Euler: velocity first, then position with the new velocity.
// The seed report calls it "Back Euler". First order, one evaluation per step.
#pragma once

#include "core/method.hpp"

#include <Eigen/Core>

namespace odesim {

struct SymplecticEuler {
    static constexpr std::string_view name = "symplectic-euler";
    static constexpr std::string_view summary = "semi-implicit Euler: v first, then x with the new v";
    static constexpr int order = 1;
    static constexpr int stages = 1;
    static constexpr bool implicit = false;
    static constexpr bool symplectic = true;

    /// Amplification matrix on x'' = -ω²·x - γ·x', acting on (x, v):
    ///   v' = (1 - hγ)·v - hω²·x,  x' = x + h·v'.
    /// Undamped, its eigenvalues lie on the unit circle for ω·h ≤ 2.
    static Eigen::Matrix2d stability_matrix(double h, double omega2, double gamma) {
        Eigen::Matrix2d m;
        m << 1.0 - h * h * omega2, h * (1.0 - h * gamma), -h * omega2, 1.0 - h * gamma;
        return m;
    }

    /// The step's response to a constant acceleration a0 (x'' = −ω²·x − γ·x' + a0): one step is
    /// w ↦ M·w + d·a0 with d = (h², h) (v gains h·a0, and x then h times that).
    static Eigen::Vector2d forcing_response(double h, double /*omega2*/, double /*gamma*/) {
        return {h * h, h};
    }

    /// v_{n+1} = v_n + h·a(x_n, v_n),  x_{n+1} = x_n + h·v_{n+1}.
    template <Scene S>
    ODESIM_STEP void step(const S& scene, typename S::StateType& s, double h) {
        s.v += h * scene.acceleration(s.x, s.v);
        s.x += h * s.v;
    }
};

} // namespace odesim
