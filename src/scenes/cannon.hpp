// Cannon scene: a projectile fired from the origin under gravity and linear air friction (Y up).
#pragma once

#include "core/state.hpp"

#include <array>
#include <string_view>

namespace odesim {

/// Parameters of a shot; units in the names, defaults from the seed report.
struct CannonParams {
    double mass_kg = 2.0;            ///< projectile mass, > 0
    double powder_kg = 2.0;          ///< powder mass, > 0
    double force_per_kg_n = 10000.0; ///< force one kilogram of powder produces, > 0
    double contact_time_s = 0.002;   ///< how long the powder's force acts, > 0
    double azimuth_deg = 0.0;        ///< from +X toward +Z
    double elevation_deg = 45.0;     ///< above the ground plane, in (0, 90]
    double drag_kg_per_s = 50.0;     ///< linear air friction F = -drag·v, >= 0
    double gravity_mps2 = 9.81;      ///< > 0
};

/// The scene built from its parameters: m·x'' = -b·x' + m·g, with g = (0, -g, 0).
class Cannon {
public:
    static constexpr int dim = 3;
    using StateType = State<3>;
    static constexpr std::array<std::string_view, 3> position_names{"x_m", "y_m", "z_m"};
    static constexpr std::array<std::string_view, 3> velocity_names{"vx_mps", "vy_mps", "vz_mps"};

    explicit Cannon(const CannonParams& p);

    /// Muzzle speed from the impulse of the powder: |v0| = powder·force_per_kg·contact_time / mass (m/s).
    double muzzle_speed_mps() const { return muzzle_speed_mps_; }

    /// a = -(b/m)·v + g (m/s²); independent of the position.
    Vec<3> acceleration(const Vec<3>& /*x*/, const Vec<3>& v) const { return -drag_rate_ * v + gravity_; }

    /// At the muzzle: x = 0, v = |v0|·(cos el·cos az, sin el, cos el·sin az).
    StateType initial_state() const { return {Vec<3>::Zero(), v0_}; }

    /// Closed form with linear drag, per axis with k = b/m:
    ///   v(t) = v0·e^(-k·t) + g·t·φ1(k·t),   x(t) = v0·t·φ1(k·t) + g·t²·φ2(k·t),
    /// φ1(u) = (1 - e^(-u))/u and φ2(u) = (e^(-u) - 1 + u)/u², both finite as k → 0.
    StateType exact(double t_s) const;

    /// Time of ground impact of the closed form (s): the positive root of y(t) = 0.
    /// With drag, k·T = β + W0(-β·e^(-β)), β = 1 + k·vy0/g (Lambert W); refined by Newton on y(t)
    /// so that it is accurate to round-off also as k → 0, where T → 2·vy0/g.
    double exact_impact_time_s() const;

    /// Height of the closed form's apex (m): y at the time vy = 0, ln(1 + k·vy0/g)/k (vy0/g without drag).
    double exact_apex_m() const;

    /// a(x, v) = 0·x - (b/m)·I·v + g.
    Linearisation<3> linearisation() const;

private:
    CannonParams p_;
    double muzzle_speed_mps_;
    double drag_rate_; ///< k = b/m (1/s)
    Vec<3> gravity_;
    Vec<3> v0_;
};

namespace detail {
/// φ1(u) = (1 - e^(-u))/u, with φ1(0) = 1.
double phi1(double u);
/// φ2(u) = (e^(-u) - 1 + u)/u², with φ2(0) = 1/2.
double phi2(double u);
} // namespace detail

} // namespace odesim
