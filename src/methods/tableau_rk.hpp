// A Runge–Kutta method given at run time by its Butcher tableau: a user's file or the library's. The one
// method that is not a type of its own: its name, order and coefficients are data, so it is a value the
// time loop is instantiated for once per scene (core/integrate.hpp's integrate_with).
#pragma once

#include "core/integrate.hpp"
#include "core/linear_algebra.hpp"
#include "core/method.hpp"
#include "core/tableau.hpp"

#include <Eigen/Core>

#include <array>
#include <complex>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <utility>

namespace odesim {

/// How a step's increment δ joins the state: plainly, s += δ; or, Compensated, by Kahan's compensated
/// summation, each component's low-order part lost to rounding carried into the next step's increment:
///   y = δ − c,  t = s + y,  c = (t − s) − y,  s = t,
/// so that the state's round-off no longer grows with the number of steps (the increments are small
/// against the state, and s + δ drops most of δ's digits).
template <class St, bool Compensated>
struct IncrementSum {
    template <class V>
    ODESIM_PREPARED_STEP void add(St& s, const V& dx, const V& dv) const {
        s.x += dx;
        s.v += dv;
    }
};

template <class St>
struct IncrementSum<St, true> {
    mutable St carry; ///< c, per component; zero at the start of a run
    template <class V>
    ODESIM_PREPARED_STEP void add(St& s, const V& dx, const V& dv) const {
        kahan(s.x, dx, carry.x);
        kahan(s.v, dv, carry.v);
    }
    template <class V>
    static void kahan(V& sum, const V& delta, V& c) {
        const V y = delta - c;
        const V t = sum + y;
        c = (t - sum) - y;
        sum = t;
    }
};

class TableauRk {
public:
    /// At most this many stages (tableau files allow 16).
    static constexpr int max_stages = 16;

    /// A checked tableau (the caller has verified its form and computed its order); `file`, the path of
    /// the tableau file it was read from, or empty for the library's.
    TableauRk(Tableau t, int order, const std::string& file = {})
        : data_(make_data(std::move(t), order, file)) {}

    const Tableau& tableau() const { return data_->tableau; }
    /// The name runs report: the tableau's, and for a tableau file its path too, "name (path)", so that a
    /// file's method is never taken for another of the same name.
    std::string_view name() const { return data_->label; }
    /// The path of the tableau file, or empty for a library tableau.
    const std::string& file() const { return data_->file; }
    std::string_view summary() const { return data_->tableau.summary; }
    int order() const { return data_->order; }
    int stages() const { return data_->tableau.stages(); }
    /// Whether its runs sum their increments with compensation (IncrementSum<St, true>).
    bool compensated() const { return compensated_; }
    /// The same method with compensated summation of its increments.
    TableauRk with_compensation() const {
        TableauRk m = *this;
        m.compensated_ = true;
        return m;
    }
    TableauKind kind() const { return data_->kind; }
    bool implicit() const { return data_->kind != TableauKind::explicit_; }

    /// R(z); a pole (where I − zA is singular) counts as unbounded.
    std::complex<double> stability(std::complex<double> z) const {
        const auto r = stability_function(data_->tableau, z);
        return r ? *r : std::complex<double>(std::numeric_limits<double>::infinity(), 0.0);
    }

    /// Explicit: the stages in turn, k_i = f(y + h·Σ_{j<i} a_ij·k_j), each an evaluation of the scene's
    /// acceleration (any Scene). On y = (x, v), f(y) = (v, a(x, v)). The products h·a_ij and h·b_i are
    /// formed once, when the stepper is prepared, and zero coefficients are skipped.
    template <Scene S, bool Compensated = false>
    struct ExplicitStepper {
        int n = 0;
        std::array<double, max_stages * max_stages> ha{}; ///< h·a_ij, row-major
        std::array<double, max_stages> hb{};              ///< h·b_i
        [[no_unique_address]] IncrementSum<typename S::StateType, Compensated> sum;
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            // The common stage counts with the count known to the compiler (its loops unrolled, the stages
            // kept in registers); any other through the same code with the count read at run time.
            switch (n) {
            case 2:
                return stages<2>(scene, s, 2);
            case 3:
                return stages<3>(scene, s, 3);
            case 4:
                return stages<4>(scene, s, 4);
            case 7:
                return stages<7>(scene, s, 7); // dopri5, butcher6
            default:
                return stages<max_stages>(scene, s, n);
            }
        }
        /// The stages in turn, count of them (at most N).
        template <int N>
        ODESIM_PREPARED_STEP void stages(const S& scene, typename S::StateType& s, int count) const {
            constexpr int d = S::dim;
            std::array<Vec<d>, N> kx;
            std::array<Vec<d>, N> kv;
            Vec<d> dx = Vec<d>::Zero();
            Vec<d> dv = Vec<d>::Zero();
            for (int i = 0; i < count; ++i) {
                Vec<d> xi = s.x;
                Vec<d> vi = s.v;
                for (int j = 0; j < i; ++j) {
                    const double c = ha[static_cast<std::size_t>(i * max_stages + j)];
                    if (c != 0.0) {
                        xi += c * kx[static_cast<std::size_t>(j)];
                        vi += c * kv[static_cast<std::size_t>(j)];
                    }
                }
                kx[static_cast<std::size_t>(i)] = vi;
                kv[static_cast<std::size_t>(i)] = scene.acceleration(xi, vi);
                const double c = hb[static_cast<std::size_t>(i)];
                if (c != 0.0) {
                    dx += c * kx[static_cast<std::size_t>(i)];
                    dv += c * kv[static_cast<std::size_t>(i)];
                }
            }
            sum.add(s, dx, dv);
        }
    };

