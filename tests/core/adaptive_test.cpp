// Step-size control: the embedded estimate, the starting step by hand, and the adaptive loop on both scenes
// (tolerance against steps and error, the horizon's end, the ground impact).
#include "core/adaptive.hpp"

#include "analysis/comparison.hpp"
#include "analysis/tableau.hpp"
#include "cli/base/tableau_methods.hpp"
#include "core/ground_impact.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace odesim {
namespace {

/// The library's pairs that step adaptive: the explicit ones and the diagonally implicit (tr-bdf2).
std::vector<TableauRk> adaptive_pairs() {
    std::vector<TableauRk> pairs;
    for (TableauRk& t : library_tableaus()) {
        if (t.adaptive()) {
            pairs.push_back(std::move(t));
        }
    }
    return pairs;
}

/// The pair's estimate on one step of h from the scene's start, against the two solutions stepped apart:
/// the tableau's own fixed step (b) and its embedded method's (b̂) — for a diagonally implicit pair, its
/// stages solved one at a time against the fixed step's one folded solve of all of them.
template <class S>
void expect_estimate_is_the_difference(const TableauRk& pair, const S& scene, double h) {
    const typename S::StateType y0 = scene.initial_state();
    typename S::StateType y = y0;
    typename S::StateType err;
    pair.pair_stepper(scene).step(scene, h, y, err);
    typename S::StateType by_b = y0;
    pair.prepare(scene, h).step(scene, by_b);
    const Tableau e = embedded_tableau(pair.tableau());
    const TableauRk embedded(e, analyse(e).order);
    typename S::StateType by_b_hat = y0;
    embedded.prepare(scene, h).step(scene, by_b_hat);
    const double scale = (by_b.x - y0.x).norm() + (by_b.v - y0.v).norm();
    EXPECT_LE((y.x - by_b.x).norm() + (y.v - by_b.v).norm(), 1e-14 * scale) << pair.name();
    EXPECT_LE((err.x - (by_b.x - by_b_hat.x)).norm() + (err.v - (by_b.v - by_b_hat.v)).norm(), 1e-13 * scale)
        << pair.name();
    EXPECT_GT(err.x.norm() + err.v.norm(), 0.0) << pair.name();
}

// First-same-as-last: the library's pairs whose last row of A is b are found so, and the last stage they
// hand back is f at the state they step to, bit for bit (the stage's argument is that state).
TEST(EmbeddedPair, AFirstSameAsLastPairHandsOnFAtTheNewState) {
    std::vector<std::string> fsal;
    CannonParams cp;
    cp.drag_kg_per_s = 50.0;
    const Cannon cannon(cp);
    for (const TableauRk& pair : adaptive_pairs()) {
        const auto stepper = pair.pair_stepper(cannon);
        if (!stepper.fsal) {
            continue;
        }
        fsal.emplace_back(pair.name());
        Cannon::StateType y = cannon.initial_state();
        Cannon::StateType err;
        Cannon::StateType f1;
        stepper.step(cannon, 0.01, y, derivative(cannon, cannon.initial_state()), err, f1);
        const Cannon::StateType f = derivative(cannon, y);
        EXPECT_EQ(f1.x, f.x) << pair.name();
        EXPECT_EQ(f1.v, f.v) << pair.name();
    }
    std::sort(fsal.begin(), fsal.end());
    EXPECT_EQ(fsal, (std::vector<std::string>{"bogacki-shampine", "dopri5", "tsitouras5"}));
}

// The PI factor by hand, k = 5 (q = 4): err = 0.5, err_prev = 0.25: 0.9·0.5^(−0.17)·0.25^(0.04)
// = 0.9·1.125058·0.946058 = 0.957933; the I factor 0.9·0.5^(−0.2) = 1.033829; within the limits, and at
// most 1 after a rejection; err_prev taken at least 10⁻⁴, err at least 10⁻¹⁰.
TEST(Controller, FactorsByHand) {
    Controller c;
    c.q = 4;
    const Controller::Gains pi = c.gains();
    const double e2 = 0.25;                     // err 0.5
    const double memory = pi.memory_of(0.0625); // err_prev 0.25
    const double by_hand = 0.9 * std::pow(0.5, -0.17) * std::pow(0.25, 0.04);
    // To the accuracy of its two FixedPowers (each within 1.5·10⁻⁷ at the controllers' exponents).
    EXPECT_NEAR(pi.factor(e2, memory, false), by_hand, 3e-7 * by_hand);
    EXPECT_NEAR(pi.factor(e2, memory, false), 0.957933, 1e-6);
    c.kind = ControllerKind::i;
    const Controller::Gains i = c.gains();
    EXPECT_EQ(i.memory_of(0.0625), 0.9); // no memory
    EXPECT_NEAR(i.factor(e2, i.memory_of(0.0625), false), 1.033829, 1e-6);
    EXPECT_EQ(i.factor(e2, i.memory_of(0.0625), true), 1.0);
    EXPECT_EQ(pi.factor(1e-30, pi.safety, false), 5.0);
    EXPECT_EQ(pi.factor(1e20, pi.safety, false), 0.2);
    // err at least 10⁻¹⁰, err_prev at least 10⁻⁴.
    EXPECT_EQ(pi.factor(1e-30, memory, false), pi.factor(1e-20, memory, false));
    EXPECT_EQ(pi.memory_of(1e-18), pi.memory_of(1e-8));
    EXPECT_NEAR(pi.memory_of(1e-8), 0.9 * std::pow(1e-4, 0.04), 1.5e-7 * 0.9 * std::pow(1e-4, 0.04));
}

TEST(EmbeddedPair, TheEstimateIsTheDifferenceOfTheTwoSolutions) {
    const std::vector<TableauRk> pairs = adaptive_pairs();
    ASSERT_GE(pairs.size(), 7U);
    ASSERT_TRUE(std::any_of(pairs.begin(), pairs.end(), [](const TableauRk& p) { return p.implicit(); }));
    CannonParams cp;
    cp.drag_kg_per_s = 50.0;
    SpringParams sp;
    sp.damping_kg_per_s = 3.0;
    for (const TableauRk& pair : pairs) {
        expect_estimate_is_the_difference(pair, Cannon(cp), 0.01);
        expect_estimate_is_the_difference(pair, Spring(sp), 0.1);
    }
}

// Hand computation on y'' = −y from (1, 0), f(y0) = (0, −1), with p = 4:
//   rtol = atol = 1e-3: sc = (2e-3, 1e-3), d0 = 500/√2, d1 = 1000/√2, h0 = 0.01·d0/d1 = 0.005;
//   y1 = (1, −0.005), f(y1) − f(y0) = (−0.005, 0), d2 = (2.5/√2)/0.005 = 500/√2;
//   h1 = (0.01/max(d1, d2))^(1/5) = (0.01·√2/1000)^(1/5) = 0.10718 < 100·h0 = 0.5: the step is h1.
//   rtol = 1e-3, atol = 1e-6: sc = (1.001e-3, 1e-6), h0 = 0.01·(1/1.001e-3)/(1/1e-6) = 9.99e-6, and
//   100·h0 = 9.99e-4 < h1 = (0.01·√2/1e6)^(1/5): the step is 100·h0 = 1e-6/1.001e-3.
TEST(StartingStep, AgreesWithTheHandComputation) {
    SpringParams sp;
    sp.mass_kg = 1.0;
    sp.k_n_per_m = 1.0;
    sp.gravity_mps2 = 0.0;
    sp.y0_m = 1.0;
    const Spring spring(sp);
    EXPECT_NEAR(starting_step(spring, spring.initial_state(), 4, {1e-3, 1e-3}),
                std::pow(0.01 * std::sqrt(2.0) / 1000.0, 0.2), 1e-15);
    EXPECT_NEAR(starting_step(spring, spring.initial_state(), 4, {1e-3, 1e-6}), 1e-6 / 1.001e-3, 1e-17);
}

struct AdaptiveRun {
    Outcome outcome;
    AdaptiveStats stats;
    double max_error_m;
};

template <class S, class Event>
AdaptiveRun run_pair(const TableauRk& pair, const S& scene, double rtol, const Horizon& horizon,
                     const Event& event, ControllerKind controller = ControllerKind::pi) {
    const TableauAnalysis a = analyse(pair.tableau());
    AdaptivePlan plan;
    plan.tol = {rtol, rtol * 1e-3};
    plan.controller.kind = controller;
    plan.controller.q = std::min(a.order, a.embedded->order);
    plan.order = a.order;
    Comparison<S> cmp(scene);
    AdaptiveRun r;
    r.outcome = integrate_adaptive(scene, pair.pair_stepper(scene), pair.stages(), plan, horizon, event, cmp,
                                   r.stats);
    r.max_error_m = cmp.max_error_m();
    return r;
}

TEST(Adaptive, TighterToleranceTakesMoreStepsForLessError) {
    SpringParams sp;
    sp.damping_kg_per_s = 1.0;
    const Spring spring(sp);
    Horizon h;
    h.t_end_s = 20.0;
    for (const TableauRk& pair : adaptive_pairs()) {
        for (const ControllerKind c : {ControllerKind::i, ControllerKind::pi}) {
            const AdaptiveRun loose = run_pair(pair, spring, 1e-4, h, NoEvent{}, c);
            const AdaptiveRun tight = run_pair(pair, spring, 1e-7, h, NoEvent{}, c);
            EXPECT_EQ(loose.outcome.status, Status::completed) << pair.name();
            EXPECT_EQ(tight.outcome.t_end_s, 20.0) << pair.name(); // the last step ends on t_end
            EXPECT_GT(tight.stats.accepted, loose.stats.accepted) << pair.name();
            EXPECT_LT(tight.stats.dt_mean_s(), loose.stats.dt_mean_s()) << pair.name();
            EXPECT_LT(tight.max_error_m, loose.max_error_m) << pair.name();
            // The starting step's two, f at the start, stages − 1 for every step tried (a rejected step
            // keeps its first stage), and f at each accepted state but the last unless the pair hands it
            // on from its last stage.
            const std::int64_t first_stages = pair.pair_stepper(spring).fsal ? 1 : tight.stats.accepted;
            EXPECT_EQ(tight.outcome.rhs_evals,
                      2 + first_stages + (tight.stats.accepted + tight.stats.rejected) * (pair.stages() - 1))
                << pair.name();
        }
    }
}

TEST(Adaptive, AFlightLandsInsideTheAcceptedStep) {
    CannonParams cp;
    cp.drag_kg_per_s = 5.0;
    const Cannon cannon(cp);
    const TableauRk dopri5 = *library_tableau("dopri5");
    const AdaptiveRun r = run_pair(dopri5, cannon, 1e-8, Horizon{}, GroundImpact{});
    EXPECT_EQ(r.outcome.status, Status::landed);
    EXPECT_NEAR(r.outcome.t_end_s, cannon.exact_impact_time_s(), 1e-6);
    EXPECT_LT(r.max_error_m, 1e-5);
}

TEST(Adaptive, AStepBelowTheMinimumFailsTheRun) {
    const Spring spring{SpringParams{}};
    Horizon h;
    h.t_end_s = 20.0;
    const TableauRk pair = *library_tableau("heun-euler");
    AdaptivePlan plan;
    plan.tol = {1e-12, 1e-15};
    plan.controller.q = 1;
    plan.order = 2;
    plan.dt_min_s = 1e-3; // heun-euler at 1e-12 needs far smaller steps
    Comparison<Spring> cmp(spring);
    AdaptiveStats stats;
    const Outcome o = integrate_adaptive(spring, pair.pair_stepper<Spring>(), pair.stages(), plan, h,
                                         NoEvent{}, cmp, stats);
    EXPECT_EQ(o.status, Status::diverged);
    EXPECT_TRUE(stats.step_too_small);
    EXPECT_LT(o.t_end_s, 20.0);
}

// A pair of a shape the library has none of steps through the loop whose stage count is read at run time
// (PairStepper::with_shape): bogacki-shampine with a fifth stage of zeros (five stages, not first-same-
// as-last) gives the library's four-stage, first-same-as-last pair's estimate, and an adaptive run of
// the same steps to the same end, to round-off (the last stage's argument is the new state in one,
// y + h·Σ b_i·k_i summed apart in the other).
TEST(EmbeddedPair, APairOfAnotherShapeStepsAsTheSamePairInALibraryShape) {
    const std::vector<TableauRk> pairs = adaptive_pairs();
    const auto bs = std::find_if(pairs.begin(), pairs.end(),
                                 [](const TableauRk& p) { return p.name() == "bogacki-shampine"; });
    ASSERT_NE(bs, pairs.end());
    const Tableau& t = bs->tableau();
    Tableau padded = t;
    padded.name = "bogacki-shampine-padded";
    padded.a = Eigen::MatrixXd::Zero(5, 5);
    padded.a.topLeftCorner(4, 4) = t.a;
    padded.b = Eigen::VectorXd::Zero(5);
    padded.b.head(4) = t.b;
    padded.b_hat = Eigen::VectorXd::Zero(5);
    padded.b_hat.head(4) = t.b_hat;
    padded.c = Eigen::VectorXd::Zero(5);
    padded.c.head(4) = t.c;
    const TableauRk other(padded, bs->order());
    ASSERT_FALSE(TableauRk::first_same_as_last(padded));
    CannonParams cp;
    cp.drag_kg_per_s = 50.0;
    const Cannon cannon(cp);
    Cannon::StateType y_lib = cannon.initial_state();
    Cannon::StateType y_other = y_lib;
    Cannon::StateType err_lib;
    Cannon::StateType err_other;
    bs->pair_stepper(cannon).step(cannon, 0.01, y_lib, err_lib);
    other.pair_stepper(cannon).step(cannon, 0.01, y_other, err_other);
    const double scale = y_lib.v.norm();
    EXPECT_LE((y_other.x - y_lib.x).norm() + (y_other.v - y_lib.v).norm(), 1e-14 * scale);
    EXPECT_LE((err_other.x - err_lib.x).norm() + (err_other.v - err_lib.v).norm(), 1e-14 * scale);
    EXPECT_GT(err_lib.v.norm(), 0.0);
    Horizon open;
    const AdaptiveRun lib = run_pair(*bs, cannon, 1e-6, open, GroundImpact{});
    const AdaptiveRun run = run_pair(other, cannon, 1e-6, open, GroundImpact{});
    EXPECT_EQ(run.outcome.status, Status::landed);
    EXPECT_EQ(run.stats.accepted, lib.stats.accepted);
    EXPECT_EQ(run.stats.rejected, lib.stats.rejected);
    EXPECT_NEAR(run.outcome.t_end_s, lib.outcome.t_end_s, 1e-12 * lib.outcome.t_end_s);
    EXPECT_NEAR(run.max_error_m, lib.max_error_m, 1e-6 * lib.max_error_m);
}

} // namespace
} // namespace odesim
