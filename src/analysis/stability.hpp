// Linear stability: the largest stable step from theory (the method's stability function on the scene's
// eigenvalues) and from measurement (the largest step whose simulated run stays bounded).
#pragma once

#include "analysis/affine_step.hpp"
#include "analysis/comparison.hpp"
#include "core/integrate.hpp"
#include "core/method.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <vector>

namespace odesim {

enum class StabilityKind { finite, unconditional, none };

constexpr const char* to_string(StabilityKind k) {
    return k == StabilityKind::finite          ? "finite"
           : k == StabilityKind::unconditional ? "unconditional"
                                               : "none";
}

/// The eigenvalues of a square matrix (compiled once, in stability.cpp: Eigen's solver is heavy).
std::vector<std::complex<double>> eigenvalues(const Eigen::MatrixXd& m);

/// The eigenvalues of a 2×2 matrix, from its trace and determinant.
std::array<std::complex<double>, 2> eigenvalues2(const Eigen::Matrix2d& m);

/// The largest |eigenvalue| of a 2×2 matrix, from its trace and determinant: when the eigenvalues are a
/// complex pair, √det, to round-off of the determinant (a symplectic method's is 1 to an ulp or two).
double spectral_radius(const Eigen::Matrix2d& m);

/// How far above 1 a multiplier |R(h·λ)| may be computed and still count as 1, on a mode λ whose |R| can be
/// exactly 1 over an interval of steps (λ = ±iω, on the imaginary axis: a symplectic or A-stable method): a
/// few ulps, as every test of |R| ≤ 1 in odesim allows. On any other mode |R| = 1 only at isolated steps,
/// where no tolerance applies: the limit found is the root of |R| = 1 itself, to an ulp or two.
inline constexpr double radius_tolerance = 8.0 * std::numeric_limits<double>::epsilon();

/// The two roots of λ² + γ·λ + ω² = 0, the modes of x'' = −ω²·x − γ·x' on one axis: a complex pair, or
/// the larger root in magnitude by the formula and the other as their product over it, so that a small root
/// (ω² ≪ γ²) keeps its digits; the cannon's (ω² = 0) are exactly 0 and −γ.
std::array<std::complex<double>, 2> axis_modes(double omega2, double gamma);

/// Eigenvalues λ (1/s) of the scene's first-order system y' = J·y + c, y = (x, v), J = [[0, I], [Ax, Av]].
/// An isotropic system's (both scenes') are its axis' two modes, each D times, from their closed form; any
/// other's from Eigen's solver.
template <int D>
std::vector<std::complex<double>> eigenvalues(const Linearisation<D>& lin) {
    if (const std::optional<Eigen::Vector2d> rates = isotropic_rates(lin)) {
        const std::array<std::complex<double>, 2> modes = axis_modes((*rates)(0), (*rates)(1));
        std::vector<std::complex<double>> all;
        all.reserve(2 * D);
        for (int i = 0; i < D; ++i) {
            all.insert(all.end(), modes.begin(), modes.end());
        }
        return all;
    }
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(2 * D, 2 * D);
    j.topRightCorner(D, D) = Mat<D>::Identity();
    j.bottomLeftCorner(D, D) = lin.dadx;
    j.bottomRightCorner(D, D) = lin.dadv;
    return eigenvalues(j);
}

/// The characteristic time of a scene (s): 1/max|λ|, or `fallback_s` when every λ is 0.
template <int D>
double characteristic_time_s(const Linearisation<D>& lin, double fallback_s) {
    double largest = 0.0;
    for (std::complex<double> l : eigenvalues(lin)) {
        largest = std::max(largest, std::abs(l));
    }
    return largest > 0.0 ? 1.0 / largest : fallback_s;
}

/// Spectral radius of method M's step map on the scene's homogeneous linear part at step h:
/// max |R(h·λ)| for Runge–Kutta methods; for the partitioned methods the radius of their amplification
/// matrix on x'' = -ω²·x - γ·x' (both scenes are isotropic: Ax = -ω²·I, Av = -γ·I).
/// max |R(h·λ)| over the eigenvalues λ, R(z) given by `stability`.
template <class R>
double max_abs_r(const std::vector<std::complex<double>>& lambdas, double h, const R& stability) {
    double r = 0.0;
    for (std::complex<double> l : lambdas) {
        r = std::max(r, std::abs(stability(h * l)));
    }
    return r;
}

template <Method M, int D>
double amplification_radius(const Linearisation<D>& lin, double h) {
    if constexpr (HasStabilityFunction<M>) {
        return max_abs_r(eigenvalues(lin), h, [](std::complex<double> z) { return M::stability(z); });
    } else {
        const double omega2 = -lin.dadx(0, 0);
        const double gamma = -lin.dadv(0, 0);
        return spectral_radius(M::stability_matrix(h, omega2, gamma));
    }
}

struct StabilityTheory {
    StabilityKind kind = StabilityKind::finite;
    double dt_max_s = 0.0; ///< when finite
};

/// The largest dt with excess(dt) ≤ 0, excess being how far the step's multipliers exceed what is stable
/// (stability_excess): from 10⁻⁶·τ up by factors of 1.1, then by bisection until the bounds are adjacent
/// doubles; `none` when even 10⁻⁶·τ is unstable; `unconditional` when no step up to 10⁸·τ is. (Compiled
/// once, in stability.cpp.)
StabilityTheory largest_stable_step(const std::function<double(double)>& excess, double tau_s);

/// max over the nonzero eigenvalues λ of |R(h·λ)| − 1 − (radius_tolerance on an imaginary λ, else 0): ≤ 0
/// when the step is stable. λ = 0 is left out: R(0) = 1 for every consistent method, whatever its round-off.
template <class R>
double stability_excess(const std::vector<std::complex<double>>& lambdas, double h, const R& stability) {
    double e = -1.0;
    for (std::complex<double> l : lambdas) {
        if (l == 0.0) {
            continue;
        }
        const bool real = std::abs(l.imag()) <= 1e-12 * std::abs(l);
        const bool imaginary = std::abs(l.real()) <= 1e-12 * std::abs(l);
        const std::complex<double> z = real        ? std::complex<double>(h * l.real(), 0.0)
                                       : imaginary ? std::complex<double>(0.0, h * l.imag())
                                                   : h * l;
        e = std::max(e, std::abs(stability(z)) - 1.0 - (imaginary ? radius_tolerance : 0.0));
    }
    return e;
}

/// The largest dt with max |R(dt·λ)| ≤ 1 over the scene's eigenvalues λ, R(z) given by `stability`, as
/// largest_stable_step finds it. `none` when a nonzero eigenvalue on the imaginary axis grows at every
/// small step (|R(iy)|² - 1 > 0 as y → 0, judged where its leading term dominates round-off, y = 0.05).
/// τ is the characteristic time.
template <int D, class R>
StabilityTheory theory_limit_of(const Linearisation<D>& lin, double tau_s, const R& stability) {
    const std::vector<std::complex<double>> lambdas = eigenvalues(lin);
    for (std::complex<double> l : lambdas) {
        if (std::abs(l) > 0.0 && std::abs(l.real()) <= 1e-12 * std::abs(l)) {
            const double g = std::norm(stability(std::complex<double>(0.0, 0.05))) - 1.0;
            if (g > 2.0 * radius_tolerance) {
                return {StabilityKind::none, 0.0};
            }
        }
    }
    return largest_stable_step([&](double h) { return stability_excess(lambdas, h, stability); }, tau_s);
}

/// stability_excess of a partitioned method's 2×2 step matrix m: its eigenvalues' |μ| − 1, less
/// radius_tolerance when the scene's modes are imaginary (undamped: the radius may be 1 over an interval of
/// steps), with none otherwise (|μ| = 1 at isolated steps only); with a zero mode (ω² = 0: the cannon's
/// position, whose multiplier is exactly 1 for every consistent method) the eigenvalue nearest 1 is left out.
double partitioned_excess(const Eigen::Matrix2d& m, bool zero_mode, bool imaginary_modes);

/// theory_limit_of with the method's own R(z); a partitioned method's from its amplification matrix
/// (partitioned_excess).
template <Method M, int D>
StabilityTheory theory_limit(const Linearisation<D>& lin, double tau_s) {
    if constexpr (HasStabilityFunction<M>) {
        return theory_limit_of(lin, tau_s, [](std::complex<double> z) { return M::stability(z); });
    } else {
        const double omega2 = -lin.dadx(0, 0);
        const double gamma = -lin.dadv(0, 0);
        const bool imaginary_modes = gamma == 0.0 && omega2 > 0.0;
        return largest_stable_step(
            [&](double h) {
                return partitioned_excess(M::stability_matrix(h, omega2, gamma), omega2 == 0.0,
                                          imaginary_modes);
            },
            tau_s);
    }
}

/// Is a run bounded: the largest error against the closed form stays within `factor` times the largest
/// |p(t_n)| of the exact solution over the run (at least 1 m).
template <Scene S>
struct BoundedRun {
    const S& scene;
    double factor;
    double max_error_m = 0.0;
    double max_exact_m = 0.0;
    /// Out of line: the closed form is most of a step's code, and one copy serves every method's loop.
    [[gnu::noinline]] void operator()(std::int64_t /*n*/, double t_s, const typename S::StateType& s) {
        const typename S::StateType e = scene.exact(t_s);
        max_error_m = std::max(max_error_m, (s.x - e.x).norm());
        max_exact_m = std::max(max_exact_m, e.x.norm());
    }
    void finish(std::int64_t, double, const typename S::StateType&) {}
    bool bounded() const { return max_error_m <= factor * std::max(max_exact_m, 1.0); }
};

/// How a measurement judges a run.
struct StabilityCriterion {
    std::int64_t horizon_steps = 20000; ///< every run takes this many steps (past the ground for a flight)
    double error_factor = 100.0;        ///< bounded: error ≤ factor·max|p(t_n)|
};

struct StabilityMeasurement {
    double dt_max_s = 0.0;
    bool capped = false; ///< bounded at every step tried, up to dt_max_s
};

/// The largest dt for which bounded(dt) holds: steps double from 10⁻³·τ until a run is not bounded (or
/// 10⁴·τ is reached: capped), then bisection to 0.1 %; the result is the largest bounded step found, so
/// it lies at most 0.1 % below the boundary. (Compiled once, in stability.cpp.)
StabilityMeasurement largest_bounded_step(const std::function<bool(double)>& bounded, double tau_s);

/// The largest dt whose run of `horizon_steps` steps stays bounded, as largest_bounded_step finds it;
/// run(h, horizon, observer) is the method's loop.
template <AffineScene S, class Run>
StabilityMeasurement measured_limit_with(const S& scene, double tau_s, const StabilityCriterion& c,
                                         const Run& run) {
    return largest_bounded_step(
        [&](double h) {
            Horizon horizon;
            horizon.t_end_s = static_cast<double>(c.horizon_steps) * h;
            horizon.max_steps = c.horizon_steps;
            BoundedRun<S> check{scene, c.error_factor};
            const Outcome out = run(h, horizon, check);
            return out.status != Status::diverged && check.bounded();
        },
        tau_s);
}

/// measured_limit_with method M's loop.
template <Method M, AffineScene S>
StabilityMeasurement measured_limit(const S& scene, double tau_s, const StabilityCriterion& c) {
    return measured_limit_with(scene, tau_s, c, [&](double h, const Horizon& horizon, BoundedRun<S>& check) {
        return integrate<M>(scene, h, horizon, NoEvent{}, check);
    });
}

} // namespace odesim
