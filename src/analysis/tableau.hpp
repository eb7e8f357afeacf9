// The analysis of a Butcher tableau: its order from the order conditions of the rooted trees, its stage
// order, its stability function R(z) and what R says: A- and L-stability, the stable intervals on the axes.
#pragma once

#include "core/tableau.hpp"

#include <complex>
#include <cstddef>
#include <optional>
#include <vector>

namespace odesim {

/// The number of rooted trees of each order 1..6 (1, 1, 2, 4, 9, 20): the order conditions checked.
std::vector<std::size_t> rooted_tree_counts();

/// The largest p ≤ 6 such that bᵀΦ(t) = 1/γ(t) holds to 10⁻¹² relative for every rooted tree t of order
/// ≤ p (Φ the elementary weights, γ the density); 0 for a method that is not consistent (Σb ≠ 1).
int order(const Tableau& t);

/// The largest q ≤ s such that Σ_j a_ij·c_j^(k-1) = c_i^k/k for every stage i and k = 1..q (to 10⁻¹²).
int stage_order(const Tableau& t);

// stability_function(t, z), R(z), is in core/tableau.hpp.

struct TableauStability {
    bool a_stable = false; ///< no pole in Re z < 0 and |R(iy)| ≤ 1 for every real y
    bool l_stable = false; ///< A-stable and R(∞) = 0
    /// The largest x with |R(−t)| ≤ 1 for every t in [0, x], and the largest y with |R(iy)| ≤ 1 for every
    /// y in [0, y] (0 when R grows at once); nothing where the interval is unbounded (beyond 10⁶).
    std::optional<double> real_axis_limit;
    std::optional<double> imag_axis_limit;
};

TableauStability stability(const Tableau& t);

/// The embedded method of a pair (the tableau with b̂ for b): its order, and its stable interval on the
/// negative real axis.
struct EmbeddedAnalysis {
    int order;
    std::optional<double> real_axis_limit;
};

/// What the analysis of a tableau finds: its kind, orders and stability, and its embedded method's
/// (`odesim methods`' columns).
struct TableauAnalysis {
    TableauKind kind;
    int order;
    int stage_order;
    TableauStability stability;
    std::optional<EmbeddedAnalysis> embedded; ///< nothing for a method that is not a pair
};

/// The tableau of a pair's embedded method: b̂ as its weights.
Tableau embedded_tableau(const Tableau& t);

TableauAnalysis analyse(const Tableau& t);

} // namespace odesim
