// odesim: wires the subcommands, parses once, maps every error to its exit code.
#include "cli/commands.hpp"
#include "io/output_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <exception>

namespace {

constexpr const char* footer_help =
    "--config FILE (before or after the subcommand) reads a scenario: a TOML file with a [cannon] or "
    "[spring]\n"
    "section of flag = value lines, e.g. scenarios/cannon-drag-free.toml; flags on the command line override "
    "it.\n"
    "Exit codes: 0 success, 1 I/O failure, 2 usage or invalid input, 3 diverged, 4 unreachable target.";

/// One line on stderr: "odesim: error: <what>", control characters (from a file or an argument) shown as '?'.
int fail(int code, const std::string& what) {
    std::string line = what;
    for (char& c : line) {
        const auto u = static_cast<unsigned char>(c);
        c = u < 0x20 || u == 0x7f ? '?' : c;
    }
    fmt::print(stderr, "odesim: error: {}\n", line);
    return code;
}

/// The --config file named on the command line, or "".
std::string config_path(const CLI::App& app) {
    const CLI::Option* opt = app.get_config_ptr();
    return opt != nullptr && opt->count() > 0 ? opt->as<std::string>() : std::string();
}

/// CLI11 reports a key it could not place as "INI was not able to parse KEY"; say what is allowed.
std::string config_error(const CLI::ConfigError& e, const CLI::App& app) {
    const std::string prefix = "INI was not able to parse ";
    const std::string what = e.what();
    if (what.rfind(prefix, 0) != 0) {
        return "--config: " + what;
    }
    const std::string key = what.substr(prefix.size());
    const bool text = std::all_of(key.begin(), key.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u != 0x7f;
    });
    if (key.empty() || !text) {
        return fmt::format(
            "--config: '{}' is not a scenario file; allowed: TOML with one [cannon] or [spring] "
            "section of flag = value lines",
            config_path(app));
    }
    return fmt::format("--config: unknown key '{}' in '{}'; allowed: the long flags of the scene's section, "
                       "e.g. [cannon] drag = 0 (see odesim cannon --help)",
                       key, config_path(app));
}

/// True when a config file set any option of `sub`.
bool has_values(const CLI::App& sub) {
    for (const CLI::Option* opt : sub.get_options()) {
        if (opt->count() > 0) {
            return true;
        }
    }
    return false;
}

} // namespace

int main(int argc, char** argv) {
    using namespace odesim::cli;
    CLI::App app("odesim: fixed-step ODE integrators compared on a cannon and a spring", "odesim");
    app.footer(footer_help);
    add_version_flag(app);
    app.require_subcommand(1);
    app.set_config("--config", "",
                   "read flags from a scenario file (TOML, one [cannon] or [spring] section); "
                   "flags on the command line override it");
    app.allow_config_extras(false);

    CannonOptions cannon;
    SpringOptions spring;
    CLI::App* cannon_app = setup_cannon(app, cannon);
    CLI::App* spring_app = setup_spring(app, spring);
    CLI::App* methods_app = setup_methods(app);
    for (CLI::App* sub : {cannon_app, spring_app, methods_app}) {
        sub->footer(footer_help);
        sub->fallthrough(); // --config after the subcommand
    }

    const std::string first = argc > 1 ? argv[1] : "";
    if (!first.empty() && first[0] != '-' && first != "cannon" && first != "spring" && first != "methods") {
        return fail(exit_usage,
                    fmt::format("'{}' is not a subcommand; allowed: cannon, spring, methods (see odesim "
                                "--help)",
                                argv[1]));
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ConfigError& e) {
        return fail(exit_usage, config_error(e, app));
    } catch (const CLI::FileError&) {
        return fail(exit_usage,
                    fmt::format("--config: '{}' cannot be read; allowed: the path of a scenario file",
                                config_path(app)));
    } catch (const CLI::ParseError& e) {
        return fail(exit_usage, std::string(e.what()) + " (see odesim --help)");
    }

    for (const CLI::App* sub : {cannon_app, spring_app, methods_app}) {
        if (!sub->parsed() && has_values(*sub)) {
            return fail(exit_usage, fmt::format("--config: '{}' sets [{}] flags; allowed: a scenario of the "
                                                "subcommand being run",
                                                config_path(app), sub->get_name()));
        }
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
