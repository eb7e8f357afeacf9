// The predicted run's step map from a tableau, R(h·Ĵ), and the exact flow's, e^(h·Ĵ), compiled once.
#include "analysis/prediction.hpp"

#include <Eigen/LU>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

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

namespace {
/// A step's map, remembered by its arguments: a sweep's runs share a few steps and scenes' rates, and the
/// maps cost microseconds (a long-double series, an LU of size 3s) where a run of a few hundred steps costs
/// a few. Per thread; a small table replaced round-robin, looked up by exact equality.
template <class Key>
class StepMemo {
public:
    template <class Compute>
    std::optional<AffineStep> get(const Key& key, const Compute& compute) {
        for (const Entry& e : entries_) {
            if (e.key == key) {
                return e.step;
            }
        }
        Entry& e = entries_.size() < capacity ? entries_.emplace_back() : entries_[next_++ % capacity];
        e.key = key;
        e.step = compute();
        return e.step;
    }

private:
    static constexpr std::size_t capacity = 64;
    struct Entry {
        Key key;
        std::optional<AffineStep> step;
    };
    std::vector<Entry> entries_;
    std::size_t next_ = 0;
};

/// A tableau's step: its coefficients (compared by value, sizes first) and the step's arguments.
struct TableauKey {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    std::array<double, 3> args{};

    bool operator==(const TableauKey& o) const {
        return args == o.args && a.rows() == o.a.rows() && a.cols() == o.a.cols() && b.size() == o.b.size() &&
               a == o.a && b == o.b;
    }
};

AffineStep compute_exact_step(double h, double omega2, double gamma) {
    using M3 = Eigen::Matrix<long double, 3, 3>;
    // Balanced first: Z = h·Ĵ in the units (x, h·v, h²·1) is D·Z·D⁻¹ = [[0, 1, 0], [−(ωh)², −γh, 1], [0, 0,
    // 0]] with D = diag(1, h, h²), whose norm is that of its modes (a stiff spring's h·Ĵ has ω²·h ≫ 1 in
    // metres and seconds, and the squarings would multiply its round-off by 2^s); e^Z = D⁻¹·e^(D·Z·D⁻¹)·D.
    const long double hl = h;
    const Eigen::Matrix<long double, 3, 1> d(1.0L, hl, hl * hl);
    M3 z = hl * augmented_generator(omega2, gamma).cast<long double>();
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            z(i, j) = z(i, j) * d(i) / d(j);
        }
    }
    // Y = Z/2^s with ‖Y‖₁ ≤ 1/8: the series' terms fall by at least 8·k at the k-th, below long double's
    // ulp of the sum within 13 terms; then e^(2Y) − I = (e^Y − I)² + 2·(e^Y − I), s times.
    const long double norm = z.cwiseAbs().colwise().sum().maxCoeff();
    int squarings = 0;
    long double scale = 1.0L;
    while (norm * scale > 0.125L) {
        scale *= 0.5L;
        ++squarings;
    }
    const M3 y = z * scale;
    M3 term = y;
    M3 e = y; // e^Y − I
    for (int k = 2; k <= 20; ++k) {
        term = (term * y) / static_cast<long double>(k);
        e += term;
    }
    for (int i = 0; i < squarings; ++i) {
        e = e * e + 2.0L * e;
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            e(i, j) = e(i, j) * d(j) / d(i);
        }
    }
    return affine_part(e.cast<double>());
}

std::optional<AffineStep> compute_tableau_step(const Tableau& t, double h, double omega2, double gamma) {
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

} // namespace

AffineStep exact_step(double h, double omega2, double gamma) {
    thread_local StepMemo<std::array<double, 3>> memo;
    return *memo.get({h, omega2, gamma}, [&] { return compute_exact_step(h, omega2, gamma); });
}

std::optional<AffineStep> tableau_step(const Tableau& t, double h, double omega2, double gamma) {
    thread_local StepMemo<TableauKey> memo;
    return memo.get(TableauKey{t.a, t.b, {h, omega2, gamma}},
                    [&] { return compute_tableau_step(t, h, omega2, gamma); });
}

} // namespace odesim
