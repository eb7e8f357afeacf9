// Comparison with the closed form: an observer that measures each state's error as the run goes.
#pragma once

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

    explicit Comparison(const S& scene) : scene_(scene) {}

    void operator()(std::int64_t n, double t_s, const St& s) {
        exact_ = scene_.exact(t_s);
        // Both norms' square roots in one instruction (each is correctly rounded either way).
        const Eigen::Array2d norms =
            Eigen::Array2d((s.x - exact_.x).squaredNorm(), exact_.x.squaredNorm()).sqrt();
        error_m_ = norms[0];
        const double exact_norm = norms[1];
        max_exact_norm_m_ = std::max(max_exact_norm_m_, exact_norm);
        max_x_m_ = n == 0 ? s.x : max_x_m_.cwiseMax(s.x);
        if constexpr (requires { scene_.energy_j(s); }) {
            max_energy_error_j_ =
                std::max(max_energy_error_j_, std::abs(scene_.energy_j(s) - scene_.energy_j(exact_)));
        }
        final_ = s;
        if (n == 0) {
            return;
        }
        ++count_;
        sum_error_m_ += error_m_;
        sum_error2_m2_ += error_m_ * error_m_;
        max_error_m_ = std::max(max_error_m_, error_m_);
        if (exact_norm > 0.0) {
            sum_relative_ += error_m_ / exact_norm;
            ++count_relative_;
        }
    }

    template <class T>
    void finish(std::int64_t /*n*/, double /*t_s*/, const T& /*s*/) {}

    /// Of the state seen last: its closed-form counterpart and its error.
    const St& exact() const { return exact_; }
    double error_m() const { return error_m_; }

    /// Number of states compared (n ≥ 1).
    std::int64_t count() const { return count_; }
    double max_error_m() const { return max_error_m_; }
    double mean_error_m() const { return count_ ? sum_error_m_ / static_cast<double>(count_) : 0.0; }
    double rms_error_m() const {
        return count_ ? std::sqrt(sum_error2_m2_ / static_cast<double>(count_)) : 0.0;
    }
    /// Mean of e_n/|p(t_n)| over the states where p(t_n) ≠ 0 (a fraction, not a percentage).
    double mean_relative_error() const {
        return count_relative_ ? sum_relative_ / static_cast<double>(count_relative_) : 0.0;
    }
    /// Largest |p(t_n)| over all states, n = 0 included.
    double max_exact_norm_m() const { return max_exact_norm_m_; }
    /// Componentwise largest position over all states (the cannon's apex is its y).
    const Vec<S::dim>& max_position_m() const { return max_x_m_; }
    /// Largest |E(x_n) - E(p(t_n))| for scenes with an energy (J).
    double max_energy_error_j() const { return max_energy_error_j_; }
    /// The last state seen.
    const St& final_state() const { return final_; }

private:
    const S& scene_;
    St exact_;
    St final_;
    double error_m_ = 0.0;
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
