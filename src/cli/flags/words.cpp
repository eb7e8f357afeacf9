// The words of a command line checked against the declared subcommands and flags (see words.hpp).
#include "cli/flags/words.hpp"

#include "cli/base/errors.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <vector>

namespace odesim::cli {

namespace {

/// Optimal string alignment distance: insertions, deletions, substitutions and swaps of neighbours.
std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) {
        d[i][0] = i;
    }
    for (std::size_t j = 0; j <= b.size(); ++j) {
        d[0][j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i) {
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
                d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
            }
        }
    }
    return d[a.size()][b.size()];
}

/// A word that names a flag, as opposed to a value: "-" (stdout) and negative numbers ("-30", "-.5",
/// "-5,3") are values.
bool names_flag(std::string_view word) {
    return word.size() > 1 && word[0] == '-' &&
           !(std::isdigit(static_cast<unsigned char>(word[1])) != 0 || word[1] == '.');
}

const CLI::Option* find_option(const CLI::App& app, std::string_view name);

/// Whether the word after a flag that takes a value is a flag of the command rather than that value: it
/// names a flag (see names_flag) that exists, by its name before any '=', or, for a run of short flags,
/// by its first letter. "--drag -inf" is a value (no flag -i); "--drag --dt 0.1" misses its value.
bool is_flag_here(const CLI::App& app, std::string_view word) {
    if (!names_flag(word)) {
        return false;
    }
    const std::string_view name = word.starts_with("--") ? word.substr(0, word.find('=')) : word.substr(0, 2);
    return find_option(app, name) != nullptr;
}

bool takes_value(const CLI::Option& opt) {
    return opt.get_items_expected_max() > 0;
}

/// The option named `name` ("--dt", "-o") of `app` or of a command above it (flags fall through).
const CLI::Option* find_option(const CLI::App& app, std::string_view name) {
    const bool long_name = name.starts_with("--");
    const std::string bare(name.substr(long_name ? 2 : 1));
    for (const CLI::App* a = &app; a != nullptr; a = a->get_parent()) {
        for (const CLI::Option* opt : a->get_options()) {
            if (long_name ? opt->check_lname(bare) : opt->check_sname(bare)) {
                return opt;
            }
        }
    }
    return nullptr;
}

/// Every spelling of the flags `app` accepts ("--method", "-o"), its own and those it passes up.
std::vector<std::string> flag_spellings(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::App* a = &app; a != nullptr; a = a->get_parent()) {
        for (const CLI::Option* opt : a->get_options()) {
            for (const std::string& n : opt->get_lnames()) {
                out.push_back("--" + n);
            }
            for (const std::string& n : opt->get_snames()) {
                out.push_back("-" + n);
            }
        }
    }
    return out;
}

std::vector<std::string> subcommand_names(const CLI::App& app) {
    std::vector<std::string> out;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        out.push_back(sub->get_name());
    }
    return out;
}

const CLI::App* find_subcommand(const CLI::App& app, std::string_view name) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        if (sub->get_name() == name) {
            return sub;
        }
    }
    return nullptr;
}

/// "; did you mean X?" when a candidate is close, else "".
std::string did_you_mean(std::string_view word, std::span<const std::string> candidates) {
    const std::optional<std::string> near = nearest(word, candidates);
    return near ? fmt::format("; did you mean {}?", *near) : std::string();
}

/// What a flag's value may be, from its type name: "FLOAT:a finite number in [0, 1]" gives the text after
/// the colon; a bare type name gives itself, in lower case ("PATH": "a path").
std::string allowed_value(const CLI::Option& opt) {
    std::string type = opt.get_type_name();
    const std::size_t colon = type.find(':');
    if (colon != std::string::npos) {
        return type.substr(colon + 1);
    }
    std::transform(type.begin(), type.end(), type.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return "a " + type;
}

[[noreturn]] void refuse(const CLI::App& app, const std::string& what) {
    throw UsageError(fmt::format("{} ({})", what, help_hint(app)));
}

} // namespace

std::optional<std::string> nearest(std::string_view word, std::span<const std::string> candidates) {
    std::optional<std::string> best;
    std::size_t best_distance = 3; // at most 2 edits
    for (const std::string& c : candidates) {
        const std::size_t d = edit_distance(word, c);
        if (d < best_distance && 2 * d < word.size()) {
            best = c;
            best_distance = d;
        }
    }
    if (best) {
        return best;
    }
    std::optional<std::string> only;
    for (const std::string& c : candidates) {
        if (word.size() > 1 && c.starts_with(word)) {
            if (only) {
                return std::nullopt; // two or more: the word names none of them
            }
            only = c;
        }
    }
    return only;
}

std::string command_path(const CLI::App& app) {
    std::string path = app.get_name();
    for (const CLI::App* a = app.get_parent(); a != nullptr; a = a->get_parent()) {
        path = a->get_name() + " " + path;
    }
    return path;
}

