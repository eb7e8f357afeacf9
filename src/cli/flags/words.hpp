// The words of a command line, checked against the subcommands and flags declared before CLI11 parses
// them, so that every mistake of form gets odesim's own one-line message: an unknown subcommand or flag
// (with the nearest one when one is close), a flag given twice, a flag without its value, an argument no
// command takes. Each message names the help of the command it happened in.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace CLI {
class App;
}

namespace odesim::cli {

/// The closest of `candidates` to `word` (optimal string alignment distance: an insertion, a deletion, a
/// substitution or a swap of neighbours each count 1), if it is close: at most 2 edits and fewer than
/// half its length; or the one candidate `word` begins, if exactly one does. Nothing when none is close.
std::optional<std::string> nearest(std::string_view word, std::span<const std::string> candidates);

/// "odesim sweep cannon": the command line that reaches `app`.
std::string command_path(const CLI::App& app);

/// "see odesim sweep cannon --help": where `app`'s flags are described.
std::string help_hint(const CLI::App& app);

/// Walks `args` (argv without the program's name) from `top` through the subcommands they name and
/// returns the deepest one: the command the line runs. Throws UsageError at the first mistake of form.
/// A help or version flag ends the walk (CLI11 answers it); values are not checked here (CLI11's
/// validators do that, with the messages of validators.hpp).
const CLI::App& check_words(const CLI::App& top, std::span<const std::string_view> args);

} // namespace odesim::cli
