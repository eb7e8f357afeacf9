// State of a particle scene: position and velocity as fixed-size Eigen vectors.
// D = 3 for the cannon, D = 1 for the spring; nothing here allocates.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace odesim {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

/// Position x (m) and velocity v (m/s) of one particle.
template <int D>
struct State {
    Vec<D> x = Vec<D>::Zero();
    Vec<D> v = Vec<D>::Zero();
};

/// The acceleration of a scene is affine in the state: a(x, v) = Ax·x + Av·v + a0.
/// Implicit methods and the stability analysis use these blocks of the Jacobian.
template <int D>
struct Linearisation {
    Mat<D> dadx = Mat<D>::Zero(); ///< ∂a/∂x (1/s²)
    Mat<D> dadv = Mat<D>::Zero(); ///< ∂a/∂v (1/s)
    Vec<D> a0 = Vec<D>::Zero();   ///< a(0, 0) (m/s²)
};

/// True when every component is finite and below `limit` in magnitude.
template <int D>
bool is_bounded(const State<D>& s, double limit) {
    // One comparison per component, `|c| < limit`, so that NaN fails it. The components are compared in
    // pairs, as two-lane vectors (the GCC and clang vector extension), and the failures combined without
    // branches: for the cannon, three packed comparisons and one test per step. Written one component at
    // a time, the compiler packed four of the six and left the last two as two compares and branches,
    // 8 more instructions in a step of about 50 (explicit Euler on the cannon). Without branches because a
    // chain of them splits the scheduling of the step around it (about 25 % of an RK4 cannon step,
    // measured with odesim_bench).
    using Pair = double __attribute__((vector_size(16)));
    using Mask = long long __attribute__((vector_size(16)));
    const auto component = [&s](int i) { return i < D ? s.x(i) : s.v(i - D); };
    const Pair lim = {limit, limit};
    Mask failed = {0, 0};
    for (int i = 0; i < 2 * D; i += 2) {
        const Pair magnitude = {std::abs(component(i)), std::abs(component(i + 1))};
        failed |= ~(magnitude < lim);
    }
    return (failed[0] | failed[1]) == 0;
}

} // namespace odesim
