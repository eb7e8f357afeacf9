// The tableau's construction, classification and stability function, compiled once: their Eigen
// expressions (MatrixXcd among them) were instantiated in every translation unit that lists the methods.
#include "core/tableau.hpp"

#include "core/linear_algebra.hpp"

namespace odesim {

Tableau make_tableau(std::string_view name, std::string_view summary,
                     std::initializer_list<std::initializer_list<double>> a,
                     std::initializer_list<double> b) {
    Tableau t;
    t.name = name;
    t.summary = summary;
    const auto s = static_cast<Eigen::Index>(b.size());
    t.a = Eigen::MatrixXd::Zero(s, s);
    t.b = Eigen::VectorXd(s);
    Eigen::Index i = 0;
    for (const auto& row : a) {
        Eigen::Index j = 0;
        for (const double x : row) {
            t.a(i, j++) = x;
        }
        ++i;
    }
    i = 0;
    for (const double x : b) {
        t.b(i++) = x;
    }
    t.c = t.a.rowwise().sum();
    return t;
}

TableauKind kind(const Tableau& t) {
    bool strictly_lower = true;
    bool lower = true;
    for (int i = 0; i < t.stages(); ++i) {
        for (int j = i; j < t.stages(); ++j) {
            if (t.a(i, j) != 0.0) {
                strictly_lower = false;
                lower = lower && j == i;
            }
        }
    }
    return strictly_lower ? TableauKind::explicit_
           : lower        ? TableauKind::diagonally_implicit
                          : TableauKind::implicit;
}

std::optional<std::complex<double>> stability_function(const Tableau& t, std::complex<double> z) {
    // R(z) = 1 + z·bᵀ(I − zA)⁻¹·1 = det(I − zA + z·1bᵀ) / det(I − zA) (Hairer & Wanner II, IV.3): the
    // ratio keeps |R| to a few ulps at every z, where the sum cancels to eps·|z| (10⁻¹⁰ at |z| = 10⁶ for
    // the trapezoid, whose |R(iy)| is 1).
    const int s = t.stages();
    const Eigen::MatrixXcd identity = Eigen::MatrixXcd::Identity(s, s);
    const Eigen::MatrixXd a_minus_1b = t.a - Eigen::VectorXd::Ones(s) * t.b.transpose();
    return determinant_ratio_if_invertible(identity - z * a_minus_1b.cast<std::complex<double>>(),
                                           identity - z * t.a.cast<std::complex<double>>());
}

} // namespace odesim
