// Scenario files applied to the command being run.
#include "cli/config_file.hpp"

#include "cli/base/errors.hpp"
#include "cli/scenes/scenes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <set>

namespace odesim::cli {

namespace {
bool printable(std::string_view s) {
    return std::all_of(s.begin(), s.end(), [](char c) {
        const auto u = static_cast<unsigned char>(c);
        return u >= 0x20 && u != 0x7f;
    });
}
/// A bare name stands for an installed scenario: no folder, no extension.
bool is_scenario_name(std::string_view value) {
    return !value.empty() && value.find('/') == std::string_view::npos && !value.ends_with(".toml");
}

/// The path of the scenario `value` names: `value` itself when it is a path, else NAME.toml in the first
/// of scenario_folders() that has it. Throws UsageError, listing the names there are, when none has it.
std::string scenario_path(const std::string& value) {
    if (!is_scenario_name(value)) {
        return value;
    }
    std::set<std::string> names;
    std::error_code ec;
    for (const std::filesystem::path& folder : scenario_folders()) {
        const std::filesystem::path file = folder / (value + ".toml");
        if (std::filesystem::is_regular_file(file, ec)) {
            return file.string();
        }
        for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
            if (entry.path().extension() == ".toml") {
                names.insert(entry.path().stem().string());
            }
        }
    }
    if (names.empty()) {
        throw UsageError(fmt::format("--config: no scenario named '{}' (none is installed beside this "
                                     "odesim); allowed: the path of a scenario file",
                                     value));
    }
    std::string list;
    for (const std::string& name : names) {
        list += (list.empty() ? "" : ", ") + name;
    }
    throw UsageError(fmt::format("--config: no scenario named '{}'; allowed: {}, or the path of a "
                                 "scenario file",
                                 value, list));
}
} // namespace

std::vector<std::filesystem::path> scenario_folders() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return {};
    }
    const std::filesystem::path bin = exe.parent_path();
    std::vector<std::filesystem::path> folders;
    for (const std::filesystem::path& folder : {bin / ODESIM_SCENARIOS_FROM_BIN, bin / "scenarios"}) {
        if (std::filesystem::is_directory(folder, ec)) {
            folders.push_back(folder.lexically_normal());
        }
    }
    return folders;
}

namespace {

/// The TOML items of the scenario at `path`, or refused when it cannot be read.
std::vector<CLI::ConfigItem> read_items(const std::string& path) {
    std::error_code ec;
    const std::string unreadable =
        fmt::format("--config: '{}' cannot be read; allowed: the path of a scenario file", path);
    if (!std::filesystem::is_regular_file(path, ec)) {
        throw UsageError(unreadable);
    }
    try {
        return CLI::ConfigTOML().from_file(path);
    } catch (const CLI::Error&) {
        throw UsageError(unreadable);
    }
}

/// One `flag = value` line of the scene's section, applied to `command` unless the command line gave it.
/// Refused when it is outside that section or not a long flag of the command.
void apply_item(CLI::App& command, std::string_view scene, const std::string& path,
                const CLI::ConfigItem& item) {
    const std::string not_scenario = fmt::format(
        "--config: '{}' is not a scenario file; allowed: TOML with one {} section of flag = value lines",
        path, scene_names(" or ", "[{}]"));
    if (!printable(item.name) || std::any_of(item.parents.begin(), item.parents.end(),
                                             [](const std::string& p) { return !printable(p); })) {
        throw UsageError(not_scenario);
    }
    const std::string key = item.fullname();
    if (item.parents.empty()) {
        throw UsageError(fmt::format(
            "--config: key '{}' in '{}' is outside a section; allowed: flags under a [{}] section", key, path,
            scene));
    }
    if (item.parents.size() != 1 || item.parents.front() != scene) {
        throw UsageError(
            fmt::format("--config: '{}' sets [{}] keys ('{}'); allowed: a [{}] section for this command",
                        path, item.parents.front(), key, scene));
    }
    CLI::Option* opt = command.get_option_no_throw("--" + item.name);
    if (opt == nullptr || item.name == "help" || item.name == "version") {
        throw UsageError(fmt::format("--config: unknown key '{}' in '{}'; allowed: the long flags of "
                                     "odesim {}, without the dashes",
                                     key, path, command.get_name()));
    }
    if (opt->count() > 0) {
        return; // given on the command line, which wins
    }
    try {
        opt->add_result(item.inputs);
        opt->run_callback();
    } catch (const CLI::Error& e) {
        throw UsageError(fmt::format("--config: '{}': {}", path, e.what()));
    }
}

/// A flag that means nothing without another (--hit-radius without --target), set by the file, is refused:
/// CLI11 checked the command line only.
void check_needs(const CLI::App& command, const std::string& path) {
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

} // namespace

void apply_config(CLI::App& command, std::string_view scene, const std::string& value) {
    const std::string path = scenario_path(value);
    bool has_section = false; // an empty file, or one of comments only, is not a scenario
    for (const CLI::ConfigItem& item : read_items(path)) {
        has_section = has_section || (item.parents.size() == 1 && item.parents.front() == scene);
        if (item.name != "++" && item.name != "--") { // CLI11's markers where a section opens and closes
            apply_item(command, scene, path, item);
        }
    }
    if (!has_section) {
        throw UsageError(fmt::format("--config: '{}' has no [{}] section; allowed: a scenario file with a "
                                     "[{}] section of flag = value lines",
                                     path, scene, scene));
    }
    check_needs(command, path);
}

} // namespace odesim::cli
