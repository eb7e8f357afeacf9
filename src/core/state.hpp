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
    // One comparison per component, so that NaN fails it; combined without branches (&, not &&), so that
    // the check costs a few instructions per step instead of a chain of branches that splits the
    // scheduling of the step around it (about 25 % of an RK4 cannon step, measured with odesim_bench).
    unsigned ok = 1;
    for (int i = 0; i < D; ++i) {
        ok &= static_cast<unsigned>(std::abs(s.x(i)) < limit);
        ok &= static_cast<unsigned>(std::abs(s.v(i)) < limit);
    }
    return ok != 0;
}

} // namespace odesim
