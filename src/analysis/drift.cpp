// The long run's energy and phase (two passes over the same deterministic run: the fits, then the energy's
// range about its line), and their theory from R(iy) or M(h).
#include "analysis/drift.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <utility>

namespace odesim {

namespace {

/// The least-squares line y ≈ a + b·t of the points added.
struct LineFit {
    double n = 0, st = 0, stt = 0, sy = 0, sty = 0;
    void add(double t, double y) {
        n += 1;
        st += t;
        stt += t * t;
        sy += y;
        sty += t * y;
    }
    double slope() const {
        const double d = n * stt - st * st;
        return d > 0.0 ? (n * sty - st * sy) / d : 0.0;
    }
    double intercept() const { return n > 0 ? (sy - slope() * st) / n : 0.0; }
};

/// The oscillation about the equilibrium y_eq: its log energy ratio ε = ln(E/E₀) and unwrapped phase θ.
class DriftObserver {
public:
    /// With `energy_line`, the range of ε about it; with `samples`, the states at sample_periods' ends.
    DriftObserver(const Spring& spring, const LineFit* energy_line,
                  std::vector<DriftSample>* samples = nullptr, std::vector<std::int64_t> sample_periods = {})
        : samples_(samples), sample_periods_(std::move(sample_periods)), period_s_(spring.period_s()),
          omega_(std::sqrt(-spring.linearisation().dadx(0, 0))),
          y_eq_(-spring.linearisation().a0(0) / spring.linearisation().dadx(0, 0)), line_(energy_line) {}

    void operator()(std::int64_t n, double t_s, const State<1>& s) {
        const double a = omega_ * (s.x(0) - y_eq_);
        const double b = s.v(0);
        const double e = a * a + b * b;
        // A decaying oscillation is followed down to 10⁻¹² of its energy (u at 10⁻⁶ of the amplitude), while
        // the round-off of u = y − y_eq is still 10⁻¹⁰ of u: below, it would soon be all that is left.
        stopped_ = stopped_ || (n > 0 && !(e > 1e-12 * e0_));
        if (stopped_) {
            return;
        }
        const double angle = std::atan2(-b, a);
        if (n == 0) {
            e0_ = e;
            theta_ = angle;
        } else {
            double d = angle - last_angle_; // the step's advance, in (−π, π]
            d -= 2 * std::numbers::pi * std::ceil((d - std::numbers::pi) / (2 * std::numbers::pi));
            theta_ += d;
        }
        last_angle_ = angle;
        if (n == 0) {
            theta0_ = theta_;
        }
        const double eps = std::log(e / e0_);
        energy.add(t_s, eps);
        phase.add(t_s, theta_ - theta0_ - omega_ * t_s);
        max_rel = std::max(max_rel, std::abs(e / e0_ - 1.0));
        while (samples_ != nullptr && next_ < sample_periods_.size() &&
               t_s >= static_cast<double>(sample_periods_[next_]) * period_s_) {
            samples_->push_back(
                {sample_periods_[next_++], t_s, e / e0_ - 1.0, theta_ - theta0_ - omega_ * t_s});
        }
        if (line_ != nullptr) {
            const double r = eps - (line_->intercept() + line_->slope() * t_s);
            lo = std::min(lo, r);
            hi = std::max(hi, r);
        }
    }
    template <class St>
    void finish(std::int64_t /*n*/, double /*t_s*/, const St& /*s*/) {}

