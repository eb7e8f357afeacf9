// Comparison with the closed form: an observer that measures each state's error as the run goes.
#pragma once

#include "analysis/exact_path.hpp"
#include "core/scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace odesim {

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

    /// Inlined into the time loops (cli/scenes/measure_loops.hpp's Observed).
    [[gnu::always_inline]] void operator()(std::int64_t n, double t_s, const St& s) {
        fold();
        last_n_ = n;
        exact_ = path_.at(n, t_s);
        measure(n, s);
    }

    /// The last state, measured against the closed form itself if the path had advanced to it.
    template <class T>
    void finish(std::int64_t /*n*/, double t_s, const T& s) {
        if (!path_.closed_form()) {
            exact_ = scene_.exact(t_s);
            measure(last_n_, s);
        }
    }

    /// Of the state seen last: its closed-form counterpart and its error.
    const St& exact() const { return exact_; }
    double error_m() const { return error_m_; }

    /// Number of states compared (n ≥ 1).
    std::int64_t count() const { return count_ + (counted_ ? 1 : 0); }
    double max_error_m() const { return std::max(max_error_m_, error_m_); }
    double mean_error_m() const { return count() ? sum_error_m() / static_cast<double>(count()) : 0.0; }
    double rms_error_m() const {
        const double sum2 = sum_error2_m2_ + (counted_ ? error_m_ * error_m_ : 0.0);
        return count() ? std::sqrt(sum2 / static_cast<double>(count())) : 0.0;
    }
    /// Mean of e_n/|p(t_n)| over the states where p(t_n) ≠ 0 (a fraction, not a percentage).
    double mean_relative_error() const {
        const std::int64_t count = count_relative_ + (counted_relative_ ? 1 : 0);
        return count ? (sum_relative_ + relative_) / static_cast<double>(count) : 0.0;
    }
    /// Largest |p(t_n)| over all states, n = 0 included.
    double max_exact_norm_m() const { return std::max(max_exact_norm_m_, exact_norm_m_); }
    /// Componentwise largest position over all states (the cannon's apex is its y).
    const Vec<S::dim>& max_position_m() const { return max_x_m_; }
    /// Largest |E(x_n) - E(p(t_n))| for scenes with an energy (J).
    double max_energy_error_j() const { return std::max(max_energy_error_j_, energy_error_j_); }
    /// The last state seen.
    const St& final_state() const { return final_; }

private:
    /// The last state's error and what it adds to the statistics, kept apart until the next state (finish()
    /// may measure it again). Inlined with the rest: g++ (12) kept it out of line.
    [[gnu::always_inline]] void measure(std::int64_t n, const St& s) {
        // Both norms' square roots in one instruction (each is correctly rounded either way).
        const Eigen::Array2d norms =
            Eigen::Array2d((s.x - exact_.x).squaredNorm(), exact_.x.squaredNorm()).sqrt();
        error_m_ = norms[0];
        exact_norm_m_ = norms[1];
        max_x_m_ = n == 0 ? s.x : max_x_m_.cwiseMax(s.x);
        if constexpr (requires { scene_.energy_j(s); }) {
            energy_error_j_ = std::abs(scene_.energy_j(s) - scene_.energy_j(exact_));
        }
        final_ = s;
        counted_ = n != 0;
        counted_relative_ = counted_ && exact_norm_m_ > 0.0;
        relative_ = counted_relative_ ? error_m_ / exact_norm_m_ : 0.0;
    }

    /// The state before joins the statistics.
    [[gnu::always_inline]] void fold() {
        max_exact_norm_m_ = std::max(max_exact_norm_m_, exact_norm_m_);
        max_energy_error_j_ = std::max(max_energy_error_j_, energy_error_j_);
        if (counted_) {
            ++count_;
            sum_error_m_ += error_m_;
            sum_error2_m2_ += error_m_ * error_m_;
            max_error_m_ = std::max(max_error_m_, error_m_);
        }
        if (counted_relative_) {
            sum_relative_ += relative_;
            ++count_relative_;
        }
    }

    double sum_error_m() const { return sum_error_m_ + (counted_ ? error_m_ : 0.0); }

    const S& scene_;
    ExactPath<S> path_;
    St exact_;
    St final_;
    std::int64_t last_n_ = 0;
    // the last state's
    double error_m_ = 0.0;
    double exact_norm_m_ = 0.0;
    double energy_error_j_ = 0.0;
    double relative_ = 0.0;
    bool counted_ = false;
    bool counted_relative_ = false;
    // the states' before it
    std::int64_t count_ = 0;
    std::int64_t count_relative_ = 0;
    double sum_error_m_ = 0.0;
    double sum_error2_m2_ = 0.0;
    double max_error_m_ = 0.0;
    double sum_relative_ = 0.0;
    double max_exact_norm_m_ = 0.0;
    double max_energy_error_j_ = 0.0;
    Vec<S::dim> max_x_m_ = Vec<S::dim>::Zero();
};

} // namespace odesim
