// Comparison with the closed form: an observer that measures each state's error as the run goes.
#pragma once

#include "analysis/exact_path.hpp"
#include "core/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace odesim {

namespace detail {
/// A comparison's statistics: the last state's error and what it adds, kept apart until the next state
/// (Comparison::finish may measure it again), and the sums and extremes of the states before it.
template <Scene S>
struct ComparisonStats {
    using St = typename S::StateType;
    St exact{}; ///< the closed form at the last state
    St final{}; ///< the last state
    std::int64_t last_n = 0;
    // the last state's
    double error_m = 0.0;
    double exact_norm_m = 0.0;
    double energy_error_j = 0.0;
    double relative = 0.0;
    bool counted = false;
    bool counted_relative = false;
    // the states' before it
    std::int64_t count = 0;
    std::int64_t count_relative = 0;
    double sum_error_m = 0.0;
    double sum_error2_m2 = 0.0;
    double max_error_m = 0.0;
    double sum_relative = 0.0;
    double max_exact_norm_m = 0.0;
    double max_energy_error_j = 0.0;
    Vec<S::dim> max_x_m = Vec<S::dim>::Zero();

    /// State n, s, against the closed form p there.
    [[gnu::always_inline]] void measure(std::int64_t n, const St& p, const St& s, const S& scene) {
        exact = p;
        final = s;
        record(n, p, s, scene);
    }

    /// The same but for the two states themselves, which a stretch keeps elsewhere (Comparison::Stretch).
    [[gnu::always_inline]] void record(std::int64_t n, const St& p, const St& s, const S& scene) {
        last_n = n;
        // Both norms' square roots in one instruction (each is correctly rounded either way).
        const Eigen::Array2d norms = Eigen::Array2d((s.x - p.x).squaredNorm(), p.x.squaredNorm()).sqrt();
        error_m = norms[0];
        exact_norm_m = norms[1];
        max_x_m = n == 0 ? s.x : max_x_m.cwiseMax(s.x);
        if constexpr (requires { scene.energy_j(s); }) {
            energy_error_j = std::abs(scene.energy_j(s) - scene.energy_j(p));
        }
        counted = n != 0;
        counted_relative = counted && exact_norm_m > 0.0;
        relative = counted_relative ? error_m / exact_norm_m : 0.0;
    }

    /// The last state joins the statistics of those before it. Without branches: a state not counted adds
    /// +0 to sums and maxima of non-negative terms, which leaves them as they are, bit for bit.
    [[gnu::always_inline]] void fold() {
        max_exact_norm_m = std::max(max_exact_norm_m, exact_norm_m);
        max_energy_error_j = std::max(max_energy_error_j, energy_error_j);
        const double e = counted ? error_m : 0.0;
        count += counted ? 1 : 0;
        sum_error_m += e;
        sum_error2_m2 += e * e;
        max_error_m = std::max(max_error_m, e);
        sum_relative += relative; // 0 unless counted_relative
        count_relative += counted_relative ? 1 : 0;
    }
};
} // namespace detail

/// Error statistics of a trajectory against the scene's exact solution p(t), over the states n ≥ 1:
/// e_n = |x_n - p(t_n)| (Euclidean, metres). The initial state is exact by construction.
template <Scene S>
class Comparison {
public:
    using St = typename S::StateType;

    /// The closed form evaluated at every state.
    explicit Comparison(const S& scene) : scene_(scene), path_(scene) {}

    /// Follows a run of fixed steps dt_s: the closed form is then advanced along the run by its exact flow
    /// (ExactPath), within 10⁻¹⁴ of the state, and is the closed form itself at the last state.
    void follow_steps(double dt_s) { path_ = ExactPath<S>(scene_, dt_s); }

    /// Inlined into the time loops (cli/measure_loops.hpp's Observed).
    [[gnu::always_inline]] void operator()(std::int64_t n, double t_s, const St& s) {
        stats_.fold();
        stats_.measure(n, path_.at(n, t_s), s, scene_);
    }

    /// A stretch of the states on a fixed-step run's grid, measured in the registers of the loop that holds
    /// it (a value whose address nothing takes, where the comparison's own members would be stored and
    /// reloaded at every state around the loop's rare calls out of line): states n, n+1, ... below `end`,
    /// each t_n = t0 + n·dt, the path's next anchor. resume() takes the comparison on from its last state.
    struct Stretch {
        typename ExactPath<S>::Run path;
        detail::ComparisonStats<S> stats;
        const S* scene;
        std::int64_t end() const { return path.end; }
        /// State `n`, the next on the grid.
        [[gnu::always_inline]] void operator()(std::int64_t n, const St& s) {
            stats.fold();
            stats.record(n, path.advance(), s, *scene);
        }
    };
    Stretch stretch_from(std::int64_t n) const { return {path_.run_from(n), stats_, &scene_}; }
    /// `last`, the last state the stretch took, if any.
    void resume(const Stretch& stretch, const St& last) {
        path_.resume(stretch.path);
        const St exact = stats_.exact;
        const St final = stats_.final;
        stats_ = stretch.stats;
        const bool took = stretch.path.next != stretch.path.first;
        stats_.exact = took ? stretch.path.axes.state() : exact;
        stats_.final = took ? last : final;
    }

    /// The last state, measured against the closed form itself if the path had advanced to it.
    template <class T>
    void finish(std::int64_t /*n*/, double t_s, const T& s) {
        if (!path_.closed_form()) {
            stats_.measure(stats_.last_n, scene_.exact(t_s), s, scene_);
        }
    }

    /// Of the state seen last: its closed-form counterpart and its error.
    const St& exact() const { return stats_.exact; }
    double error_m() const { return stats_.error_m; }

    /// Number of states compared (n ≥ 1).
    std::int64_t count() const { return stats_.count + (stats_.counted ? 1 : 0); }
    double max_error_m() const { return std::max(stats_.max_error_m, stats_.error_m); }
    double mean_error_m() const { return count() ? sum_error_m() / static_cast<double>(count()) : 0.0; }
    double rms_error_m() const {
        const double sum2 = stats_.sum_error2_m2 + (stats_.counted ? stats_.error_m * stats_.error_m : 0.0);
        return count() ? std::sqrt(sum2 / static_cast<double>(count())) : 0.0;
    }
    /// Mean of e_n/|p(t_n)| over the states where p(t_n) ≠ 0 (a fraction, not a percentage).
    double mean_relative_error() const {
        const std::int64_t count = stats_.count_relative + (stats_.counted_relative ? 1 : 0);
        return count ? (stats_.sum_relative + stats_.relative) / static_cast<double>(count) : 0.0;
    }
    /// Largest |p(t_n)| over all states, n = 0 included.
    double max_exact_norm_m() const { return std::max(stats_.max_exact_norm_m, stats_.exact_norm_m); }
    /// Componentwise largest position over all states (the cannon's apex is its y).
    const Vec<S::dim>& max_position_m() const { return stats_.max_x_m; }
    /// Largest |E(x_n) - E(p(t_n))| for scenes with an energy (J).
    double max_energy_error_j() const { return std::max(stats_.max_energy_error_j, stats_.energy_error_j); }
    /// The last state seen.
    const St& final_state() const { return stats_.final; }

private:
    double sum_error_m() const { return stats_.sum_error_m + (stats_.counted ? stats_.error_m : 0.0); }

    const S& scene_;
    ExactPath<S> path_;
    detail::ComparisonStats<S> stats_;
};

} // namespace odesim
