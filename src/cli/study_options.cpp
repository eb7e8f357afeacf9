// What the studies share.
#include "cli/study_options.hpp"

#include "cli/commands.hpp"
#include "cli/run_options.hpp"
#include "cli/validators.hpp"
#include "io/output_file.hpp"

#include <fmt/format.h>

namespace odesim::cli {

std::vector<std::string> StudyOptions::method_names() const {
    return parse_method_list(methods);
}

std::vector<double> StudyOptions::steps(const std::vector<double>& fallback) const {
    if (!dt_list.empty()) {
        return parse_dt_list(dt_list);
    }
    if (!dt_range.empty()) {
        return parse_dt_range(dt_range);
    }
    return fallback;
}

void add_study(CLI::App& study, StudyOptions& opt, StudyFlags flags,
               const std::function<void(CLI::App&)>& configure) {
    study.require_subcommand(0, 1); // which scene: checked by the study, with a message naming it
    for (const char* scene : {"cannon", "spring"}) {
        CLI::App* app =
            study.add_subcommand(scene, fmt::format("{} of the {}", study.get_description(), scene));
        add_version_flag(*app);
        app->fallthrough();
        if (std::string(scene) == "cannon") {
            add_cannon_flags(*app, opt.cannon);
            opt.cannon_app = app;
        } else {
            add_spring_flags(*app, opt.spring);
            opt.spring_app = app;
        }
        if (flags.methods) {
            app->add_option("--methods", opt.methods, "all, or a comma-separated list of methods")
                ->check(method_list())
                ->capture_default_str();
        }
        if (flags.dt) {
            CLI::Option* list =
                app->add_option("--dt", opt.dt_list, "comma-separated steps (s)")->check(dt_list());
            CLI::Option* range =
                app->add_option("--dt-range", opt.dt_range, "LO:HI:N, N steps log-spaced (s)")
                    ->check(dt_range());
            list->excludes(range);
        }
        app->add_option("-o,--output", opt.output_path, "CSV path; - is stdout")->capture_default_str();
        app->add_option("--max-steps", opt.max_steps, "refuse runs longer than this many steps")
            ->check(integer_at_least(1))
            ->capture_default_str();
        if (configure) {
            configure(*app);
        }
    }
}

void write_table(const std::vector<Summary>& rows, const std::string& output_path) {
    OutputFile out(output_path);
    const std::string text = to_csv_table(rows);
    out.write(text.data(), text.size());
    out.commit();
}

void copy_field(Summary& to, const Summary& from, const std::string& key) {
    const SummaryValue* v = from.find(key);
    to.add(key, v != nullptr ? *v : SummaryValue{});
}

} // namespace odesim::cli
