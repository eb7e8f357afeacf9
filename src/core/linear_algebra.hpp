// The dense solves of the implicit methods and of the tableau analysis, compiled once (linear_algebra.cpp)
// rather than in every translation unit that instantiates a method: Eigen's LU factorisations are the
// heaviest templates odesim uses (about 5 of the 11 s a study's file took to compile).
#pragma once

#include "core/state.hpp"

#include <Eigen/Core>
#include <Eigen/LU>

#include <optional>

namespace odesim {

/// M⁻¹ through an LU factorisation with partial pivoting (Eigen's PartialPivLU): what an implicit method
/// multiplies by at each step. Compiled once for the scenes' sizes, 1 and 3 (any other size is compiled
/// where it is used).
template <int D>
Mat<D> lu_inverse(const Mat<D>& m) {
    return Eigen::PartialPivLU<Mat<D>>(m).inverse();
}
extern template Mat<1> lu_inverse<1>(const Mat<1>&);
extern template Mat<3> lu_inverse<3>(const Mat<3>&);

/// X = M⁻¹·B through an LU factorisation with partial pivoting: a tableau method's stage system.
Eigen::MatrixXd lu_solve(const Eigen::MatrixXd& m, const Eigen::MatrixXd& b);

/// x = M⁻¹·b through an LU factorisation with full pivoting (Eigen's FullPivLU), or nothing when M is
/// singular to its rank threshold: a tableau's stability function at one z.
std::optional<Eigen::VectorXcd> solve_if_invertible(const Eigen::MatrixXcd& m, const Eigen::VectorXcd& b);

/// det(N)/det(D) through LU factorisations with full pivoting, or nothing when D is singular to its rank
/// threshold: a tableau's stability function at one z, without the cancellation of 1 + z·bᵀ(I − zA)⁻¹·1.
std::optional<std::complex<double>> determinant_ratio_if_invertible(const Eigen::MatrixXcd& n,
                                                                    const Eigen::MatrixXcd& d);

} // namespace odesim
