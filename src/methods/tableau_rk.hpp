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
#include <utility>

namespace odesim {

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
    template <Scene S>
    struct ExplicitStepper {
        int n = 0;
        std::array<double, max_stages * max_stages> ha{}; ///< h·a_ij, row-major
        std::array<double, max_stages> hb{};              ///< h·b_i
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
            s.x += dx;
            s.v += dv;
        }
    };

    /// Implicit (diagonally or fully): on an affine scene f(y) = J·y + g, the stages solve one linear
    /// system, (I − h·A⊗J)·K = 1⊗f(y_n), whose matrix is the same at every step of size h. So it is
    /// factored once, here, and folded with the weights into one 2D × 2D matrix G = h·(bᵀ⊗I)·(I − h·A⊗J)⁻¹
    /// ·(1⊗I): each step is then y_{n+1} = y_n + G·f(y_n), one evaluation and one product.
    template <Scene S> // prepared only for an AffineScene (prepare() computes G from the linearisation)
    struct ImplicitStepper {
        static constexpr int d = S::dim;
        Eigen::Matrix<double, 2 * d, 2 * d> g = Eigen::Matrix<double, 2 * d, 2 * d>::Zero();
        ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
            // f = (v, a(x, v)), written through fixed-size halves: the comma initialiser assigns each part
            // through a block of run-time size, whose vectorised path (dead for d = 1) g++ -Warray-bounds
            // reports as a 16-byte read of the 8-byte velocity.
            Eigen::Matrix<double, 2 * d, 1> f;
            f.template head<d>() = s.v;
            f.template tail<d>() = scene.acceleration(s.x, s.v);
            const Eigen::Matrix<double, 2 * d, 1> dy = g * f;
            s.x += dy.template head<d>();
            s.v += dy.template tail<d>();
        }
    };

    /// An explicit pair's step of any size h (core/adaptive.hpp's loop): the stages as ExplicitStepper's,
    /// y advanced by the b weights, and err = h·Σ_i (b_i − b̂_i)·k_i, the difference of the two solutions.
    template <Scene S>
    struct PairStepper {
        int n = 0;
        std::array<double, max_stages * max_stages> a{}; ///< a_ij, row-major
        std::array<double, max_stages> b{};
        std::array<double, max_stages> e{}; ///< b_i − b̂_i

        ODESIM_PREPARED_STEP void step(const S& scene, double h, typename S::StateType& s,
                                       typename S::StateType& err) const {
            constexpr int d = S::dim;
            std::array<Vec<d>, max_stages> kx;
            std::array<Vec<d>, max_stages> kv;
            Vec<d> dx = Vec<d>::Zero();
            Vec<d> dv = Vec<d>::Zero();
            Vec<d> ex = Vec<d>::Zero();
            Vec<d> ev = Vec<d>::Zero();
            for (int i = 0; i < n; ++i) {
                Vec<d> xi = s.x;
                Vec<d> vi = s.v;
                for (int j = 0; j < i; ++j) {
                    const double c = a[static_cast<std::size_t>(i * max_stages + j)];
                    if (c != 0.0) {
                        xi += (h * c) * kx[static_cast<std::size_t>(j)];
                        vi += (h * c) * kv[static_cast<std::size_t>(j)];
                    }
                }
                kx[static_cast<std::size_t>(i)] = vi;
                kv[static_cast<std::size_t>(i)] = scene.acceleration(xi, vi);
                const auto k = static_cast<std::size_t>(i);
                dx += (h * b[k]) * kx[k];
                dv += (h * b[k]) * kv[k];
                ex += (h * e[k]) * kx[k];
                ev += (h * e[k]) * kv[k];
            }
            s.x += dx;
            s.v += dv;
            err.x = ex;
            err.v = ev;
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
        return st;
    }

    /// One stepper for either kind: the loop is compiled once per scene, for every tableau.
    template <Scene S>
    struct Stepper {
        bool explicit_;
        ExplicitStepper<S> ex;
        ImplicitStepper<S> im;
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

    /// The stepper for steps of h on this scene (an implicit tableau needs an AffineScene).
    template <Scene S>
    Stepper<S> prepare(const S& scene, double h) const {
        Stepper<S> st{!implicit(), {}, {}};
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
/// the tableau's data.
template <Scene S, class Event, class Observer>
Outcome integrate(const TableauRk& method, const S& scene, double dt_s, const Horizon& horizon,
                  const Event& event, Observer& observer) {
    return integrate_with(
        scene, [&](double h) { return method.prepare(scene, h); }, method.stages(), dt_s, horizon, event,
        observer);
}

} // namespace odesim
