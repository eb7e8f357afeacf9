// The kinds of flag odesim declares, on CLI11: each with its validator and its default shown in --help.
#include "cli/flags/flags.hpp"

#include "cli/base/command.hpp"
#include "cli/flags/validators.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>

namespace odesim::cli {

namespace {
/// A check as CLI11 runs it while parsing.
CLI::Validator validator(Check check) {
    return CLI::Validator(std::move(check.problem), std::move(check.description));
}
} // namespace

CLI::App& add_subcommand(CLI::App& parent, std::string_view name, std::string_view description) {
    CLI::App& sub = *parent.add_subcommand(std::string(name), std::string(description));
    add_version_flag(sub);
    sub.fallthrough();
    return sub;
}

void at_most_one_subcommand(CLI::App& app) {
    app.require_subcommand(0, 1);
}

std::string description(const CLI::App& app) {
    return app.get_description();
}

bool given(const CLI::App& app) {
    return app.parsed();
}

void add_version_flag(CLI::App& app) {
    app.set_version_flag("--version", version_text());
}

void add_number(CLI::App& app, std::string_view name, double& into, const std::string& help,
                Interval allowed) {
    app.add_option(std::string(name), into, help)
        ->check(validator(number_in(allowed)))
        ->capture_default_str();
}

void add_optional_number(CLI::App& app, std::string_view name, std::optional<double>& into,
                         const std::string& help, Interval allowed) {
    app.add_option(std::string(name), into, help)->type_name("FLOAT")->check(validator(number_in(allowed)));
}

void add_whole(CLI::App& app, std::string_view name, std::int64_t& into, const std::string& help,
               long long min, long long max) {
    app.add_option(std::string(name), into, help)
        ->check(validator(integer_at_least(min, max)))
        ->capture_default_str();
}

void add_path(CLI::App& app, std::string_view names, std::string& into, const std::string& help) {
    app.add_option(std::string(names), into, help)->type_name("PATH")->capture_default_str();
}

void add_summary_path(CLI::App& app, std::string_view name, std::string& into, const std::string& help) {
    app.add_option(std::string(name), into, help)->check(validator(summary_path()));
}

void add_choice(CLI::App& app, std::string_view name, std::string& into, const std::string& help,
                std::initializer_list<std::string> choices) {
    app.add_option(std::string(name), into, help)->check(CLI::IsMember(choices))->capture_default_str();
}

void add_switch(CLI::App& app, std::string_view names, bool& into, const std::string& help) {
    app.add_flag(std::string(names), into, help);
}

namespace {
/// A flag whose validator parses its text once and stores the value (validators.hpp).
CLI::Option* add_parsed(CLI::App& app, std::string_view name, const std::string& help, Check parse_into) {
    return app.add_option(std::string(name), CLI::callback_t{}, help)
        ->type_name("TEXT")
        ->check(validator(std::move(parse_into)));
}
} // namespace

void add_method(CLI::App& app, AnyMethod& into, const std::string& help) {
    add_parsed(app, "--method", help, method_name(into))->default_str(std::string(info(into).name));
}

void add_optional_method(CLI::App& app, std::string_view name, std::optional<AnyMethod>& into,
                         const std::string& help) {
    add_parsed(app, name, help, optional_method_name(into));
}

void add_methods(CLI::App& app, std::vector<AnyMethod>& into) {
    CLI::Option* list = add_parsed(app, "--methods",
                                   "all, or a comma-separated list of methods (odesim methods "
                                   "lists them)",
                                   method_list(into))
                            ->default_str("all");
    CLI::Option* one =
        add_parsed(app, "--method", "one method: the same as --methods NAME", method_as_list(into));
    list->excludes(one);
}

void add_steps(CLI::App& app, std::vector<double>& into, const std::string& default_text) {
    CLI::Option* list =
        add_parsed(app, "--dt", "comma-separated steps (s), in the order the rows follow", dt_list(into))
            ->default_str(default_text);
    CLI::Option* range = add_parsed(app, "--dt-range", "LO:HI:N, N steps log-spaced (s)", dt_range(into));
    list->excludes(range);
}

void add_point(CLI::App& app, std::string_view name, std::optional<PointXz>& into, const std::string& help) {
    add_parsed(app, name, help, point_xz(into));
}

void hide(CLI::App& app, std::string_view name) {
    app.get_option(std::string(name))->group("");
}

void hide_if_declared(CLI::App& app, std::string_view name) {
    if (CLI::Option* opt = app.get_option_no_throw(std::string(name))) {
        opt->group("");
    }
}

void needs(CLI::App& app, std::string_view name, std::string_view other) {
    app.get_option(std::string(name))->needs(app.get_option(std::string(other)));
}

void require(CLI::App& app, std::string_view name) {
    app.get_option(std::string(name))->required();
}

void add_method_with_stability_function(CLI::App& app, std::string_view name, std::optional<AnyMethod>& into,
                                        const std::string& help) {
    add_parsed(app, name, help, method_with_stability_function(into));
}

void add_grid(CLI::App& app, std::string_view name, std::vector<double>& into, const std::string& help,
              const char* default_text) {
    add_parsed(app, name, help, linear_grid(into))->default_str(default_text);
}

void add_values(CLI::App& app, std::string_view name, std::vector<double>& into, const std::string& help,
                Interval allowed, const std::string& default_text) {
    add_parsed(app, name, help, value_list(allowed, into))->default_str(default_text);
}

void add_warn_above(CLI::App& app, double& into) {
    add_number(
        app, "--warn-above", into,
        "flag a run whose error exceeds this percentage of the motion's scale (warning column, stderr)",
        between(0.0, 1e6, true));
}

void add_tolerances(CLI::App& app, std::vector<double>& into, double& atol, std::string& controller,
                    bool& control_given) {
    CLI::Option* list = add_parsed(app, "--rtol",
                                   "comma-separated relative tolerances: each explicit or diagonally "
                                   "implicit embedded pair also runs adaptive at each (with --methods all, "
                                   "the library's explicit pairs)",
                                   tolerance_list(into));
    CLI::Option* range =
        add_parsed(app, "--tol-range", "LO:HI:N, N tolerances log-spaced, as --rtol", tolerance_range(into));
    list->excludes(range);
    add_number(app, "--atol", atol, "with --rtol or --tol-range: the absolute tolerance (m, m/s)",
               between(0.0, 1e6));
    add_choice(app, "--controller", controller, "with --rtol or --tol-range: step-size controller",
               {"i", "pi"});
    for (const char* flag : {"--atol", "--controller"}) {
        app.get_option(flag)->each([&control_given](const std::string&) { control_given = true; });
    }
}

void add_jobs(CLI::App& app, std::int64_t& into) {
    app.add_option("--jobs", into, "threads that run the points (the output is the same for every N)")
        ->check(validator(integer_at_least(1, 4096)))
        ->default_str("all cores");
}

void add_chunk(CLI::App& app, std::array<std::int64_t, 2>& into) {
    add_parsed(app, "--chunk",
               "write only the K-th of N consecutive parts of the grid's rows, with the header (the N parts "
               "concatenated, headers but the first dropped, are the whole sweep)",
               chunk_of(into))
        ->default_str("1/1");
}

std::vector<std::string> given_in_order(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* opt : app.parse_order()) {
        // the long name, with its dashes (get_name() is empty for a flag hidden from --help)
        const std::string name =
            opt->get_lnames().empty() ? opt->get_name() : "--" + opt->get_lnames().front();
        if (std::find(names.begin(), names.end(), name) == names.end()) {
            names.push_back(name);
        }
    }
    return names;
}

} // namespace odesim::cli
