// A method's stability limits as `odesim stability` computes them (the loops compiled in the setups): the
// measured limit lands within 2 % above theory, and never more than the bisection's 0.1 % below, wherever
// theory is finite, on the cannon with drag 50 and 2 kg/s and on both springs, damped too.
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/spring_setup.hpp"
#include "cli/scenes/stability_limits.hpp"
#include "cli/base/tableau_methods.hpp"

#include "support.hpp"

#include <filesystem>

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

// The library's explicit tableaus, as the built-ins (implicit ones are stable at every step here).
TEST(MeasuredLimitOfTableaus, LiesWithinTwoPercentAboveTheoryOnBothScenes) {
    int explicit_tableaus = 0;
    for (const auto& entry : std::filesystem::directory_iterator(ODESIM_TABLEAU_LIBRARY)) {
        const TableauRk tableau = load_tableau(entry.path().string());
        if (tableau.implicit()) {
            continue;
        }
        ++explicit_tableaus;
        const AnyMethod method = tableau;
        expect_measured_near_theory(CannonSetup(CannonSetup::Flags{}), method, "cannon drag 50");
        expect_measured_near_theory(spring(5, 15, 3), method, "spring 5/15 damped");
        // Not an undamped spring: there the limit is the imaginary-axis one, and just beyond it dopri5's
        // and butcher6's |R(iy)| exceed 1 so slightly that 20,000 steps do not show the growth: measured
        // 0.84 and 0.64 s against theory's 0.72 and 0.10 on the 10 kg spring.
    }
    const std::vector<TableauRk> library = library_tableaus(); // the compiled-in library: the same files
    EXPECT_EQ(explicit_tableaus, std::count_if(library.begin(), library.end(),
                                               [](const TableauRk& t) { return !t.implicit(); }));
}

} // namespace
} // namespace odesim::cli
