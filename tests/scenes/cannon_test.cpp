// Cannon scene: muzzle speed, launch direction, closed form against its ODE, exact impact time.
#include "scenes/cannon.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace odesim {
namespace {

CannonParams shot(double drag, double elevation_deg = 45.0, double azimuth_deg = 0.0) {
    CannonParams p;
    p.drag_kg_per_s = drag;
    p.elevation_deg = elevation_deg;
    p.azimuth_deg = azimuth_deg;
    return p;
}

TEST(Cannon, MuzzleSpeedIsPowderImpulseOverMass) {
    CannonParams p;
    p.mass_kg = 4.0;
    p.powder_kg = 3.0;
    p.contact_time_s = 0.004;
    EXPECT_DOUBLE_EQ(Cannon(p).muzzle_speed_mps(), 3.0 * 10000.0 * 0.004 / 4.0);
}

TEST(Cannon, LaunchDirectionFollowsAzimuthFromXTowardZ) {
    const Cannon c(shot(0.0, 30.0, 90.0));
    const Vec<3> v0 = c.initial_state().v;
    const double speed = c.muzzle_speed_mps();
    EXPECT_NEAR(v0.x(), 0.0, 1e-12 * speed);
    EXPECT_NEAR(v0.y(), speed * 0.5, 1e-12 * speed);
    EXPECT_NEAR(v0.z(), speed * std::sqrt(3.0) / 2.0, 1e-12 * speed);
    EXPECT_EQ(c.initial_state().x, Vec<3>::Zero());
}

TEST(Cannon, ExactSolutionStartsAtTheMuzzle) {
    for (double drag : {0.0, 2.0, 50.0}) {
        const Cannon c(shot(drag, 60.0, 20.0));
        const State<3> s = c.exact(0.0);
        EXPECT_EQ(s.x, Vec<3>::Zero());
        EXPECT_LT((s.v - c.initial_state().v).norm(), 1e-14 * c.muzzle_speed_mps());
    }
}

// Central differences of the closed form satisfy x' = v and v' = a(x, v) to O(h²).
TEST(Cannon, ExactSolutionSatisfiesItsOde) {
    for (double drag : {0.0, 1e-9, 0.5, 50.0}) {
        const Cannon c(shot(drag, 50.0, -35.0));
        const double t_end = c.exact_impact_time_s();
        const double h = 1e-5 * t_end;
        for (double f : {0.1, 0.37, 0.5, 0.9}) {
            const double t = f * t_end;
            const State<3> s = c.exact(t);
            const State<3> ahead = c.exact(t + h);
            const State<3> behind = c.exact(t - h);
            const Vec<3> dxdt = (ahead.x - behind.x) / (2 * h);
            const Vec<3> dvdt = (ahead.v - behind.v) / (2 * h);
            EXPECT_LT((dxdt - s.v).norm(), 1e-6 * c.muzzle_speed_mps()) << "drag " << drag << " t " << t;
            EXPECT_LT((dvdt - c.acceleration(s.x, s.v)).norm(), 1e-5 * (9.81 + c.muzzle_speed_mps()))
                << "drag " << drag << " t " << t;
        }
    }
}

TEST(Cannon, DragFreeClosedFormIsTheParabola) {
    const Cannon c(shot(0.0));
    const double v = c.muzzle_speed_mps() / std::sqrt(2.0);
    const double t = 1.3;
    const State<3> s = c.exact(t);
    EXPECT_NEAR(s.x.x(), v * t, 1e-13);
    EXPECT_NEAR(s.x.y(), v * t - 0.5 * 9.81 * t * t, 1e-13);
    EXPECT_NEAR(c.exact_impact_time_s(), 2.0 * v / 9.81, 1e-14);
}

TEST(Cannon, ExactImpactTimeIsTheRootOfHeight) {
    for (double drag : {0.0, 1e-6, 1e-3, 0.05, 2.0, 50.0, 5000.0}) {
        for (double el : {5.0, 45.0, 90.0}) {
            const Cannon c(shot(drag, el));
            const double t = c.exact_impact_time_s();
            EXPECT_GT(t, 0.0);
            // |y(T)| at round-off of the largest height scale, and y > 0 just before
            const double scale = c.muzzle_speed_mps() * t;
            EXPECT_LT(std::abs(c.exact(t).x.y()), 1e-13 * scale) << "drag " << drag << " el " << el;
            EXPECT_GT(c.exact(0.999 * t).x.y(), 0.0) << "drag " << drag << " el " << el;
            EXPECT_LT(c.exact(t).v.y(), 0.0);
        }
    }
}

// The Lambert W branch and the small-drag series meet without a jump.
TEST(Cannon, ImpactTimeIsContinuousAcrossTheSmallDragSwitch) {
    const Cannon ref(shot(0.0));
    const double vy0 = ref.initial_state().v.y();
    // u = k·vy0/g = 1e-3 is the switch; k = drag/m
    const double drag_switch = 1e-3 * 9.81 / vy0 * 2.0;
    const double below = Cannon(shot(drag_switch * (1 - 1e-9))).exact_impact_time_s();
    const double above = Cannon(shot(drag_switch * (1 + 1e-9))).exact_impact_time_s();
    EXPECT_NEAR(below, above, 1e-12 * below);
}

TEST(Cannon, PhiFunctionsMatchTheirDefinitions) {
    for (double u : {1e-12, 1e-6, 0.01, 0.3, 0.49, 0.51, 1.0, 5.0, 40.0}) {
        EXPECT_NEAR(detail::phi1(u), -std::expm1(-u) / u, 1e-15);
        if (u > 1e-3) {
            // the direct formula in long double (64-bit mantissa) as the reference
            const long double ul = u;
            const long double ref = (std::expm1(-ul) + ul) / (ul * ul);
            EXPECT_NEAR(detail::phi2(u), static_cast<double>(ref), 1e-14 * detail::phi2(u)) << u;
        }
    }
    EXPECT_EQ(detail::phi1(0.0), 1.0);
    EXPECT_EQ(detail::phi2(0.0), 0.5);
    EXPECT_NEAR(detail::phi2(1e-8), 0.5 - 1e-8 / 6, 1e-17);
}

TEST(Cannon, LinearisationReproducesTheAcceleration) {
    const Cannon c(shot(7.0, 30.0, 10.0));
    const Linearisation<3> lin = c.linearisation();
    const Vec<3> x(1.0, 2.0, -3.0);
    const Vec<3> v(-4.0, 5.0, 0.5);
    EXPECT_LT((lin.dadx * x + lin.dadv * v + lin.a0 - c.acceleration(x, v)).norm(), 1e-14);
}

} // namespace
} // namespace odesim
