// Spring scene: closed forms (under-, critically, over-damped) against their ODE, energy, period.
#include "scenes/spring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace odesim {
namespace {

SpringParams spring(double mass, double k, double damping, double y0 = 0.0, double v0 = 0.0) {
    SpringParams p;
    p.mass_kg = mass;
    p.k_n_per_m = k;
    p.damping_kg_per_s = damping;
    p.y0_m = y0;
    p.v0_mps = v0;
    return p;
}

// Critical damping of the 5 kg / 15 N/m spring: c = 2·√(k·m).
const double critical = 2.0 * std::sqrt(15.0 * 5.0);

TEST(Spring, ExactSolutionSatisfiesItsInitialConditions) {
    for (double c : {0.0, 3.0, critical, 40.0}) {
        const Spring s(spring(5, 15, c, 0.7, -1.2));
        EXPECT_NEAR(s.exact(0.0).x(0), 0.7, 1e-14);
        EXPECT_NEAR(s.exact(0.0).v(0), -1.2, 1e-14);
    }
}

TEST(Spring, ExactSolutionSatisfiesItsOde) {
    for (double c : {0.0, 3.0, critical, critical * (1 + 1e-9), 40.0}) {
        const Spring s(spring(5, 15, c, 0.3, 0.4));
        const double h = 1e-4;
        for (double t : {0.5, 2.0, 7.3, 19.0}) {
            const State<1> y = s.exact(t);
            const State<1> ahead = s.exact(t + h);
            const State<1> behind = s.exact(t - h);
            EXPECT_NEAR((ahead.x(0) - behind.x(0)) / (2 * h), y.v(0), 1e-7) << "c " << c << " t " << t;
            EXPECT_NEAR((ahead.v(0) - behind.v(0)) / (2 * h), s.acceleration(y.x, y.v)(0), 1e-6)
                << "c " << c << " t " << t;
        }
    }
}

TEST(Spring, UndampedReleaseOscillatesAboutEquilibrium) {
    // From rest at the unstretched length: y(t) = -(m·g/k)·(1 - cos ωt).
    const Spring s(spring(10, 20, 0));
    const double amp = 10 * 9.81 / 20;
    const double omega = std::sqrt(2.0);
    for (double t : {0.3, 1.0, 4.0, 17.0}) {
        EXPECT_NEAR(s.exact(t).x(0), -amp * (1 - std::cos(omega * t)), 1e-13);
    }
    EXPECT_NEAR(s.period_s(), 2 * std::numbers::pi / omega, 1e-14);
}

TEST(Spring, ClosedFormIsContinuousThroughCriticalDamping) {
    const double t = 1.7;
    const double at = Spring(spring(5, 15, critical, 0.2, 0.1)).exact(t).x(0);
    const double under = Spring(spring(5, 15, critical * (1 - 1e-10), 0.2, 0.1)).exact(t).x(0);
    const double over = Spring(spring(5, 15, critical * (1 + 1e-10), 0.2, 0.1)).exact(t).x(0);
    EXPECT_NEAR(under, at, 1e-8);
    EXPECT_NEAR(over, at, 1e-8);
}

TEST(Spring, HeavilyOverdampedDoesNotOverflow) {
    const Spring s(spring(5, 15, 1e6, 1.0, 0.0));
    const State<1> late = s.exact(1e4);
    EXPECT_TRUE(std::isfinite(late.x(0)));
    EXPECT_TRUE(std::isfinite(late.v(0)));
    EXPECT_LT(late.x(0), 1.0); // creeping down toward y_eq = -m·g/k
}

TEST(Spring, ExactEnergyIsConservedWithoutDamping) {
    const Spring s(spring(5, 15, 0, 0.4, -0.2));
    const double e0 = s.energy_j(s.exact(0.0));
    for (double t : {1.0, 5.5, 19.9}) {
        EXPECT_NEAR(s.energy_j(s.exact(t)), e0, 1e-12 * s.energy_scale_j());
    }
    EXPECT_NEAR(s.energy_scale_j(), (5 * 9.81) * (5 * 9.81) / 15, 1e-12);
}

TEST(Spring, ExactEnergyDecaysWithDamping) {
    const Spring s(spring(5, 15, 3));
    EXPECT_LT(s.energy_j(s.exact(20.0)) - s.energy_j(s.exact(19.0)), 0.0);
}

TEST(Spring, LinearisationReproducesTheAcceleration) {
    const Spring s(spring(5, 15, 3));
    const Linearisation<1> lin = s.linearisation();
    const Vec<1> y = Vec<1>::Constant(-0.8);
    const Vec<1> v = Vec<1>::Constant(1.5);
    EXPECT_NEAR((lin.dadx * y + lin.dadv * v + lin.a0)(0), s.acceleration(y, v)(0), 1e-14);
}

} // namespace
} // namespace odesim
