// One step of an isotropic affine scene as an affine map of the state: the exact flow's (e^(h·Ĵ)) and the
// states it advances, for the closed form along a run (exact_path.hpp) and the predicted runs
// (prediction.hpp).
#pragma once

#include "core/state.hpp"

#include <Eigen/Core>

#include <optional>

namespace odesim {

/// One step of h on one axis of an isotropic affine scene, x'' = −ω²·x − γ·x' + a0, as an affine map of
/// w = (x, v): w ↦ w + k·w + d·a0, its increment kept apart from the identity (k = M − I) so that the
/// states can be summed as a run sums them, without the digits of I + k that k would lose.
struct AffineStep {
    Eigen::Matrix2d k = Eigen::Matrix2d::Zero();
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
};

/// The augmented system ŵ = (x, v, 1), ŵ' = Ĵ·ŵ with Ĵ = [[0, 1, 0], [−ω², −γ, 1], [0, 0, 0]] (a0 = 1):
/// homogeneous, so that a Runge–Kutta step is exactly ŵ ↦ R(h·Ĵ)·ŵ, the forcing included.
Eigen::Matrix3d augmented_generator(double omega2, double gamma);

/// The exact flow over a step of h as an AffineStep: e^(h·Ĵ) − I on the augmented system, so that the closed
/// form at t + h is its step from the closed form at t, whatever that state is. Computed once per step size
/// in long double (scaling and squaring of the Taylor series of e^Y − I, the increment kept apart from I),
/// within an ulp of double in each entry for h·ρ(Ĵ) ≤ 1, the steps it is used for.
AffineStep exact_step(double h, double omega2, double gamma);

/// The rates (ω², γ) of an isotropic linearisation, Ax = −ω²·I and Av = −γ·I, as both scenes' are; nothing
/// for another.
template <int D>
std::optional<Eigen::Vector2d> isotropic_rates(const Linearisation<D>& lin) {
    const bool isotropic =
        lin.dadx == lin.dadx(0, 0) * Mat<D>::Identity() && lin.dadv == lin.dadv(0, 0) * Mat<D>::Identity();
    return isotropic ? std::optional<Eigen::Vector2d>({-lin.dadx(0, 0), -lin.dadv(0, 0)}) : std::nullopt;
}

namespace detail {
/// States advanced by an AffineStep (a predicted run's, or the closed form along a run), a column (x_i, v_i)
/// per axis: the increment added with Kahan's compensated summation (c the part rounded away, carried to the
/// next step), so that their own round-off does not grow with the steps and stays below a run's.
template <int D>
struct AxisStates {
    Eigen::Matrix<double, 2, D> w = Eigen::Matrix<double, 2, D>::Zero();
    Eigen::Matrix<double, 1, D> a0 = Eigen::Matrix<double, 1, D>::Zero();
    Eigen::Matrix<double, 2, D> c = Eigen::Matrix<double, 2, D>::Zero();

    /// Axis by axis, each column (x_i, v_i) one register's pair of doubles: k·w + d·a0 − c as the matrix
    /// product would sum it, written out so that the compiler keeps the pairs packed (Eigen's product of
    /// these small fixed sizes goes coefficient by coefficient).
    [[gnu::always_inline]] void advance(const AffineStep& step) {
        for (int j = 0; j < D; ++j) {
            const Eigen::Vector2d y =
                step.k.col(0) * w(0, j) + step.k.col(1) * w(1, j) + step.d * a0(j) - c.col(j);
            const Eigen::Vector2d t = w.col(j) + y;
            c.col(j) = (t - w.col(j)) - y;
            w.col(j) = t;
        }
    }
    [[gnu::always_inline]] State<D> state() const {
        State<D> s;
        s.x = w.row(0).transpose();
        s.v = w.row(1).transpose();
        return s;
    }
};
} // namespace detail

} // namespace odesim
