// Eigenvalues for the stability analysis, compiled once.
#include "analysis/stability.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>

namespace odesim {

std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& m) {
    const Eigen::VectorXcd values = m.eigenvalues();
    return {values.data(), values.data() + values.size()};
}

double spectral_radius(const Eigen::Matrix2d& m) {
    double r = 0.0;
    for (std::complex<double> l : eigenvalues(Eigen::MatrixXd(m))) {
        r = std::max(r, std::abs(l));
    }
    return r;
}

} // namespace odesim