std::string help_hint(const CLI::App& app) {
    return fmt::format("see {} --help", command_path(app));
}

namespace {

/// check_words' walk over the arguments: the command reached so far, and each flag as first given.
class WordWalk {
public:
    WordWalk(const CLI::App& top, std::span<const std::string_view> args) : app_(&top), args_(args) {}

    /// The command the words name; stops at a help or version flag, which CLI11 answers.
    const CLI::App& walk() {
        for (i_ = 0; i_ < args_.size(); ++i_) {
            const std::string_view word = args_[i_];
            if (word == "--") {
                if (i_ + 1 < args_.size()) {
                    refuse(*app_, fmt::format("'{}': {} takes no argument after --", args_[i_ + 1],
                                              command_path(*app_)));
                }
                break;
            }
            if (!names_flag(word)) {
                enter(word);
            } else if (!(word.starts_with("--") ? long_flag(word) : short_flags(word))) {
                break;
            }
        }
        return *app_;
    }

private:
    /// A word that is not a flag: a subcommand of the command reached, or refused.
    void enter(std::string_view word) {
        if (const CLI::App* sub = find_subcommand(*app_, word)) {
            app_ = sub;
            return;
        }
        const std::vector<std::string> subs = subcommand_names(*app_);
        if (!subs.empty()) {
            refuse(*app_, fmt::format("'{}': not a subcommand of {}; allowed: {}{}", word,
                                      command_path(*app_), fmt::join(subs, ", "), did_you_mean(word, subs)));
        }
        refuse(*app_,
               fmt::format("'{}': not an argument {} takes; allowed: flags only", word, command_path(*app_)));
    }

    /// "--dt 0.1" or "--dt=0.1".
    bool long_flag(std::string_view word) {
        const std::size_t eq = word.find('=');
        const std::optional<std::string_view> attached =
            eq == std::string_view::npos ? std::nullopt : std::optional(word.substr(eq + 1));
        return take(word.substr(0, eq), attached);
    }

    /// "-o out.csv", "-oout.csv", or a run of short flags ("-qo out.csv": each letter a flag until one that
    /// takes a value, which takes the rest of the word or the next).
    bool short_flags(std::string_view word) {
        if (word.size() > 2 && find_option(*app_, word.substr(0, 2)) == nullptr) {
            // "-mass": not a run of short flags, but a long one with a dash missing
            const std::vector<std::string> flags = flag_spellings(*app_);
            refuse(*app_, fmt::format("{}: not a flag of {}{}", word, command_path(*app_),
                                      did_you_mean(fmt::format("-{}", word), flags)));
        }
        for (std::size_t k = 1; k < word.size(); ++k) {
            const std::string name{'-', word[k]};
            const CLI::Option* opt = find_option(*app_, name);
            const bool value_follows = opt != nullptr && takes_value(*opt);
            const std::optional<std::string_view> attached =
                value_follows && k + 1 < word.size() ? std::optional(word.substr(k + 1)) : std::nullopt;
            if (!take(name, attached)) {
                return false;
            }
            if (value_follows) {
                break;
            }
        }
        return true;
    }

    /// One flag, with its value attached or next: refused when unknown, without its value, or given twice.
    /// False at a help or version flag.
    bool take(std::string_view name, const std::optional<std::string_view>& attached) {
        const CLI::Option* opt = find_option(*app_, name);
        if (opt == nullptr) {
            const std::vector<std::string> flags = flag_spellings(*app_);
            refuse(*app_, fmt::format("{}: not a flag of {}{}", name, command_path(*app_),
                                      did_you_mean(name, flags)));
        }
        if (opt->check_lname("help") || opt->check_lname("version")) {
            return false;
        }
        std::string as_given(name);
        if (takes_value(*opt)) {
            if (attached) {
                as_given += fmt::format("{}{}", name.starts_with("--") ? "=" : "", *attached);
            } else if (i_ + 1 < args_.size() && !is_flag_here(*app_, args_[i_ + 1])) {
                as_given += fmt::format(" {}", args_[++i_]);
            } else {
                refuse(*app_, fmt::format("{}: no value; allowed: {}", name, allowed_value(*opt)));
            }
        }
        if (const auto [it, first] = given_.emplace(opt, as_given); !first) {
            refuse(*app_,
                   fmt::format("{}: given twice ({}, then {}); allowed: once", name, it->second, as_given));
        }
        return true;
    }

    const CLI::App* app_;
    std::span<const std::string_view> args_;
    std::size_t i_ = 0;
    std::map<const CLI::Option*, std::string> given_; // each flag as first given, e.g. "--dt 0.01"
};

} // namespace

const CLI::App& check_words(const CLI::App& top, std::span<const std::string_view> args) {
    return WordWalk(top, args).walk();
}

} // namespace odesim::cli
