// A scene that is not affine, wired as a scene (tests/cli/scenes/pendulum_setup.hpp): the explicit methods
// run it through the commands' own measurement and converge to its closed form at their order; the
// methods that solve with the linearisation are refused, by name; its flag table gives its summary columns.
#include "cli/scenes/pendulum_setup.hpp"

#include "cli/base/errors.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/spring_setup.hpp"
#include "io/tableau_methods.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace odesim::test {
namespace {

std::vector<AnyMethod> every_method() {
    std::vector<AnyMethod> all = all_methods();
    for (TableauRk& t : library_tableaus()) {
        all.emplace_back(std::move(t));
    }
    return all;
}

/// The run's largest error against the closed form, measured as `odesim pendulum` measures it.
double max_error(const AnyMethod& method, double dt_s) {
    const PendulumSetup setup(PendulumSetup::Flags{});
    Comparison<Pendulum> comparison(setup.scene);
    cli::RunOutput<Pendulum> none;
    const cli::Measured m = cli::measure(setup, method, dt_s, 1'000'000, comparison, none, 0.0, 10.0);
    EXPECT_EQ(m.outcome.status, Status::completed) << info(method).name;
    EXPECT_FALSE(m.modes.known); // no linear theory on this scene
    return comparison.max_error_m();
}

TEST(PendulumScene, ExplicitMethodsConvergeAtTheirOrder) {
    int ran = 0;
    for (const AnyMethod& method : every_method()) {
        if (!runs_on<Pendulum>(method)) {
            continue;
        }
        const MethodInfo m = info(method);
        EXPECT_FALSE(m.implicit) << m.name;
        // Steps where truncation, not round-off, sets the error: larger for a higher order.
        const double dt = m.order >= 5 ? 0.05 : m.order >= 3 ? 0.02 : m.order == 2 ? 0.005 : 0.001;
        const double coarse = max_error(method, dt);
        const double fine = max_error(method, dt / 2.0);
        const double order = std::log2(coarse / fine);
        EXPECT_NEAR(order, m.order, 0.35) << m.name << ": errors " << coarse << ", " << fine;
        EXPECT_LT(fine, 1e-2) << m.name;
        ++ran;
    }
    EXPECT_GE(ran, 10); // euler, symplectic-euler, midpoint, heun, rk4 and the library's explicit tableaus
}

TEST(PendulumScene, MethodsThatNeedTheLinearisationAreRefusedByName) {
    std::string allowed;
    int refused = 0;
    for (const AnyMethod& method : every_method()) {
        const MethodInfo m = info(method);
        // Every method runs on an affine scene.
        EXPECT_TRUE(runs_on<Cannon>(method) && runs_on<Spring>(method)) << m.name;
        if (runs_on<Pendulum>(method)) {
            EXPECT_NO_THROW(cli::check_method<PendulumSetup>(method)) << m.name;
            continue;
        }
        ++refused;
        try {
            cli::check_method<PendulumSetup>(method);
            ADD_FAILURE() << m.name << " was not refused";
        } catch (const cli::UsageError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find("--method: '" + std::string(m.name) + "'"), std::string::npos) << what;
            EXPECT_NE(what.find("pendulum's acceleration is not affine"), std::string::npos) << what;
            EXPECT_NE(what.find("allowed: euler, symplectic-euler, midpoint, heun, rk4, or an explicit"),
                      std::string::npos)
                << what;
        }
    }
    // backward-euler, trapezoid, verlet and the library's implicit tableaus.
    EXPECT_GE(refused, 3 + 6);
}

TEST(PendulumScene, ItsTableGivesItsSummaryColumns) {
    PendulumSetup::Flags flags;
    flags.theta0_rad = 0.5;
    const PendulumSetup setup(flags);
    Summary s;
    cli::add_parameter_columns(s, setup);
    std::vector<std::string> keys;
    for (const auto& [key, value] : s.fields()) {
        keys.push_back(key);
    }
    // A sweep's rows and a run's summary end with these (add_parameter_columns), in the table's order.
    EXPECT_EQ(keys, (std::vector<std::string>{"omega0_per_s", "theta0_rad", "duration_s"}));
    ASSERT_NE(s.find("theta0_rad"), nullptr);
    EXPECT_EQ(std::get<double>(*s.find("theta0_rad")), 0.5);
}

} // namespace
} // namespace odesim::test
