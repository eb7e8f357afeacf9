// odesim's command line: wires the subcommands, parses once, applies a scenario file, maps every error to
// its exit code.
#include "cli/app.hpp"

#include "cli/commands.hpp"
#include "cli/config_file.hpp"
#include "cli/validators.hpp"
#include "io/output_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <string_view>

namespace odesim::cli {

namespace {

constexpr const char* footer_help =
    "--config FILE (anywhere on the line) reads a scenario: a TOML file with a [cannon] or [spring]\n"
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

/// The deepest parsed subcommand: the command being run.
CLI::App* leaf(CLI::App* app) {
    const std::vector<CLI::App*> parsed = app->get_subcommands();
    return parsed.empty() ? app : leaf(parsed.front());
}

/// Lowers the step ceilings to the caller's bounds; refuses studies with more points than allowed.
void apply_bounds(const RunBounds& b, CannonOptions& cannon, SpringOptions& spring,
                  std::initializer_list<StudyOptions*> studies, TimingOptions& timing,
                  const RegionOptions& region, AimOptions& aim) {
    auto lower = [&](std::int64_t& max_steps) { max_steps = std::min(max_steps, b.max_steps); };
    lower(cannon.run.max_steps);
    lower(spring.run.max_steps);
    lower(aim.max_steps);
    timing.min_time_ms = std::min(timing.min_time_ms, b.max_min_time_ms);
    auto limit = [&](std::size_t n, const char* flag) {
        if (n > b.max_points) {
            throw UsageError(
                fmt::format("{}: {} points; allowed: at most {} in this bounded run", flag, n, b.max_points));
        }
    };
    for (StudyOptions* study : studies) {
        lower(study->max_steps);
        limit(study->steps({}).size(), "--dt");
    }
    if (!region.method.empty()) {
        limit(parse_linear_grid(region.re).size(), "--re");
        limit(parse_linear_grid(region.im).size(), "--im");
    }
}

/// The subcommands, in --help's order. Every run declares them all (for --help and the error messages),
/// but only the one being run gets its flags.
struct Subcommand {
    const char* name;
    const char* description;
};
constexpr std::array<Subcommand, 8> subcommands{{
    {"cannon", "fire a projectile from the origin (Y up) until it lands"},
    {"spring", "release a mass on a vertical spring (y up from the unstretched length)"},
    {"sweep", "error and cost for every (method, dt)"},
    {"order", "convergence order of each method"},
    {"timing", "time for N steps of each method"},
    {"stability", "largest stable step of each method"},
    {"aim", "find the elevation (or powder) that hits --target"},
    {"methods", "list the integration methods as CSV"},
}};

bool is_subcommand(std::string_view name) {
    return std::any_of(subcommands.begin(), subcommands.end(),
                       [&](const Subcommand& s) { return name == s.name; });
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
    app.add_option("--config", config_path, "read flags from a scenario file (TOML)");

    const std::string_view first = argc > 1 ? argv[1] : "";
    if (!first.empty() && first[0] != '-' && !is_subcommand(first)) {
        std::string allowed;
        for (const Subcommand& s : subcommands) {
            allowed += allowed.empty() ? s.name : fmt::format(", {}", s.name);
        }
        return fail(exit_usage,
                    fmt::format("'{}' is not a subcommand; allowed: {} (see odesim --help)", first, allowed));
    }
    // Declaring every subcommand's flags was two thirds of a default run's instructions. When the named
    // subcommand is unknown (CLI11 reports it), everything is declared, as the tests' Declare::all does.
    const std::string_view named = named_subcommand(argc, argv);
    const bool declare_all = declare == Declare::all || (!named.empty() && !is_subcommand(named));
    for (const Subcommand& s : subcommands) {
        add_version_flag(*app.add_subcommand(s.name, s.description));
    }
    auto declare_flags = [&](const char* name, auto&& setup) {
        if (declare_all || named == name) {
            setup(*app.get_subcommand(name));
        }
    };

    CannonOptions cannon;
    SpringOptions spring;
    StudyOptions sweep;
    StudyOptions order;
    StudyOptions timing;
    TimingOptions timing_flags;
    StudyOptions stability;
    RegionOptions region;
    AimOptions aim;
    declare_flags("cannon", [&](CLI::App& sub) { setup_cannon(sub, cannon); });
    declare_flags("spring", [&](CLI::App& sub) { setup_spring(sub, spring); });
    declare_flags("sweep", [&](CLI::App& sub) { setup_sweep(sub, sweep); });
    declare_flags("order", [&](CLI::App& sub) { setup_order(sub, order); });
    declare_flags("timing", [&](CLI::App& sub) { setup_timing(sub, timing, timing_flags); });
    declare_flags("stability", [&](CLI::App& sub) { setup_stability(sub, stability, region); });
    declare_flags("aim", [&](CLI::App& sub) { setup_aim(sub, aim); });
    // Every level: the footer, and --config passed up to the top from wherever it is written.
    std::vector<CLI::App*> all{&app};
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->footer(footer_help);
        all[i]->fallthrough();
        for (CLI::App* sub : all[i]->get_subcommands({})) {
            all.push_back(sub);
        }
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
        CLI::App* command = leaf(&app);
        if (!config_path.empty()) {
            const std::string scene = command->get_name();
            const std::string scene_of = scene == "aim" ? "cannon" : scene;
            if (scene_of != "cannon" && scene_of != "spring") {
                throw UsageError(
                    fmt::format("--config: '{}' is a scene's scenario; allowed: with a cannon or "
                                "spring command only",
                                config_path));
            }
            apply_config(*command, scene_of, config_path);
        }
        // After the scenario file, which may set the same flags.
        apply_bounds(bounds, cannon, spring, {&sweep, &order, &timing, &stability}, timing_flags, region,
                     aim);
        const std::string name = app.get_subcommands().front()->get_name();
        if (name == "cannon") {
            return run_cannon(cannon);
        }
        if (name == "spring") {
            return run_spring(spring);
        }
        if (name == "sweep") {
            return run_sweep(sweep);
        }
        if (name == "order") {
            return run_order(order);
        }
        if (name == "timing") {
            return run_timing(timing, timing_flags);
        }
        if (name == "stability") {
            return run_stability(stability, region);
        }
        if (name == "aim") {
            return run_aim(aim);
        }
        return run_methods();
    } catch (const UsageError& e) {
        return fail(exit_usage, e.what());
    } catch (const odesim::IoError& e) {
        return fail(exit_io, e.what());
    } catch (const std::exception& e) {
        return fail(exit_io, std::string("internal error: ") + e.what());
    }
}

} // namespace odesim::cli
