// Comparison with the closed form: the error statistics a summary reports.
#include "support.hpp"

namespace odesim::test {
namespace {

TEST(Comparison, ExactStatesHaveNoError) {
    const Spring spring{SpringParams{}};
    Comparison<Spring> cmp(spring);
    for (std::int64_t n = 0; n <= 10; ++n) {
        const double t = 0.5 * static_cast<double>(n);
        cmp(n, t, spring.exact(t));
    }
    EXPECT_EQ(cmp.count(), 10);
    EXPECT_EQ(cmp.max_error_m(), 0.0);
    EXPECT_EQ(cmp.rms_error_m(), 0.0);
    EXPECT_EQ(cmp.max_energy_error_j(), 0.0);
}

TEST(Comparison, StatisticsSkipTheInitialStateAndFollowTheirDefinitions) {
    const Spring spring{SpringParams{}};
    Comparison<Spring> cmp(spring);
    // errors 0 (n = 0, not counted), then 0.1, 0.3
    const double errs[] = {0.5, 0.1, 0.3};
    for (std::int64_t n = 0; n < 3; ++n) {
        const double t = static_cast<double>(n);
        State<1> s = spring.exact(t);
        s.x(0) += n == 0 ? 0.0 : errs[n];
        cmp(n, t, s);
    }
    EXPECT_EQ(cmp.count(), 2);
    EXPECT_DOUBLE_EQ(cmp.max_error_m(), 0.3);
    EXPECT_DOUBLE_EQ(cmp.mean_error_m(), 0.2);
    EXPECT_DOUBLE_EQ(cmp.rms_error_m(), std::sqrt((0.01 + 0.09) / 2));
    EXPECT_DOUBLE_EQ(cmp.error_m(), 0.3);
    // relative to |p(t_n)| at each state
    const double rel = (0.1 / std::abs(spring.exact(1.0).x(0)) + 0.3 / std::abs(spring.exact(2.0).x(0))) / 2;
    EXPECT_DOUBLE_EQ(cmp.mean_relative_error(), rel);
    EXPECT_DOUBLE_EQ(cmp.max_exact_norm_m(), std::abs(spring.exact(2.0).x(0)));
}

TEST(Comparison, EnergyErrorUsesTheExactSolutionsEnergyAtThatTime) {
    SpringParams p;
    p.damping_kg_per_s = 2.0; // the exact energy decays: compare with E(p(t)), not E(0)
    const Spring spring(p);
    Comparison<Spring> cmp(spring);
    State<1> s = spring.exact(3.0);
    cmp(0, 0.0, spring.exact(0.0));
    cmp(1, 3.0, s);
    EXPECT_EQ(cmp.max_energy_error_j(), 0.0);
    s.v(0) += 1.0;
    cmp(2, 3.0, s);
    EXPECT_NEAR(cmp.max_energy_error_j(), std::abs(spring.energy_j(s) - spring.energy_j(spring.exact(3.0))),
                1e-12);
}

} // namespace
} // namespace odesim::test
