// odesim: wires the subcommands, parses once, maps every error to its exit code.
#include "cli/commands.hpp"
#include "io/output_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdio>
#include <exception>

namespace {

constexpr const char* exit_codes_help =
    "Exit codes: 0 success, 1 I/O failure, 2 usage or invalid input, 3 diverged, 4 unreachable target.";

/// One line on stderr: "odesim: error: <what>".
int fail(int code, const std::string& what) {
    std::string line = what;
    for (char& c : line) {
        c = c == '\n' ? ' ' : c;
    }
    fmt::print(stderr, "odesim: error: {}\n", line);
    return code;
}

} // namespace

int main(int argc, char** argv) {
    using namespace odesim::cli;
    CLI::App app("odesim: fixed-step ODE integrators compared on a cannon and a spring", "odesim");
    app.footer(exit_codes_help);
    add_version_flag(app);
    app.require_subcommand(1);

    CannonOptions cannon;
    SpringOptions spring;
    CLI::App* cannon_app = setup_cannon(app, cannon);
    CLI::App* spring_app = setup_spring(app, spring);
    CLI::App* methods_app = setup_methods(app);
    for (CLI::App* sub : {cannon_app, spring_app, methods_app}) {
        sub->footer(exit_codes_help);
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(exit_usage, std::string(e.what()) + " (see odesim --help)");
    }

    try {
        if (cannon_app->parsed()) {
            return run_cannon(cannon);
        }
        if (spring_app->parsed()) {
            return run_spring(spring);
        }
        return run_methods();
    } catch (const UsageError& e) {
        return fail(exit_usage, e.what());
    } catch (const odesim::IoError& e) {
        return fail(exit_io, e.what());
    } catch (const std::exception& e) {
        return fail(exit_io, e.what());
    }
}