    /// Implicit (diagonally or fully): on an affine scene f(y) = J·y + g, the stages solve one linear
    /// system, (I − h·A⊗J)·K = 1⊗f(y_n), whose matrix is the same at every step of size h. So it is
    /// factored once, here, and folded with the weights into one 2D × 2D matrix G = h·(bᵀ⊗I)·(I − h·A⊗J)⁻¹
    /// ·(1⊗I): each step is then y_{n+1} = y_n + G·f(y_n), one evaluation and one product.
    template <Scene S,
              bool Compensated = false> // prepared only for an AffineScene (G is its linearisation's)
    struct ImplicitStepper {
        static constexpr int d = S::dim;
        Eigen::Matrix<double, 2 * d, 2 * d> g = Eigen::Matrix<double, 2 * d, 2 * d>::Zero();
        [[no_unique_address]] IncrementSum<typename S::StateType, Compensated> sum;
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            // f = (v, a(x, v)), written through fixed-size halves: the comma initialiser assigns each part
            // through a block of run-time size, whose vectorised path (dead for d = 1) g++ -Warray-bounds
            // reports as a 16-byte read of the 8-byte velocity.
            Eigen::Matrix<double, 2 * d, 1> f;
            f.template head<d>() = s.v;
            f.template tail<d>() = scene.acceleration(s.x, s.v);
            const Eigen::Matrix<double, 2 * d, 1> dy = g * f;
            sum.add(s, Vec<d>(dy.template head<d>()), Vec<d>(dy.template tail<d>()));
        }
    };

    /// A pair's step of any size h (core/adaptive.hpp's loop): the stages as ExplicitStepper's, y advanced
    /// by the b weights, and err = h·Σ_i (b_i − b̂_i)·k_i, the difference of the two solutions. The first
    /// stage is handed in, f0 = f(y): the loop keeps it across a rejected step, and a first-same-as-last
    /// pair (fsal: explicit, its last row of A equal to b, as dopri5's) hands back f1 = f(y_new) from its
    /// last stage, whose argument is then the new state itself — so an attempt costs stages − 1
    /// evaluations. A diagonally
    /// implicit pair (a_ii ≠ 0, on an AffineScene) solves each implicit stage directly: with z the stage's
    /// explicit part y + h·Σ_{j<i} a_ij·k_j and f affine, k_i = f(z + h·a_ii·k_i) = f(z) + h·a_ii·J·k_i, and
    /// J = [[0, I], [Ax, Av]] leaves, for g = h·a_ii and f(z) = (F_x, F_v),
    ///   (I − g·Av − g²·Ax)·k_v = F_v + g·Ax·F_x,   k_x = F_x + g·k_v,
    /// one D × D inverse (lu_inverse) and one evaluation a stage, no iteration.
    template <Scene S>
    struct PairStepper {
        int n = 0;
        std::array<double, max_stages * max_stages> a{}; ///< a_ij, row-major, j < i
        std::array<double, max_stages> diag{};           ///< a_ii (all 0: explicit)
        std::array<double, max_stages> b{};
        std::array<double, max_stages> e{};   ///< b_i − b̂_i
        Mat<S::dim> ax = Mat<S::dim>::Zero(); ///< an implicit pair's scene linearisation: ∂a/∂x
        Mat<S::dim> av = Mat<S::dim>::Zero(); ///< and ∂a/∂v
        bool fsal = false;                    ///< the last stage is f at the new state
        bool implicit = false;                ///< a stage's a_ii is nonzero (a diagonally implicit pair)

        /// The stepper with its shape fixed: its stage count a Count (a Fixed<N>, or an int read at run
        /// time), whether it is first-same-as-last, and whether a stage may be implicit. What the
        /// adaptive loop steps with (with_shape): its step is only that shape's code.
        template <class Count, bool Fsal, bool Dirk>
        struct Shaped {
            const PairStepper& pair;
            static constexpr bool fsal = Fsal;
            ODESIM_PREPARED_STEP void step(const S& scene, double h, typename S::StateType& s,
                                           const typename S::StateType& f0, typename S::StateType& err,
                                           typename S::StateType& f1) const {
                if constexpr (std::is_same_v<Count, int>) {
                    pair.template stages_of<Fsal, Dirk>(scene, h, s, f0, err, f1, pair.n);
                } else {
                    pair.template stages_of<Fsal, Dirk>(scene, h, s, f0, err, f1, Count{});
                }
            }
        };

        /// f(shaped), shaped this stepper's Shaped: the library's explicit pairs' shapes with their stage
        /// counts known to the compiler, every stage and sum unrolled (stages_of's loops over constants), so
        /// that the stages stay in registers and no code of the implicit solve is in their loop; any other
        /// pair, and every diagonally implicit one, with the count read at run time. Chosen once a run,
        /// outside the loop (integrate_adaptive), so that each shape's loop holds its own step alone.
        template <class F>
        decltype(auto) with_shape(F&& f) const {
            if (!implicit) {
                if (n == 2 && !fsal) {
                    return f(Shaped<Fixed<2>, false, false>{*this}); // heun-euler
                }
                if (n == 4 && fsal) {
                    return f(Shaped<Fixed<4>, true, false>{*this}); // bogacki-shampine
                }
                if (n == 6 && !fsal) {
                    return f(Shaped<Fixed<6>, false, false>{*this}); // fehlberg45, cash-karp
                }
                if (n == 7 && fsal) {
                    return f(Shaped<Fixed<7>, true, false>{*this}); // dopri5, tsitouras5
                }
            }
            return fsal ? f(Shaped<int, true, true>{*this}) : f(Shaped<int, false, true>{*this});
        }

        /// y advanced by h, err its estimate; f0 = f(y) on entry, f1 = f(y_new) on return when fsal.
        void step(const S& scene, double h, typename S::StateType& s, const typename S::StateType& f0,
                  typename S::StateType& err, typename S::StateType& f1) const {
            with_shape([&](const auto& shaped) { shaped.step(scene, h, s, f0, err, f1); });
        }

        /// The step on its own: f0 evaluated here, f1 dropped.
        void step(const S& scene, double h, typename S::StateType& s, typename S::StateType& err) const {
            typename S::StateType f1;
            step(scene, h, s, derivative(scene, s), err, f1);
        }

        /// A stage count known to the compiler.
        template <int N>
        using Fixed = std::integral_constant<int, N>;

        /// f(i) for i = 0, 1, ..., count − 1: a loop when count is an int, unrolled when it is a Fixed<N>
        /// (each i then a Fixed, so that a loop nested in f over j < i is unrolled too).
        template <class Count, class F>
        ODESIM_PREPARED_STEP static void for_each_below(Count count, F&& f) {
            if constexpr (std::is_same_v<Count, int>) {
                for (int i = 0; i < count; ++i) {
                    f(i);
                }
            } else {
                [&]<int... I>(std::integer_sequence<int, I...>) ODESIM_INLINE_LAMBDA {
                    (f(Fixed<I>{}), ...);
                }
                (std::make_integer_sequence<int, Count::value>{});
            }
        }

        /// How many stages a count of type Count may be: max_stages for an int.
        template <class Count>
        static constexpr int capacity() {
            if constexpr (std::is_same_v<Count, int>) {
                return max_stages;
            } else {
                return Count::value;
            }
        }

        /// The stages, count of them; Dirk: a stage's diagonal coefficient may be nonzero (solved, on an
        /// affine scene).
        template <bool Fsal, bool Dirk, class Count>
        ODESIM_PREPARED_STEP void stages_of(const S& scene, double h, typename S::StateType& s,
                                            const typename S::StateType& f0, typename S::StateType& err,
                                            typename S::StateType& f1, Count count) const {
            constexpr int d = S::dim;
            constexpr int N = capacity<Count>();
            std::array<Vec<d>, N> kx;
            std::array<Vec<d>, N> kv;
            Vec<d> dx = Vec<d>::Zero();
            Vec<d> dv = Vec<d>::Zero();
            Vec<d> ex = Vec<d>::Zero();
            Vec<d> ev = Vec<d>::Zero();
            for_each_below(count, [&](auto i) ODESIM_INLINE_LAMBDA {
                const auto k = static_cast<std::size_t>(static_cast<int>(i));
                const bool last = static_cast<int>(i) == static_cast<int>(count) - 1;
                if (k == 0) {
                    kx[0] = f0.x;
                    kv[0] = f0.v;
                } else {
                    Vec<d> xi = s.x;
                    Vec<d> vi = s.v;
                    for_each_below(i, [&](auto j) ODESIM_INLINE_LAMBDA {
                        const auto m = static_cast<std::size_t>(static_cast<int>(j));
                        const double c = a[k * max_stages + m];
                        if (c != 0.0) {
                            xi += (h * c) * kx[m];
                            vi += (h * c) * kv[m];
                        }
                    });
                    kx[k] = vi;
                    kv[k] = scene.acceleration(xi, vi);
                    if (Fsal && last) {
                        // The last stage's argument is y + h·Σ_j b_j·k_j: the new state, evaluated.
                        ex += e[k] * kx[k];
                        ev += e[k] * kv[k];
                        s.x = xi;
                        s.v = vi;
                        f1.x = kx[k];
                        f1.v = kv[k];
                        return;
                    }
                }
                if constexpr (Dirk && AffineScene<S>) {
                    if (diag[k] != 0.0) [[unlikely]] {
                        const double g = h * diag[k];
                        const Mat<d> m = Mat<d>::Identity() - g * av - (g * g) * ax;
                        kv[k] = lu_inverse<d>(m) * Vec<d>(kv[k] + g * (ax * kx[k]));
                        kx[k] += g * kv[k];
                    }
                }
                if (!Fsal && b[k] != 0.0) {
                    dx += b[k] * kx[k];
                    dv += b[k] * kv[k];
                }
                if (e[k] != 0.0) {
                    ex += e[k] * kx[k];
                    ev += e[k] * kv[k];
                }
            });
            if constexpr (!Fsal) {
                s.x += h * dx;
                s.v += h * dv;
            }
            err.x = h * ex;
            err.v = h * ev;
        }
    };

    /// The stepper of an explicit pair (a tableau with b̂ that is explicit).
    template <Scene S>
    PairStepper<S> pair_stepper() const {
        const Tableau& t = data_->tableau;
        if (!t.is_pair() || implicit()) {
            throw std::logic_error("adaptive steps need an explicit pair");
        }
        PairStepper<S> st;
        st.n = t.stages();
        for (int i = 0; i < t.stages(); ++i) {
            for (int j = 0; j < i; ++j) {
                st.a[static_cast<std::size_t>(i * max_stages + j)] = t.a(i, j);
            }
            st.b[static_cast<std::size_t>(i)] = t.b(i);
            st.e[static_cast<std::size_t>(i)] = t.b(i) - t.b_hat(i);
        }
        st.fsal = first_same_as_last(t);
        return st;
    }

    /// Whether an explicit tableau's last stage is evaluated at the new state: its row of A is b, and its
    /// own weight 0 (dopri5, tsitouras5, bogacki-shampine). Then the next step's first stage is this one.
    static bool first_same_as_last(const Tableau& t) {
        const int last = t.stages() - 1;
        bool same = last > 0 && t.b(last) == 0.0;
        for (int j = 0; j < last; ++j) {
            same = same && t.a(last, j) == t.b(j);
        }
        return same;
    }

    /// Whether the pair can step adaptive: explicit, or diagonally implicit (A lower triangular, solved a
    /// stage at a time on an affine scene).
    bool adaptive() const { return data_->tableau.is_pair() && data_->kind != TableauKind::implicit; }

    /// The stepper of an explicit or diagonally implicit pair on this scene (the latter's needs its
    /// linearisation: an AffineScene).
    template <Scene S>
    PairStepper<S> pair_stepper(const S& scene) const {
        if (!implicit()) {
            return pair_stepper<S>();
        }
        const Tableau& t = data_->tableau;
        if (!adaptive()) {
            throw std::logic_error("adaptive steps need an explicit or diagonally implicit pair");
        }
        PairStepper<S> st;
        if constexpr (AffineScene<S>) {
            st.n = t.stages();
            for (int i = 0; i < t.stages(); ++i) {
                for (int j = 0; j < i; ++j) {
                    st.a[static_cast<std::size_t>(i * max_stages + j)] = t.a(i, j);
                }
                st.diag[static_cast<std::size_t>(i)] = t.a(i, i);
                st.implicit = st.implicit || t.a(i, i) != 0.0;
                st.b[static_cast<std::size_t>(i)] = t.b(i);
                st.e[static_cast<std::size_t>(i)] = t.b(i) - t.b_hat(i);
            }
            const auto lin = scene.linearisation();
            st.ax = lin.dadx;
            st.av = lin.dadv;
        } else {
            throw std::logic_error("an implicit pair needs an affine scene");
        }
        return st;
    }

    /// One stepper for either kind: the loop is compiled once per scene, for every tableau.
    template <Scene S, bool Compensated = false>
    struct Stepper {
        bool explicit_;
        ExplicitStepper<S, Compensated> ex;
        ImplicitStepper<S, Compensated> im;
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            if constexpr (AffineScene<S>) {
                if (!explicit_) {
                    im.step(scene, s);
                    return;
                }
            }
            ex.step(scene, s);
        }
    };

    /// The stepper for steps of h on this scene (an implicit tableau needs an AffineScene); Compensated,
    /// its increments summed by IncrementSum's Kahan summation (each stepper carries its own compensation:
    /// a run's shortened last step starts without the carry, at most an ulp of its state).
    template <bool Compensated = false, Scene S>
    Stepper<S, Compensated> prepare(const S& scene, double h) const {
        Stepper<S, Compensated> st{!implicit(), {}, {}};
        const Tableau& t = data_->tableau;
        st.ex.n = t.stages();
        for (int i = 0; i < t.stages(); ++i) {
            for (int j = 0; j < i; ++j) {
                st.ex.ha[static_cast<std::size_t>(i * max_stages + j)] = h * t.a(i, j);
            }
            st.ex.hb[static_cast<std::size_t>(i)] = h * t.b(i);
        }
        if (implicit()) {
            if constexpr (AffineScene<S>) {
                st.im.g = folded_solve(scene.linearisation(), h);
            } else {
                throw std::logic_error("an implicit tableau needs an affine scene");
            }
        }
        return st;
    }

