// A Runge–Kutta method as its Butcher tableau: s stages, A (s × s), b and c (s each).
#pragma once

#include <Eigen/Core>

#include <complex>

#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

namespace odesim {

/// The coefficients of an s-stage Runge–Kutta method: stage i is evaluated at t + c_i·h from
/// y + h·Σ_j a_ij·k_j, and the step is y + h·Σ_i b_i·k_i.
struct Tableau {
    std::string name;
    std::string summary; ///< one line, for `odesim methods`
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::VectorXd c;
    /// The embedded weights of a pair, b̂: the step's second solution y + h·Σ_i b̂_i·k_i, whose difference
    /// from the first estimates its error. Empty for a method that is not a pair.
    Eigen::VectorXd b_hat;

    int stages() const { return static_cast<int>(b.size()); }
    bool is_pair() const { return b_hat.size() > 0; }
};

/// A tableau from its rows (c the row sums of a, as in a file without c): how the built-in Runge–Kutta
/// methods declare theirs.
Tableau make_tableau(std::string_view name, std::string_view summary,
                     std::initializer_list<std::initializer_list<double>> a, std::initializer_list<double> b);

/// How the stages depend on each other: each on the earlier ones only (A strictly lower triangular),
/// on itself too (lower triangular), or on any (the rest).
enum class TableauKind { explicit_, diagonally_implicit, implicit };

constexpr const char* to_string(TableauKind k) {
    return k == TableauKind::explicit_             ? "explicit"
           : k == TableauKind::diagonally_implicit ? "diagonally-implicit"
                                                   : "implicit";
}

TableauKind kind(const Tableau& t);

/// R(z) = 1 + z·bᵀ(I − zA)⁻¹·1, the step's factor on y' = λy at z = hλ; nothing at a pole.
std::optional<std::complex<double>> stability_function(const Tableau& t, std::complex<double> z);

} // namespace odesim
