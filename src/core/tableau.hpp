// A Runge–Kutta method as its Butcher tableau: s stages, A (s × s), b and c (s each).
#pragma once

#include <Eigen/Core>

#include <string>

namespace odesim {

/// The coefficients of an s-stage Runge–Kutta method: stage i is evaluated at t + c_i·h from
/// y + h·Σ_j a_ij·k_j, and the step is y + h·Σ_i b_i·k_i.
struct Tableau {
    std::string name;
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    Eigen::VectorXd c;

    int stages() const { return static_cast<int>(b.size()); }
};

/// How the stages depend on each other: each on the earlier ones only (A strictly lower triangular),
/// on itself too (lower triangular), or on any (the rest).
enum class TableauKind { explicit_, diagonally_implicit, implicit };

constexpr const char* to_string(TableauKind k) {
    return k == TableauKind::explicit_             ? "explicit"
           : k == TableauKind::diagonally_implicit ? "diagonally-implicit"
                                                   : "implicit";
}

inline TableauKind kind(const Tableau& t) {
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

} // namespace odesim
