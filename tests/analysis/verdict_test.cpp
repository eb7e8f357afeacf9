// A run's verdict: the threshold and each reason on both sides of its own threshold, and the theory of a
// step (its modes) on the scenes' eigenvalues against the closed forms.
#include "analysis/verdict.hpp"

#include "support.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace odesim::test {
namespace {

/// Modes of a stable, resolved step: no reason applies.
StepModes quiet_modes() {
    StepModes m;
    m.amplification_per_step = 0.5;
    m.steps_per_time_scale = 100.0;
    return m;
}

TEST(Judge, FarExactlyAboveTheThreshold) {
    const StepModes m = quiet_modes();
    EXPECT_FALSE(judge(0.0999, 1.0, 10.0, 100, m).far);
    EXPECT_FALSE(judge(0.1, 1.0, 10.0, 100, m).far); // at the threshold: not above it
    EXPECT_TRUE(judge(0.1001, 1.0, 10.0, 100, m).far);
    EXPECT_TRUE(judge(0.1001, 1.0, 10.0, 100, m).reasons == 0U);
    EXPECT_NEAR(judge(0.25, 2.0, 10.0, 100, m).error_pct, 12.5, 1e-12);
    // another threshold, and a scale
    EXPECT_FALSE(judge(0.6, 2.0, 30.5, 100, m).far);
    EXPECT_TRUE(judge(0.62, 2.0, 30.5, 100, m).far);
}

TEST(Judge, ANonFiniteErrorIsFar) {
    const Verdict v = judge(std::numeric_limits<double>::quiet_NaN(), 1.0, 10.0, 100, quiet_modes());
    EXPECT_TRUE(v.far);
    EXPECT_TRUE(std::isinf(v.error_pct));
    EXPECT_TRUE(judge(std::numeric_limits<double>::infinity(), 1.0, 10.0, 100, quiet_modes()).far);
}

TEST(Judge, NoReasonsWhenClose) {
    StepModes m;
    m.amplification_per_step = 5.0;
    m.sign_flip = true;
    m.steps_per_time_scale = 0.1;
    const Verdict v = judge(0.01, 1.0, 10.0, 1, m);
    EXPECT_FALSE(v.far);
    EXPECT_EQ(v.reasons, 0U);
    EXPECT_EQ(warning_code(v), "");
}

TEST(Judge, GrowthOnBothSidesOfOne) {
    StepModes m = quiet_modes();
    m.amplification_per_step = 1.0;
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & growth, 0U);
    m.amplification_per_step = std::nextafter(1.0, 2.0);
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & growth, growth);
}

TEST(Judge, UnderResolvedBelowTenStepsPerTimeScale) {
    StepModes m = quiet_modes();
    m.steps_per_time_scale = 10.0;
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & under_resolved, 0U);
    m.steps_per_time_scale = 9.99;
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & under_resolved, under_resolved);
}

TEST(Judge, FewStepsBelowFive) {
    const StepModes m = quiet_modes();
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 5, m).reasons & ended_early, 0U);
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 4, m).reasons & ended_early, ended_early);
}

TEST(Judge, SignFlipAsTheModesSay) {
    StepModes m = quiet_modes();
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & sign_flip, 0U);
    m.sign_flip = true;
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m).reasons & sign_flip, sign_flip);
}

// An adaptive run is limited by stability when its mean step reaches half the stable limit and its
// largest passed it; each condition on both sides of its own threshold.
TEST(AdaptiveSteps, StabilityLimitedAtHalfTheLimitAndPastIt) {
    const AdaptiveSteps at{0.5, 1.0 + 1e-12, 1.0};
    EXPECT_TRUE(at.stability_limited());
    EXPECT_DOUBLE_EQ(at.dt_mean_of_stable_pct(), 50.0);
    EXPECT_FALSE((AdaptiveSteps{0.4999, 2.0, 1.0}.stability_limited())); // mean below half
    EXPECT_FALSE((AdaptiveSteps{0.9, 1.0, 1.0}.stability_limited()));    // never past the limit
    EXPECT_FALSE((AdaptiveSteps{0.9, 2.0}.stability_limited()));         // no limit known
    EXPECT_FALSE((AdaptiveSteps{0.9, 2.0, 0.0}.stability_limited()));    // grows at every step
}

// A far adaptive run limited by stability has that reason instead of its mean step's (growth, sign-flip,
// under-resolved); few-steps stays; a close one has none, and one not limited keeps its mean step's.
TEST(Judge, StabilityLimitedReplacesTheMeanStepsReasons) {
    StepModes m = quiet_modes();
    m.amplification_per_step = 1.5;
    m.sign_flip = true;
    m.steps_per_time_scale = 0.5;
    const AdaptiveSteps limited{0.8, 1.2, 1.0};
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m, &limited).reasons, unsigned{stability_limited});
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 4, m, &limited).reasons, stability_limited | ended_early);
    EXPECT_EQ(judge(0.01, 1.0, 10.0, 100, m, &limited).reasons, 0U);
    const AdaptiveSteps accurate{0.3, 1.2, 1.0};
    EXPECT_EQ(judge(1.0, 1.0, 10.0, 100, m, &accurate).reasons, growth | sign_flip | under_resolved);
    const Verdict v = judge(1.0, 1.0, 10.0, 100, m, &limited);
    EXPECT_EQ(warning_code(v), "stability-limited");
    EXPECT_EQ(explain_reasons(v, m, 100, 0.8, true, "", &limited),
              "step limited by stability: the accepted steps average 80 % of the stable limit, 1 s, and "
              "reached 1.2 s past it, where the tolerance alone led them");
}