    LineFit energy, phase;
    double max_rel = 0.0;
    double lo = std::numeric_limits<double>::infinity();
    double hi = -std::numeric_limits<double>::infinity();

private:
    std::vector<DriftSample>* samples_;
    std::vector<std::int64_t> sample_periods_;
    std::size_t next_ = 0;
    double period_s_, omega_, y_eq_;
    const LineFit* line_;
    double e0_ = 1.0, theta_ = 0.0, theta0_ = 0.0, last_angle_ = 0.0;
    bool stopped_ = false;
};

/// Whole steps only, the nearest number to the periods asked: a shortened last step would be a step of
/// another R(iy) than the others.
Horizon drift_horizon(const Spring& spring, double dt_s, std::int64_t periods) {
    Horizon horizon;
    horizon.t_end_s = std::round(static_cast<double>(periods) * spring.period_s() / dt_s) * dt_s;
    return horizon;
}

} // namespace

DriftMeasured measure_drift(const AnyMethod& method, const Spring& spring, double dt_s,
                            std::int64_t periods) {
    const double period = spring.period_s();
    const Horizon horizon = drift_horizon(spring, dt_s, periods);
    DriftObserver first(spring, nullptr);
    const Outcome out = integrate(method, spring, dt_s, horizon, NoEvent{}, first);
    DriftObserver second(spring, &first.energy);
    integrate(method, spring, dt_s, horizon, NoEvent{}, second);
    DriftMeasured m;
    m.energy_drift_per_period = first.energy.slope() * period;
    m.energy_oscillation = second.hi >= second.lo ? 0.5 * (second.hi - second.lo) : 0.0;
    m.energy_error_max_rel = first.max_rel;
    m.phase_error_per_period_rad = first.phase.slope() * period;
    m.steps = out.steps;
    m.diverged = out.status == Status::diverged;
    return m;
}

std::vector<DriftSample> drift_series(const AnyMethod& method, const Spring& spring, double dt_s,
                                      std::int64_t periods) {
    std::vector<std::int64_t> at;
    for (int j = 0;; ++j) {
        const auto k = static_cast<std::int64_t>(std::round(std::pow(10.0, j / 10.0)));
        if (k > periods) {
            break;
        }
        if (at.empty() || k != at.back()) {
            at.push_back(k);
        }
    }
    std::vector<DriftSample> samples;
    DriftObserver observer(spring, nullptr, &samples, std::move(at));
    integrate(method, spring, dt_s, drift_horizon(spring, dt_s, periods), NoEvent{}, observer);
    return samples;
}

namespace {
/// The theory of a one-step matrix in (ω·u, v): M̃ = D·M·D⁻¹, D = diag(ω, 1).
DriftTheory matrix_theory(const Eigen::Matrix2d& m_xv, double omega, double steps_per_period, double y) {
    Eigen::Matrix2d m = m_xv;
    m(0, 1) *= omega;
    m(1, 0) /= omega;
    const double det = m.determinant();
    const double half_trace = 0.5 * m.trace() / std::sqrt(det);
    if (!(det > 0.0) || std::abs(half_trace) >= 1.0) {
        return {};
    }
    // Q(w) = w × M·w = c·w₁² + (d − a)·w₁·w₂ − b·w₂²: its matrix's eigenvalues, both of one sign.
    const double a = m(0, 0), b = m(0, 1), c = m(1, 0), d = m(1, 1);
    const double mean = 0.5 * (c - b);
    const double radius = std::hypot(0.5 * (c + b), 0.5 * (d - a));
    const double lo = std::abs(mean) - radius;
    const double hi = std::abs(mean) + radius;
    return {steps_per_period * std::log(det), 0.5 * std::log(hi / lo),
            steps_per_period * (std::acos(half_trace) - y)};
}
} // namespace

DriftTheory drift_theory(const AnyMethod& method, const Spring& spring, double dt_s) {
    const double omega = std::sqrt(-spring.linearisation().dadx(0, 0));
    const double y = omega * dt_s;
    const double steps_per_period = spring.period_s() / dt_s;
    return std::visit(
        [&]<class M>(const M& m) -> DriftTheory {
            if constexpr (std::is_same_v<M, TableauRk> || HasStabilityFunction<M>) {
                std::complex<double> r;
                if constexpr (std::is_same_v<M, TableauRk>) {
                    r = m.stability({0.0, y});
                } else {
                    r = M::stability({0.0, y});
                }
                return {steps_per_period * std::log(std::norm(r)), 0.0, steps_per_period * (std::arg(r) - y)};
            } else {
                return matrix_theory(M::stability_matrix(dt_s, omega * omega, 0.0), omega, steps_per_period,
                                     y);
            }
        },
        method);
}

} // namespace odesim
