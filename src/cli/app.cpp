// odesim's command line: wires the subcommands, parses once, applies a scenario file, maps every error to
// its exit code.
#include "cli/app.hpp"

#include "cli/base/command.hpp"
#include "cli/base/errors.hpp"
#include "cli/config_file.hpp"
#include "cli/flags/flags.hpp"
#include "cli/flags/words.hpp"
#include "io/output_file.hpp"
#include "io/tableau_file.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <sys/ioctl.h>
#include <unistd.h>

namespace odesim::cli {

namespace {

/// The scenes' names (the scene commands of `spec`), each written as `each` says, joined by " or ".
std::string scene_sections(const AppSpec& spec, std::string_view each) {
    std::string out;
    for (const Command& c : spec.commands) {
        if (c.scene) {
            out += fmt::format("{}{}", out.empty() ? "" : " or ", fmt::format(fmt::runtime(each), c.name));
        }
    }
    return out;
}

/// --config, and the exit codes, under every level's help.
std::string footer_help(const AppSpec& spec) {
    return fmt::format("--config FILE (anywhere on the line) reads a scenario: a TOML file with a\n"
                       "{} section of flag = value lines, or an installed one by name\n"
                       "(--config cannon-drag-free). Flags on the command line override it.\n"
                       "Exit codes: 0 success, 1 I/O failure, 2 usage or invalid input, 3 diverged,\n"
                       "4 unreachable target.",
                       scene_sections(spec, "[{}]"));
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

/// The width --help wraps to: the terminal's, when stdout is one, else 80 columns.
std::size_t help_width() {
    winsize w{};
    if (::isatty(STDOUT_FILENO) == 1 && ::ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_col >= 40) {
        return std::min<std::size_t>(w.ws_col, 200);
    }
    return 80;
}

/// `text` wrapped into lines of at most `width` characters (a longer word stands alone), each after the first
/// indented by `indent` spaces.
std::string wrapped(const std::string& text, std::size_t width, std::size_t indent) {
    std::string out;
    std::size_t column = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) {
            end = text.size();
        }
        const std::string_view word(text.data() + start, end - start);
        if (column > 0 && column + 1 + word.size() > width) { // \x01 binds words: "in [1, 10]" stays whole
            out += "\n" + std::string(indent, ' ');
            column = 0;
        } else if (column > 0) {
            out += ' ';
            ++column;
        }
        out += word;
        column += word.size();
        start = end + 1;
    }
    std::replace(out.begin(), out.end(), '\x01', ' ');
    return out;
}

/// odesim's --help: each flag as `--mass KG  projectile mass [default: 2; in [1e-06, 1000000]]`, the value's
/// name first and what it means next, its default and what is allowed after, wrapped to the terminal.
class HelpFormatter : public CLI::Formatter {
public:
    HelpFormatter() { column_width(26); }

    std::string make_option(const CLI::Option* opt, bool is_positional) const override {
        const std::string left = "  " + make_option_name(opt, is_positional) + value_name(opt);
        const std::size_t width = help_width();
        const std::size_t column = 26;
        const std::string text = wrapped(explanation(opt), width > column + 20 ? width - column : 20, column);
        if (left.size() + 2 > column) {
            return left + "\n" + std::string(column, ' ') + text + "\n";
        }
        return left + std::string(column - left.size(), ' ') + text + "\n";
    }

    std::string make_subcommand(const CLI::App* sub) const override {
        const std::string left = "  " + sub->get_display_name(true);
        const std::size_t column = 26;
        const std::string text = wrapped(sub->get_description(), help_width() - column, column);
        if (left.size() + 2 > column) {
            return left + "\n" + std::string(column, ' ') + text + "\n";
        }
        return left + std::string(column - left.size(), ' ') + text + "\n";
    }

private:
    /// The type CLI11 shows (FLOAT, INT, TEXT, PATH) and what its validators say of it, after the ':'.
    static std::pair<std::string, std::string> type_and_check(const CLI::Option* opt) {
        const std::string type = opt->get_type_name();
        const std::size_t colon = type.find(':');
        return colon == std::string::npos ? std::pair{type, std::string()}
                                          : std::pair{type.substr(0, colon), type.substr(colon + 1)};
    }