TEST(WarningCode, NamesTheReasonsInOrder) {
    EXPECT_EQ(warning_code(Verdict{50.0, true, 0U}), "inaccurate");
    EXPECT_EQ(warning_code(Verdict{50.0, true, growth | ended_early}), "growth+few-steps");
    EXPECT_EQ(warning_code(Verdict{50.0, true, growth | sign_flip | under_resolved | ended_early}),
              "growth+sign-flip+under-resolved+few-steps");
    EXPECT_EQ(warning_code(Verdict{5.0, false, 0U}), "");
}

// The cannon (drag 50 kg/s on 2 kg): λ = 0 and -25 /s. Euler's R(-25h) = 1 - 25h changes sign at h = 0.04 s,
// and its magnitude passes 1 at h = 0.08 s.
TEST(StepModes, EulerOnTheCannonFlipsPastOneOverK) {
    const Linearisation<3> lin = Cannon{CannonParams{}}.linearisation();
    EXPECT_FALSE(step_modes<Euler>(lin, 0.039).sign_flip);
    const StepModes m = step_modes<Euler>(lin, 0.05);
    EXPECT_TRUE(m.sign_flip);
    EXPECT_NEAR(m.flip_multiplier, 1.0 - 25.0 * 0.05, 1e-12);
    EXPECT_NEAR(m.flip_lambda, -25.0, 1e-9);
    EXPECT_NEAR(m.amplification_per_step, 1.0, 1e-12); // the λ = 0 modes: R(0) = 1
    EXPECT_NEAR(step_modes<Euler>(lin, 0.1).amplification_per_step, 1.5, 1e-12);
    // the decay time 1/25 s, at 0.05 s: 0.8 steps per decay time
    EXPECT_NEAR(m.time_scale_s, 0.04, 1e-12);
    EXPECT_FALSE(m.time_scale_is_period);
    EXPECT_NEAR(m.steps_per_time_scale, 0.8, 1e-12);
}

// RK4's R(x) = 1 + x + x²/2 + x³/6 + x⁴/24 has no real root: no step flips a real mode's sign.
TEST(StepModes, Rk4NeverFlipsARealMode) {
    const Linearisation<3> lin = Cannon{CannonParams{}}.linearisation();
    for (double h : {0.01, 0.05, 0.1, 0.2, 1.0}) {
        EXPECT_FALSE(step_modes<Rk4>(lin, h).sign_flip) << h;
    }
}

// Symplectic Euler's step matrix on the cannon is [[1, h(1-hk)], [0, 1-hk]]: the eigenvalue 1 - hk.
TEST(StepModes, SymplecticEulerFlipsThroughItsMatrix) {
    const Linearisation<3> lin = Cannon{CannonParams{}}.linearisation();
    EXPECT_FALSE(step_modes<SymplecticEuler>(lin, 0.039).sign_flip);
    const StepModes m = step_modes<SymplecticEuler>(lin, 0.05);
    EXPECT_TRUE(m.sign_flip);
    EXPECT_NEAR(m.flip_multiplier, -0.25, 1e-12);
    EXPECT_TRUE(std::isnan(m.flip_lambda));
}

// The undamped 5 kg spring of k 15: λ = ±i·√3, a period of 2π/√3 s and no decay; its modes are complex,
// so no step is a sign flip, even where Verlet's matrix has a negative real eigenvalue (ω·h > 2).
TEST(StepModes, TheSpringsPeriodAndNoFlip) {
    SpringParams p;
    const Linearisation<1> lin = Spring(p).linearisation();
    const StepModes m = step_modes<Rk4>(lin, 0.5);
    EXPECT_TRUE(m.time_scale_is_period);
    EXPECT_NEAR(m.time_scale_s, 2.0 * std::numbers::pi / std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(m.steps_per_time_scale, m.time_scale_s / 0.5, 1e-12);
    EXPECT_FALSE(step_modes<Verlet>(lin, 1.5).sign_flip);
    EXPECT_GT(step_modes<Verlet>(lin, 1.5).amplification_per_step, 1.0);
    // over-damped (c = 40 kg/s on 5 kg: λ = -4 ± √13 /s, both real): backward Euler's R = 1/(1 - hλ) never
    // flips; the trapezoid's (1 + hλ/2)/(1 - hλ/2) does once h·(4 + √13) > 2, h > 0.263 s.
    p.damping_kg_per_s = 40.0;
    const Linearisation<1> over = Spring(p).linearisation();
    EXPECT_FALSE(step_modes<BackwardEuler>(over, 10.0).sign_flip);
    EXPECT_FALSE(step_modes<Trapezoid>(over, 0.25).sign_flip);
    EXPECT_TRUE(step_modes<Trapezoid>(over, 0.35).sign_flip);
    EXPECT_NEAR(step_modes<Trapezoid>(over, 0.35).time_scale_s, 1.0 / (4.0 + std::sqrt(13.0)), 1e-9);
}

} // namespace
} // namespace odesim::test
