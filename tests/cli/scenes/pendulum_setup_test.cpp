// A scene that is not affine, wired as a scene (tests/cli/scenes/pendulum_setup.hpp): the methods that solve
// with the linearisation are refused, by name; its flag table gives its summary columns. (That the explicit
// methods run it and converge at their order through the commands' own measurement: cli.wiring_*, against
// pendulum_cli, which compiles those loops.)
#include "cli/scenes/pendulum_setup.hpp"

#include "cli/base/errors.hpp"
#include "cli/base/tableau_methods.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/spring_setup.hpp"

#include <gtest/gtest.h>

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
        keys.emplace_back(key);
    }
    // A sweep's rows and a run's summary end with these (add_parameter_columns), in the table's order.
    EXPECT_EQ(keys, (std::vector<std::string>{"omega0_per_s", "theta0_rad", "duration_s"}));
    ASSERT_NE(s.find("theta0_rad"), nullptr);
    EXPECT_EQ(std::get<double>(*s.find("theta0_rad")), 0.5);
}

} // namespace
} // namespace odesim::test
