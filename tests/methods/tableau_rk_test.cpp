// The tableau method: the built-in Runge–Kutta methods, given as their tableaus (and as tableau files, in
// tableaus/), reproduce the built-ins' trajectories to 10⁻¹³ relative on both scenes, explicit and
// implicit (the implicit stages solved once per run, folded into one matrix), with and without a shortened
// last step; its R(z) is the tableau's.
#include "methods/tableau_rk.hpp"

#include "cli/base/tableau_methods.hpp"
#include "scenes/pendulum.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace odesim::test {
namespace {

/// Every state of a run.
template <int D>
struct Track {
    std::vector<State<D>> states;
    void operator()(std::int64_t, double, const State<D>& s) { states.push_back(s); }
    void finish(std::int64_t, double, const State<D>&) {}
};

/// The largest difference between two runs' states, relative to the largest |state| of the first.
template <int D>
double relative_difference(const Track<D>& a, const Track<D>& b) {
    EXPECT_EQ(a.states.size(), b.states.size());
    double diff = 0.0;
    double scale = 0.0;
    for (std::size_t i = 0; i < std::min(a.states.size(), b.states.size()); ++i) {
        diff = std::max({diff, (a.states[i].x - b.states[i].x).cwiseAbs().maxCoeff(),
                         (a.states[i].v - b.states[i].v).cwiseAbs().maxCoeff()});
        scale = std::max({scale, a.states[i].x.cwiseAbs().maxCoeff(), a.states[i].v.cwiseAbs().maxCoeff()});
    }
    return diff / scale;
}

/// `tableau` runs as the built-in M does, to 10⁻¹³ relative: the cannon with drag to its landing, and the
/// damped spring over a horizon that leaves a shortened last step (with its own factor, when implicit).
template <class M>
void expect_runs_like_the_builtin(const TableauRk& tableau) {
    CannonParams cp;
    cp.drag_kg_per_s = 50.0;
    const Cannon cannon(cp);
    Track<3> builtin_cannon, tableau_cannon;
    const Outcome a = integrate<M>(cannon, 1e-3, Horizon{}, GroundImpact{}, builtin_cannon);
    const Outcome b = integrate(tableau, cannon, 1e-3, Horizon{}, GroundImpact{}, tableau_cannon);
    EXPECT_EQ(a.status, Status::landed);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.rhs_evals, a.rhs_evals);
    EXPECT_LE(relative_difference(builtin_cannon, tableau_cannon), 1e-13) << M::name << " on the cannon";

    SpringParams sp;
    sp.damping_kg_per_s = 3.0;
    const Spring spring(sp);
    Horizon h;
    h.t_end_s = 10.0; // 10/0.003 is not whole
    Track<1> builtin_spring, tableau_spring;
    integrate<M>(spring, 3e-3, h, NoEvent{}, builtin_spring);
    integrate(tableau, spring, 3e-3, h, NoEvent{}, tableau_spring);
    EXPECT_LE(relative_difference(builtin_spring, tableau_spring), 1e-13) << M::name << " on the spring";
}

template <class M>
class TableauOfBuiltin : public ::testing::Test {};
TYPED_TEST_SUITE(TableauOfBuiltin, AllMethods);

TYPED_TEST(TableauOfBuiltin, ReproducesTheBuiltinsTrajectory) {
    using M = TypeParam;
    if constexpr (HasTableau<M>) {
        expect_runs_like_the_builtin<M>(TableauRk(M::tableau(), M::order));
    }
}

// Each built-in Runge–Kutta method written as a user writes a tableau file (tests/methods/tableaus/NAME.toml,
// coefficients as arithmetic), read through the CLI's path: the same runs as the built-in.
TYPED_TEST(TableauOfBuiltin, ReproducedFromItsTableauFile) {
    using M = TypeParam;
    if constexpr (HasTableau<M>) {
        const std::string path = std::string(ODESIM_TEST_TABLEAUS "/") + std::string(M::name) + ".toml";
        ASSERT_TRUE(std::filesystem::is_regular_file(path))
            << "no tableau file " << path << " for " << M::name;
        const TableauRk file = load_tableau(path);
        EXPECT_EQ(file.tableau().name, M::name);
        EXPECT_EQ(file.name(), std::string(M::name) + " (" + path + ")");
        EXPECT_EQ(file.order(), M::order);
        EXPECT_EQ(file.implicit(), M::implicit);
        expect_runs_like_the_builtin<M>(file);
    }
}

TYPED_TEST(TableauOfBuiltin, ItsStabilityFunctionIsTheMethods) {
    using M = TypeParam;
    if constexpr (HasTableau<M>) {
        const TableauRk tableau(M::tableau(), M::order);
        EXPECT_EQ(tableau.stages(), M::stages);
        EXPECT_EQ(tableau.implicit(), M::implicit);
        for (const std::complex<double> z : {std::complex<double>(-0.7, 0.0), {-2.0, 1.5}, {0.3, -0.4}}) {
            EXPECT_NEAR(std::abs(tableau.stability(z) - M::stability(z)), 0.0, 1e-14) << M::name << " " << z;
        }
    }
}

// Compensation changes only the rounding: at a step where truncation dominates the two runs agree.
TEST(TableauRk, CompensatedSummationKeepsTheMethod) {
    const Spring spring{SpringParams{}};
    for (const TableauRk& t : {TableauRk(Rk4::tableau(), 4), TableauRk(Trapezoid::tableau(), 2)}) {
        Horizon h;
        h.t_end_s = 20.0;
        const double plain = test::max_error(AnyMethod{t}, spring, 0.01, h);
        const double compensated = test::max_error(AnyMethod{t.with_compensation()}, spring, 0.01, h);
        EXPECT_NEAR(compensated, plain, 1e-6 * plain) << t.name();
    }
}

TEST(TableauRk, AnExplicitTableauRunsOnANonAffineScene) {
    const TableauRk rk4(Rk4::tableau(), 4);
    const Pendulum pendulum{};
    Horizon h;
    h.t_end_s = 5.0;
    Track<1> builtin, tableau;
    integrate<Rk4>(pendulum, 0.01, h, NoEvent{}, builtin);
    integrate(rk4, pendulum, 0.01, h, NoEvent{}, tableau);
    EXPECT_LE(relative_difference(builtin, tableau), 1e-13);
}

TEST(TableauRk, AnImplicitTableauOnANonAffineSceneIsRefused) {
    const TableauRk trapezoid(Trapezoid::tableau(), 2);
    const Pendulum pendulum{};
    EXPECT_THROW((void)trapezoid.prepare(pendulum, 0.01), std::logic_error);
}

} // namespace
} // namespace odesim::test
