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
#include <cstdio>
#include <exception>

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

} // namespace

int run_odesim(int argc, const char* const* argv, const RunBounds& bounds) {
    CLI::App app("odesim: fixed-step ODE integrators compared on a cannon and a spring", "odesim");
    add_version_flag(app);
    app.require_subcommand(1);
    std::string config_path;
    app.add_option("--config", config_path, "read flags from a scenario file (TOML)");

    CannonOptions cannon;
    SpringOptions spring;
    StudyOptions sweep;
    StudyOptions order;
    StudyOptions timing;
    TimingOptions timing_flags;
    StudyOptions stability;
    RegionOptions region;
    CLI::App* cannon_app = setup_cannon(app, cannon);
    CLI::App* spring_app = setup_spring(app, spring);
    CLI::App* sweep_app = setup_sweep(app, sweep);
    CLI::App* order_app = setup_order(app, order);
    CLI::App* timing_app = setup_timing(app, timing, timing_flags);
    CLI::App* stability_app = setup_stability(app, stability, region);
    AimOptions aim;
    CLI::App* aim_app = setup_aim(app, aim);
    setup_methods(app);
    // Every level: the footer, and --config passed up to the top from wherever it is written.
    std::vector<CLI::App*> all{&app};
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i]->footer(footer_help);
        all[i]->fallthrough();
        for (CLI::App* sub : all[i]->get_subcommands({})) {
            all.push_back(sub);
        }
    }
    for (CLI::App* study : {sweep_app, order_app, timing_app, stability_app}) {
        study->require_subcommand(0, 1); // which scene: checked by the study, with a message naming it
    }

    const std::string first = argc > 1 ? argv[1] : "";
    const auto top = app.get_subcommands({});
    const bool known =
        std::any_of(top.begin(), top.end(), [&](const CLI::App* sub) { return sub->get_name() == first; });
    if (!first.empty() && first[0] != '-' && !known) {
        return fail(exit_usage,
                    fmt::format("'{}' is not a subcommand; allowed: cannon, spring, sweep, order, timing, "
                                "stability, aim, methods (see odesim --help)",
                                first));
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
        if (cannon_app->parsed()) {
            return run_cannon(cannon);
        }
        if (spring_app->parsed()) {
            return run_spring(spring);
        }
        if (sweep_app->parsed()) {
            return run_sweep(sweep);
        }
        if (order_app->parsed()) {
            return run_order(order);
        }
        if (timing_app->parsed()) {
            return run_timing(timing, timing_flags);
        }
        if (aim_app->parsed()) {
            return run_aim(aim);
        }
        if (stability_app->parsed()) {
            return run_stability(stability, region);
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