private:
    struct Data {
        Tableau tableau;
        int order;
        TableauKind kind;
        std::string file;
        std::string label;
    };
    std::shared_ptr<const Data> data_;
    bool compensated_ = false;

    static std::shared_ptr<const Data> make_data(Tableau t, int order, const std::string& file) {
        if (t.stages() < 1 || t.stages() > max_stages) {
            throw std::invalid_argument("a tableau of 1 to 16 stages");
        }
        const TableauKind k = odesim::kind(t);
        std::string label = file.empty() ? t.name : t.name + " (" + file + ")";
        return std::make_shared<const Data>(Data{std::move(t), order, k, file, std::move(label)});
    }

    /// G = h·(bᵀ⊗I)·(I − h·A⊗J)⁻¹·(1⊗I), J = [[0, I], [∂a/∂x, ∂a/∂v]].
    template <int D>
    Eigen::Matrix<double, 2 * D, 2 * D> folded_solve(const Linearisation<D>& lin, double h) const {
        constexpr int n = 2 * D;
        const Tableau& t = data_->tableau;
        const int s = t.stages();
        Eigen::Matrix<double, n, n> j = Eigen::Matrix<double, n, n>::Zero();
        j.template topRightCorner<D, D>().setIdentity();
        j.template bottomLeftCorner<D, D>() = lin.dadx;
        j.template bottomRightCorner<D, D>() = lin.dadv;
        Eigen::MatrixXd m = Eigen::MatrixXd::Identity(s * n, s * n);
        Eigen::MatrixXd ones(s * n, n);
        for (int p = 0; p < s; ++p) {
            for (int q = 0; q < s; ++q) {
                m.block(p * n, q * n, n, n) -= (h * t.a(p, q)) * j;
            }
            ones.block(p * n, 0, n, n).setIdentity();
        }
        const Eigen::MatrixXd w = lu_solve(m, ones);
        Eigen::Matrix<double, n, n> g = Eigen::Matrix<double, n, n>::Zero();
        for (int p = 0; p < s; ++p) {
            g += (h * t.b(p)) * w.block(p * n, 0, n, n);
        }
        return g;
    }
};

/// The time loop for a tableau method: the same loop as every method's, with its stepper prepared from
/// the tableau's data (its increments summed with compensation when the method says so).
template <Scene S, class Event, class Observer>
Outcome integrate(const TableauRk& method, const S& scene, double dt_s, const Horizon& horizon,
                  const Event& event, Observer& observer) {
    if (method.compensated()) {
        return integrate_with(
            scene, [&](double h) { return method.template prepare<true>(scene, h); }, method.stages(), dt_s,
            horizon, event, observer);
    }
    return integrate_with(
        scene, [&](double h) { return method.prepare(scene, h); }, method.stages(), dt_s, horizon, event,
        observer);
}

} // namespace odesim