    /// The unit the description ends with, "(kg)", when it is one word.
    static std::string unit_of(const std::string& description) {
        if (description.size() < 3 || description.back() != ')') {
            return {};
        }
        const std::size_t open = description.rfind('(');
        const std::string unit =
            open == std::string::npos ? "" : description.substr(open + 1, description.size() - open - 2);
        return unit.find(' ') == std::string::npos ? unit : "";
    }

    /// " KG", " N", " PATH", " LO:HI:N", " {low,high,both}": what the flag takes; empty for a switch.
    static std::string value_name(const CLI::Option* opt) {
        if (opt->get_type_size() == 0) {
            return {};
        }
        if (!opt->get_option_text().empty()) {
            return " " + opt->get_option_text();
        }
        const auto [type, check] = type_and_check(opt);
        std::string unit = unit_of(opt->get_description());
        if (!unit.empty()) {
            std::transform(unit.begin(), unit.end(), unit.begin(),
                           [](unsigned char c) { return std::toupper(c); });
            return " " + unit;
        }
        if (type == "FLOAT") {
            return " X";
        }
        if (type == "INT") {
            return " N";
        }
        if (type == "TEXT" && !check.empty()) {
            const std::string shape = check.substr(0, check.find(" ("));
            if (shape.starts_with("{") || (shape.size() <= 24 && shape.find(' ') == std::string::npos)) {
                return " " + shape;
            }
            return shape.starts_with("one of:") ? " NAME" : " VALUE";
        }
        return " " + type;
    }

