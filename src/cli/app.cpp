// odesim's command line: wires the subcommands, parses once, applies a scenario file, maps every error to
// its exit code.
#include "cli/app.hpp"

#include "cli/command.hpp"
#include "cli/config_file.hpp"
#include "cli/errors.hpp"
#include "cli/flags.hpp"
#include "cli/scenes.hpp"
#include "cli/words.hpp"
#include "io/output_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <map>
#include <span>
#include <stdexcept>
#include <string_view>

namespace odesim::cli {

namespace {

/// --config, and the exit codes, under every level's help.
std::string footer_help() {
    const std::string sections = scene_names(" or ", "[{}]");
    return fmt::format(
        "--config FILE (anywhere on the line) reads a scenario: a TOML file with a {}\n"
        "section of flag = value lines, or an installed one by name (--config cannon-drag-free).\n"
        "Flags on the command line override it.\n"
        "Exit codes: 0 success, 1 I/O failure, 2 usage or invalid input, 3 diverged, 4 unreachable target.",
        sections);
}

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

/// The deepest parsed subcommand: the command being run.
CLI::App* leaf(CLI::App* app) {
    const std::vector<CLI::App*> parsed = app->get_subcommands();
    return parsed.empty() ? app : leaf(parsed.front());
}

bool is_subcommand(std::string_view name) {
    const std::span<const Command> all = commands();
    return std::any_of(all.begin(), all.end(), [&](const Command& c) { return name == c.name; });
}

/// The subcommand the arguments name, as CLI11 will find it: the first argument that is neither an
/// option nor the value of the top level's one option with a value, --config. Empty when there is none.
std::string_view named_subcommand(int argc, const char* const* argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        if (arg == "--config") {
            ++i;
        } else if (arg.empty() || arg[0] != '-') {
            return arg;
        }
    }
    return {};
}

} // namespace

int run_odesim(int argc, const char* const* argv, const RunBounds& bounds, Declare declare) {
    CLI::App app("odesim: fixed-step ODE integrators compared on a cannon and a spring", "odesim");
    add_version_flag(app);
    app.require_subcommand(1);
    std::string config_path;
    app.add_option("--config", config_path,
                   "read flags from a scenario: a TOML file, or an installed one's name")
        ->type_name("FILE|NAME");

    // Declaring every subcommand's flags was two thirds of a default run's instructions. When the named
    // subcommand is unknown (check_words reports it), everything is declared, as the tests' Declare::all
    // does.
    const std::string_view named = named_subcommand(argc, argv);
    const bool declare_all = declare == Declare::all || (!named.empty() && !is_subcommand(named));
    std::map<std::string_view, Runner> runners;
    for (const Command& c : commands()) {
        CLI::App& sub = add_subcommand(app, c.name, c.description);
        if (declare_all || named == c.name) {
            runners.emplace(c.name, c.setup(sub));
        }
    }
    // Every level: the footer, and --config passed up to the top from wherever it is written.
    const std::string footer = footer_help();
    std::vector<CLI::App*> all{&app};
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->footer(footer);
        all[i]->fallthrough();
        for (CLI::App* sub : all[i]->get_subcommands({})) {
            all.push_back(sub);
        }
    }

    // The words first: a mistake of form gets odesim's own message, naming the command's help.
    const std::vector<std::string_view> words(argv + std::min(argc, 1), argv + argc);
    const CLI::App* command = &app;
    try {
        command = &check_words(app, words);
    } catch (const UsageError& e) {
        return fail(exit_usage, e.what());
    }
    const std::string hint = help_hint(*command);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(exit_usage, fmt::format("{} ({})", e.what(), hint));
    }

    try {
        const auto runner = runners.find(app.get_subcommands().front()->get_name());
        if (runner == runners.end()) {
            throw std::logic_error("the subcommand parsed was not declared");
        }
        if (!config_path.empty()) {
            const std::string_view section = runner->second.scenario_section();
            if (section.empty()) {
                throw UsageError(fmt::format("--config: '{}' is a scene's scenario; allowed: with a {} "
                                             "command only",
                                             config_path, scene_names(" or ")));
            }
            apply_config(*leaf(&app), section, config_path);
        }
        // After the scenario file, which may set the same flags.
        return runner->second.run(bounds);
    } catch (const UsageError& e) {
        return fail(exit_usage, fmt::format("{} ({})", e.what(), hint));
    } catch (const odesim::IoError& e) {
        return fail(exit_io, e.what());
    } catch (const std::exception& e) {
        return fail(exit_io, std::string("internal error: ") + e.what());
    }
}

} // namespace odesim::cli
