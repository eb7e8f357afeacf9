// Spring scene: closed-form under-, critically and over-damped motion, energy and period.
#include "scenes/spring.hpp"

#include <cmath>
#include <numbers>

namespace odesim {

Spring::Spring(const SpringParams& p)
    : p_(p), omega2_(p.k_n_per_m / p.mass_kg), gamma_(p.damping_kg_per_s / p.mass_kg) {}

Spring::StateType Spring::initial_state() const {
    StateType s;
    s.x(0) = p_.y0_m;
    s.v(0) = p_.v0_mps;
    return s;
}

Spring::StateType Spring::exact(double t_s) const {
    const double y_eq = -p_.gravity_mps2 / omega2_;
    const double u0 = p_.y0_m - y_eq;
    const double alpha = 0.5 * gamma_;
    const double w = p_.v0_mps + alpha * u0;
    const double d = omega2_ - alpha * alpha;
    // eC = e^(-α·t)·C(t), eS = e^(-α·t)·S(t); then C' = -D·S and S' = C for every sign of D.
    double e_c;
    double e_s;
    const double q = -d * t_s * t_s;
    if (std::abs(q) < 0.1) {
        // Near critical damping, cos/sin and cosh/sinh lose digits to cancellation; both are
        //   C = Σ q^n/(2n)!,  S = t·Σ q^n/(2n+1)!,  q = -D·t²  (12 terms: < 1e-30 for |q| < 0.1).
        double c_term = 1.0; // q^n/(2n)!
        double s_term = 1.0; // q^n/(2n+1)!
        double c_sum = 1.0;
        double s_sum = 1.0;
        for (int n = 1; n < 12; ++n) {
            c_term *= q / ((2.0 * n - 1.0) * (2.0 * n));
            s_term *= q / ((2.0 * n) * (2.0 * n + 1.0));
            c_sum += c_term;
            s_sum += s_term;
        }
        const double e = std::exp(-alpha * t_s);
        e_c = e * c_sum;
        e_s = e * t_s * s_sum;
    } else if (d > 0.0) {
        const double wd = std::sqrt(d);
        const double e = std::exp(-alpha * t_s);
        e_c = e * std::cos(wd * t_s);
        e_s = e * std::sin(wd * t_s) / wd;
    } else {
        // e^(-α·t)·cosh(β·t) = (e^(r1·t) + e^(r2·t))/2 with r1,2 = -α ± β: no overflow for large t.
        const double beta = std::sqrt(-d);
        const double e1 = std::exp((beta - alpha) * t_s);
        const double e2 = std::exp((-beta - alpha) * t_s);
        e_c = 0.5 * (e1 + e2);
        e_s = 0.5 * (e1 - e2) / beta;
    }
    StateType s;
    s.x(0) = y_eq + u0 * e_c + w * e_s;
    // u' = e^(-α·t)·(u0·C' + w·S') - α·u = -D·u0·eS + w·eC - α·(u0·eC + w·eS).
    s.v(0) = -d * u0 * e_s + w * e_c - alpha * (u0 * e_c + w * e_s);
    return s;
}

double Spring::energy_scale_j() const {
    const double mg = p_.mass_kg * p_.gravity_mps2;
    if (mg > 0.0) {
        return mg * mg / p_.k_n_per_m;
    }
    const double e0 = 0.5 * p_.k_n_per_m * p_.y0_m * p_.y0_m + 0.5 * p_.mass_kg * p_.v0_mps * p_.v0_mps;
    return e0 > 0.0 ? e0 : 1.0;
}

double Spring::amplitude_m() const {
    const double u0 = p_.y0_m + p_.gravity_mps2 / omega2_;
    return std::hypot(u0, p_.v0_mps / std::sqrt(omega2_));
}

double Spring::period_s() const {
    return 2.0 * std::numbers::pi / std::sqrt(omega2_);
}

Linearisation<1> Spring::linearisation() const {
    Linearisation<1> lin;
    lin.dadx(0, 0) = -omega2_;
    lin.dadv(0, 0) = -gamma_;
    lin.a0(0) = -p_.gravity_mps2;
    return lin;
}

} // namespace odesim