    /// The description, then [default: D; allowed; needs and excludes].
    static std::string explanation(const CLI::Option* opt) {
        std::string text = opt->get_description();
        const std::string unit = unit_of(text);
        if (!unit.empty() && opt->get_type_size() != 0 && opt->get_option_text().empty()) {
            text = text.substr(0, text.size() - unit.size() - 2); // the unit is the value's name now
            while (!text.empty() && text.back() == ' ') {
                text.pop_back();
            }
        }
        std::vector<std::string> notes;
        if (opt->get_type_size() != 0 && !opt->get_default_str().empty()) {
            notes.push_back("default:\x01" + opt->get_default_str()); // not broken across lines
        }
        const auto [type, check] = type_and_check(opt);
        if (!check.empty()) {
            const std::size_t paren = check.find(" (");
            std::string allowed =
                type == "TEXT"
                    ? (paren == std::string::npos ? "" : check.substr(paren + 2, check.size() - paren - 3))
                    : check;
            if (type == "TEXT" && paren == std::string::npos && !check.starts_with("{") &&
                (check.size() > 24 || check.find(' ') != std::string::npos)) {
                allowed = check; // a method's names, say: too long to stand as the value's name
            }
            if (type == "TEXT" && paren != std::string::npos && !allowed.starts_with("a ")) {
                allowed.clear(); // "X,Z (m)": the unit, which the description gives
            }
            for (const char* prefix : {"a finite number ", "a whole number "}) {
                if (allowed.starts_with(prefix)) {
                    allowed =
                        (type == "TEXT" ? "each " : "") + allowed.substr(std::string_view(prefix).size());
                }
            }
            if (!allowed.empty()) {
                if (allowed.find('[') != std::string::npos || allowed.find('(') != std::string::npos) {
                    std::replace(allowed.begin(), allowed.end(), ' ', '\x01'); // an interval is not broken
                }
                notes.push_back(allowed);
            }
        }
        if (opt->get_required()) {
            notes.emplace_back("required");
        }
        for (const CLI::Option* other : opt->get_needs()) {
            notes.push_back("needs " + other->get_name());
        }
        for (const CLI::Option* other : opt->get_excludes()) {
            notes.push_back("excludes " + other->get_name());
        }
        if (!notes.empty()) {
            text += (text.empty() ? "[" : " [") + fmt::format("{}", fmt::join(notes, "; ")) + "]";
        }
        return text;
    }
};

bool is_subcommand(const AppSpec& spec, std::string_view name) {
    return std::any_of(spec.commands.begin(), spec.commands.end(),
                       [&](const Command& c) { return name == c.name; });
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

/// Declares the top level's flags and every subcommand of `spec` on `app`: the flags of the one the
/// arguments name, or of all. Returns the runners of those declared, by name.
std::map<std::string_view, Runner> declare(CLI::App& app, const AppSpec& spec, std::string& config_path,
                                           int argc, const char* const* argv, Declare which) {
    add_version_flag(app);
    app.require_subcommand(1);
    app.add_option("--config", config_path,
                   "read flags from a scenario: a TOML file, or an installed one's name")
        ->type_name("FILE|NAME");
    // Declaring every subcommand's flags was two thirds of a default run's instructions. When the named
    // subcommand is unknown (check_words reports it), everything is declared, as the tests' Declare::all
    // does.
    const std::string_view named = named_subcommand(argc, argv);
    const bool all = which == Declare::all || (!named.empty() && !is_subcommand(spec, named));
    std::map<std::string_view, Runner> runners;
    for (const Command& c : spec.commands) {
        CLI::App& sub = add_subcommand(app, c.name, c.description);
        if (all || named == c.name) {
            runners.emplace(c.name, c.setup(sub));
        }
    }
    // Every level: the formatter, the footer, and --config passed up to the top from wherever it is written.
    const std::string footer = footer_help(spec);
    std::vector<CLI::App*> levels{&app};
    const auto formatter = std::make_shared<HelpFormatter>();
    for (std::size_t i = 0; i < levels.size(); ++i) {
        levels[i]->formatter(formatter);
        levels[i]->footer(footer);
        levels[i]->fallthrough();
        for (CLI::App* sub : levels[i]->get_subcommands({})) {
            levels.push_back(sub);
        }
    }
    return runners;
}

/// Bare odesim: what there is to run, a line each.
int no_subcommand(const AppSpec& spec) {
    std::string list;
    for (const Command& c : spec.commands) {
        list += fmt::format("  {:<22}  {}\n", c.name, c.description);
    }
    fmt::print(stderr, "{}: error: a subcommand is required; allowed:\n{}(see {} --help)\n", spec.name, list,
               spec.name);
    return exit_usage;
}

/// Parses the command line: nothing when the command is to run, else the exit code of what parsing ended
/// with (help, the version, a mistake).
std::optional<int> parse(CLI::App& app, int argc, const char* const* argv, const std::string& hint) {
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
    } catch (const odesim::TableauReaderMissing& e) { // --method NAME of the library, checked as parsed
        return fail(exit_io, e.what());
    }
    return std::nullopt;
}

/// Applies the scenario file, if one was given, then runs the parsed command; every error becomes its exit
/// code, with the command's help hint for a usage error.
int run_parsed(CLI::App& app, const AppSpec& spec, const std::map<std::string_view, Runner>& runners,
               const std::string& config_path, const RunBounds& bounds, const std::string& hint) {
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
                                             config_path, scene_sections(spec, "{}")));
            }
            apply_config(*leaf(&app), section, config_path);
        }
        // After the scenario file, which may set the same flags.
        return runner->second.run(bounds);
    } catch (const UsageError& e) {
        return fail(exit_usage, fmt::format("{} ({})", e.what(), hint));
    } catch (const odesim::TableauFileError& e) { // methods --check FILE
        return fail(exit_usage, fmt::format("{} ({})", e.what(), hint));
    } catch (const odesim::IoError& e) {
        return fail(exit_io, e.what());
    } catch (const odesim::TableauReaderMissing& e) { // odesim not installed whole
        return fail(exit_io, e.what());
    } catch (const std::exception& e) {
        return fail(exit_io, std::string("internal error: ") + e.what());
    }
}

} // namespace

int run_app(const AppSpec& spec, int argc, const char* const* argv, const RunBounds& bounds, Declare which) {
    CLI::App app(std::string(spec.title), std::string(spec.name));
    std::string config_path;
    const std::map<std::string_view, Runner> runners = declare(app, spec, config_path, argc, argv, which);
    // The words first: a mistake of form gets odesim's own message, naming the command's help.
    const std::vector<std::string_view> words(argv + std::min(argc, 1), argv + argc);
    const CLI::App* command = &app;
    try {
        command = &check_words(app, words);
    } catch (const UsageError& e) {
        return fail(exit_usage, e.what());
    }
    if (argc <= 1) {
        return no_subcommand(spec);
    }
    const std::string hint = help_hint(*command);
    if (const std::optional<int> ended = parse(app, argc, argv, hint)) {
        return *ended;
    }
    return run_parsed(app, spec, runners, config_path, bounds, hint);
}

int run_odesim(int argc, const char* const* argv, const RunBounds& bounds, Declare which) {
    return run_app(
        {"odesim", "odesim: ODE integrators, fixed-step and adaptive, on a cannon and a spring", commands()},
        argc, argv, bounds, which);
}

} // namespace odesim::cli
