// The analysis of a Butcher tableau: order conditions over the rooted trees, stage order, R(z).
#include "analysis/tableau.hpp"

#include "analysis/stability.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

namespace odesim {

namespace {

constexpr int max_order = 6;
/// Of the order conditions and A's eigenvalues: quantities computed from the coefficients by sums and
/// products of s² terms, not a bound on |R|.
constexpr double tolerance = 1e-12;

/// A rooted tree: its order (number of nodes) and the trees at its root's children (indices into the
/// list being built, non-increasing, so that each tree is listed once).
struct Tree {
    int order;
    std::vector<int> children;
};

/// Every rooted tree of order 1..max_order, by increasing order: a root and a forest of smaller trees.
const std::vector<Tree>& rooted_trees() {
    static const std::vector<Tree> trees = [] {
        std::vector<Tree> all{{1, {}}};
        for (int n = 2; n <= max_order; ++n) {
            std::vector<Tree> of_order_n;
            std::vector<int> forest;
            const std::function<void(int, int)> grow = [&](int remaining, int largest) {
                if (remaining == 0) {
                    of_order_n.push_back({n, forest});
                    return;
                }
                for (int id = largest; id >= 0; --id) {
                    if (all[static_cast<std::size_t>(id)].order <= remaining) {
                        forest.push_back(id);
                        grow(remaining - all[static_cast<std::size_t>(id)].order, id);
                        forest.pop_back();
                    }
                }
            };
            grow(n - 1, static_cast<int>(all.size()) - 1);
            all.insert(all.end(), of_order_n.begin(), of_order_n.end());
        }
        return all;
    }();
    return trees;
}

bool close(double value, double expected, double scale) {
    return std::abs(value - expected) <= tolerance * std::max(std::abs(expected), scale);
}

} // namespace

std::vector<std::size_t> rooted_tree_counts() {
    std::vector<std::size_t> counts(max_order, 0);
    for (const Tree& t : rooted_trees()) {
        ++counts[static_cast<std::size_t>(t.order - 1)];
    }
    return counts;
}

int order(const Tableau& t) {
    const std::vector<Tree>& trees = rooted_trees();
    // Φ(tree): the stages' elementary weights, 1 for the single node, else the product over the root's
    // children of A·Φ(child); γ(tree): its order times its children's γ.
    std::vector<Eigen::VectorXd> phi;
    std::vector<double> gamma;
    int holds_up_to = max_order;
    for (const Tree& tree : trees) {
        Eigen::VectorXd weights = Eigen::VectorXd::Ones(t.stages());
        double g = tree.order;
        for (int child : tree.children) {
            weights = weights.cwiseProduct(t.a * phi[static_cast<std::size_t>(child)]);
            g *= gamma[static_cast<std::size_t>(child)];
        }
        const double scale = t.b.cwiseAbs().dot(weights.cwiseAbs());
        if (!close(t.b.dot(weights), 1.0 / g, scale)) {
            holds_up_to = std::min(holds_up_to, tree.order - 1);
        }
        phi.push_back(std::move(weights));
        gamma.push_back(g);
    }
    return holds_up_to;
}

int stage_order(const Tableau& t) {
    int q = 0;
    for (int k = 1; k <= t.stages(); ++k) {
        const Eigen::VectorXd lhs = t.a * t.c.array().pow(k - 1).matrix();
        const Eigen::VectorXd rhs = t.c.array().pow(k) / k;
        for (int i = 0; i < t.stages(); ++i) {
            if (!close(lhs(i), rhs(i), t.a.row(i).cwiseAbs().sum())) {
                return q;
            }
        }
        q = k;
    }
    return q;
}

namespace {

/// |R(z)| ≤ 1; a pole is not. On the imaginary axis, where |R| may be 1 over an interval, to the few
/// ulps every test of |R| ≤ 1 in odesim allows (radius_tolerance; R is a ratio of determinants, accurate to
/// a few ulps at every z); elsewhere exactly, so that a limit is the root of |R| = 1 itself.
bool bounded_at(const Tableau& t, std::complex<double> z) {
    const std::optional<std::complex<double>> r = stability_function(t, z);
    return r && std::abs(*r) <= 1.0 + (z.real() == 0.0 ? radius_tolerance : 0.0);
}

/// The largest x with bounded_at(point(u)) for every u in [0, x], by factors of 1.005 from `from` up to
/// 10⁶, then bisection until the bounds are adjacent doubles; nothing when every point up to 10⁶ is bounded.
std::optional<double> limit_along(const Tableau& t, const std::function<std::complex<double>(double)>& point,
                                  double from) {
    double lo = 0.0;
    for (double x = from; x <= 1e6; x *= 1.005) {
        if (!bounded_at(t, point(x))) {
            double hi = x;
            for (double mid = 0.5 * (lo + hi); mid > lo && mid < hi; mid = 0.5 * (lo + hi)) {
                (bounded_at(t, point(mid)) ? lo : hi) = mid;
            }
            return lo;
        }
        lo = x;
    }
    return std::nullopt;
}

} // namespace

TableauStability stability(const Tableau& t) {
    TableauStability out;
    out.real_axis_limit = limit_along(
        t, [](double x) { return std::complex<double>(-x, 0.0); }, 1e-4);
    // A method whose |R(iy)| exceeds 1 arbitrarily close to 0 (|R(iy)|² = 1 + c·y^k, c > 0) has no stable
    // interval there; its leading term is judged where it dominates round-off, at y = 0.05, as the
    // stability theory judges it (analysis/stability.hpp).
    const std::optional<std::complex<double>> r_small = stability_function(t, {0.0, 0.05});
    if (!r_small || std::norm(*r_small) - 1.0 > 2.0 * radius_tolerance) {
        out.imag_axis_limit = 0.0;
    } else {
        out.imag_axis_limit = limit_along(
            t, [](double y) { return std::complex<double>(0.0, y); }, 0.05);
    }
    // A-stable: no pole in the left half-plane (a pole is z = 1/λ for an eigenvalue λ ≠ 0 of A, on the same
    // side as λ) and bounded on the imaginary axis, where the maximum of |R| over Re z ≤ 0 lies.
    bool no_left_pole = true;
    for (std::complex<double> l : eigenvalues(t.a)) {
        no_left_pole = no_left_pole && !(l.real() < -tolerance * std::abs(l));
    }
    const bool bounded_on_axis = !out.imag_axis_limit.has_value();
    // |R(∞)|: |1 − bᵀA⁻¹·1| when A is invertible. Otherwise (an explicit first stage; an explicit method,
    // whose R is a polynomial) |R(−10⁷)|: far enough out that a rational R is within 10⁻⁶ of its limit
    // (it approaches it like 1/z), near enough that the solve loses no more than that to round-off
    // (about 10⁷·ε); so the tolerances there are 10⁻⁶.
    const Eigen::FullPivLU<Eigen::MatrixXd> a_lu(t.a);
    double r_infinity = std::numeric_limits<double>::infinity();
    double r_tolerance = tolerance;
    if (a_lu.isInvertible()) {
        r_infinity = std::abs(1.0 - t.b.dot(a_lu.solve(Eigen::VectorXd::Ones(t.stages()))));
    } else if (const std::optional<std::complex<double>> far = stability_function(t, -1e7)) {
        r_infinity = std::abs(*far);
        r_tolerance = 1e-6;
    }
    out.a_stable = no_left_pole && bounded_on_axis && r_infinity <= 1.0 + r_tolerance;
    out.l_stable = out.a_stable && r_infinity <= r_tolerance;
    return out;
}

Tableau embedded_tableau(const Tableau& t) {
    Tableau e = t;
    e.b = t.b_hat;
    e.b_hat.resize(0);
    return e;
}

TableauAnalysis analyse(const Tableau& t) {
    std::optional<EmbeddedAnalysis> embedded;
    if (t.is_pair()) {
        const Tableau e = embedded_tableau(t);
        embedded = EmbeddedAnalysis{order(e), stability(e).real_axis_limit};
    }
    return {kind(t), order(t), stage_order(t), stability(t), embedded};
}

} // namespace odesim
