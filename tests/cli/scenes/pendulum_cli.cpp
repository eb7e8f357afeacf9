// pendulum_cli: odesim's command line (cli::run_app) with one subcommand, `pendulum`, the tests' scene that
// is not affine, wired by the same setup_run as the shipped scenes. tests/cli/wiring_test.sh runs it: the
// explicit methods run it and are compared with its closed form, the others are refused; its flags, from
// its table alone, reach --help, the man page, the completion and the bad-number walk.
#include "cli/app.hpp"
#include "cli/commands/run_command.hpp"
#include "cli/scenes/measure_loops.hpp"
#include "cli/scenes/pendulum_setup.hpp"

#include <array>

int main(int argc, char** argv) {
    using odesim::cli::Command;
    static constexpr std::array commands{
        Command{odesim::test::PendulumSetup::name, odesim::test::PendulumSetup::description,
                &odesim::cli::setup_run<odesim::test::PendulumSetup>, true},
    };
    return odesim::cli::run_app(
        {"pendulum_cli", "pendulum_cli: odesim's command line on a test scene", commands}, argc, argv);
}
