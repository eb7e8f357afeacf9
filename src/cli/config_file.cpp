// Scenario files applied to the command being run.
#include "cli/config_file.hpp"

#include "cli/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

namespace odesim::cli {

namespace {
bool printable(std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u != 0x7f;
    });
}
} // namespace

void apply_config(CLI::App& command, std::string_view scene, const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw UsageError(
            fmt::format("--config: '{}' cannot be read; allowed: the path of a scenario file", path));
    }
    std::vector<CLI::ConfigItem> items;
    try {
        items = CLI::ConfigTOML().from_file(path);
    } catch (const CLI::Error&) {
        throw UsageError(
            fmt::format("--config: '{}' cannot be read; allowed: the path of a scenario file", path));
    }
    const std::string not_scenario = fmt::format(
        "--config: '{}' is not a scenario file; allowed: TOML with one [cannon] or [spring] section "
        "of flag = value lines",
        path);
    bool has_section = false; // an empty file, or one of comments only, is not a scenario
    for (const CLI::ConfigItem& item : items) {
        has_section = has_section || (item.parents.size() == 1 && item.parents.front() == scene);
        if (item.name == "++" || item.name == "--") {
            continue; // CLI11's markers where a section opens and closes
        }
        if (!printable(item.name) || std::any_of(item.parents.begin(), item.parents.end(),
                                                 [](const std::string& p) { return !printable(p); })) {
            throw UsageError(not_scenario);
        }
        const std::string key = item.fullname();
        if (item.parents.empty()) {
            throw UsageError(
                fmt::format("--config: key '{}' in '{}' is outside a section; allowed: flags under a "
                            "[{}] section",
                            key, path, scene));
        }
        if (item.parents.size() != 1 || item.parents.front() != scene) {
            throw UsageError(
                fmt::format("--config: '{}' sets [{}] keys ('{}'); allowed: a [{}] section for this "
                            "command",
                            path, item.parents.front(), key, scene));
        }
        CLI::Option* opt = command.get_option_no_throw("--" + item.name);
        if (opt == nullptr || item.name == "help" || item.name == "version") {
            throw UsageError(fmt::format("--config: unknown key '{}' in '{}'; allowed: the long flags of "
                                         "odesim {}, without the dashes",
                                         key, path, command.get_name()));
        }
        if (opt->count() > 0) {
            continue; // given on the command line, which wins
        }
        try {
            opt->add_result(item.inputs);
            opt->run_callback();
        } catch (const CLI::Error& e) {
            throw UsageError(fmt::format("--config: '{}': {}", path, e.what()));
        }
    }
    if (!has_section) {
        throw UsageError(fmt::format("--config: '{}' has no [{}] section; allowed: a scenario file with a "
                                     "[{}] section of flag = value lines",
                                     path, scene, scene));
    }
    // A flag that means nothing without another (--hit-radius without --target), set by the file: CLI11
    // checked the command line only.
    for (const CLI::Option* opt : command.get_options()) {
        for (const CLI::Option* needed : opt->get_needs()) {
            if (opt->count() > 0 && needed->count() == 0) {
                throw UsageError(fmt::format("--config: '{}' sets {} without {}; allowed: {} with {} (in the "
                                             "file or on the command line)",
                                             path, opt->get_name(), needed->get_name(), opt->get_name(),
                                             needed->get_name()));
            }
        }
    }
}

} // namespace odesim::cli
