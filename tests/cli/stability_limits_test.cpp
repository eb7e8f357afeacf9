// A method's stability limits as `odesim stability` computes them (the loops compiled in the setups): the
// measured limit lands within 2 % above theory, and never more than the bisection's 0.1 % below, wherever
// theory is finite, on the cannon with drag 50 and 2 kg/s and on both springs, damped too.
#include "cli/cannon_setup.hpp"
#include "cli/spring_setup.hpp"
#include "cli/stability_limits.hpp"

#include "support.hpp"

namespace odesim::cli {
namespace {

template <class Setup>
void expect_measured_near_theory(const Setup& setup, const AnyMethod& method, const char* what) {
    const double tau = characteristic_time_s(setup.scene.linearisation(), 1.0);
    const auto [theory, measured] = stability_limits(setup, method, tau, StabilityCriterion{});
    const std::string_view name = info(method).name;
    if (theory.kind != StabilityKind::finite) {
        return;
    }
    EXPECT_FALSE(measured.capped) << name << " " << what;
    EXPECT_GE(measured.dt_max_s, theory.dt_max_s * (1 - 1e-3)) << name << " " << what;
    EXPECT_LE(measured.dt_max_s, theory.dt_max_s * 1.02) << name << " " << what;
}

SpringSetup spring(double mass, double k, double damping) {
    SpringSetup::Flags f;
    f.mass_kg = mass;
    f.k_n_per_m = k;
    f.damping_kg_per_s = damping;
    return SpringSetup(f);
}

template <class M>
class MeasuredLimit : public ::testing::Test {};
TYPED_TEST_SUITE(MeasuredLimit, test::AllMethods);

TYPED_TEST(MeasuredLimit, LiesWithinTwoPercentAboveTheoryOnBothScenes) {
    const AnyMethod method = TypeParam{};
    expect_measured_near_theory(CannonSetup(CannonSetup::Flags{}), method, "cannon drag 50");
    CannonSetup::Flags light;
    light.drag_kg_per_s = 2.0;
    expect_measured_near_theory(CannonSetup(light), method, "cannon drag 2");
    expect_measured_near_theory(spring(5, 15, 0), method, "spring 5/15");
    expect_measured_near_theory(spring(10, 20, 0), method, "spring 10/20");
    expect_measured_near_theory(spring(5, 15, 3), method, "spring 5/15 damped");
}

} // namespace
} // namespace odesim::cli
