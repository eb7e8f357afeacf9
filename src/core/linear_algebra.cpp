#include "core/linear_algebra.hpp"

namespace odesim {

template Mat<1> lu_inverse<1>(const Mat<1>&);
template Mat<3> lu_inverse<3>(const Mat<3>&);

Eigen::MatrixXd lu_solve(const Eigen::MatrixXd& m, const Eigen::MatrixXd& b) {
    return Eigen::PartialPivLU<Eigen::MatrixXd>(m).solve(b);
}

std::optional<Eigen::VectorXcd> solve_if_invertible(const Eigen::MatrixXcd& m, const Eigen::VectorXcd& b) {
    const Eigen::FullPivLU<Eigen::MatrixXcd> lu(m);
    if (!lu.isInvertible()) {
        return std::nullopt;
    }
    return Eigen::VectorXcd(lu.solve(b));
}

std::optional<std::complex<double>> determinant_ratio_if_invertible(const Eigen::MatrixXcd& n,
                                                                    const Eigen::MatrixXcd& d) {
    const Eigen::FullPivLU<Eigen::MatrixXcd> lu(d);
    if (!lu.isInvertible()) {
        return std::nullopt;
    }
    return Eigen::FullPivLU<Eigen::MatrixXcd>(n).determinant() / lu.determinant();
}

} // namespace odesim
