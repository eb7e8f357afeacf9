// The predicted run's step map from a tableau, R(h·Ĵ), compiled once.
#include "analysis/prediction.hpp"

#include <Eigen/LU>

namespace odesim {

Eigen::Matrix3d augmented_generator(double omega2, double gamma) {
    Eigen::Matrix3d j;
    j << 0.0, 1.0, 0.0, -omega2, -gamma, 1.0, 0.0, 0.0, 0.0;
    return j;
}

namespace {
/// The step of the map ŵ ↦ ŵ + K·ŵ on ŵ = (x, v, 1), from its increment K.
AffineStep affine_part(const Eigen::Matrix3d& increment) {
    return {increment.topLeftCorner<2, 2>(), increment.topRightCorner<2, 1>()};
}
} // namespace

std::optional<AffineStep> tableau_step(const Tableau& t, double h, double omega2, double gamma) {
    const Eigen::Matrix3d z = h * augmented_generator(omega2, gamma);
    const int s = t.stages();
    // I − A⊗Z and 1⊗Z, block (i, j) of the first being δ_ij·I − a_ij·Z.
    Eigen::MatrixXd lhs = Eigen::MatrixXd::Identity(3 * s, 3 * s);
    Eigen::MatrixXd rhs(3 * s, 3);
    for (int i = 0; i < s; ++i) {
        for (int j = 0; j < s; ++j) {
            lhs.block<3, 3>(3 * i, 3 * j) -= t.a(i, j) * z;
        }
        rhs.block<3, 3>(3 * i, 0) = z;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(lhs);
    if (!lu.isInvertible()) {
        return std::nullopt;
    }
    // R(Z) − I = (bᵀ⊗I)·K, formed without the identity
    const Eigen::MatrixXd k = lu.solve(rhs);
    Eigen::Matrix3d increment = Eigen::Matrix3d::Zero();
    for (int i = 0; i < s; ++i) {
        increment += t.b(i) * k.block<3, 3>(3 * i, 0);
    }
    if (!increment.allFinite()) {
        return std::nullopt;
    }
    return affine_part(increment);
}

} // namespace odesim
