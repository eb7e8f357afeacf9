#include "io/tableau_file.hpp"

#include "io/tableau_reader.h"

#include <fmt/format.h>

#include <Eigen/Core>
#include <fcntl.h>
#include <spawn.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

extern char** environ;

namespace odesim {
namespace {

/// Closes a descriptor when it goes out of scope.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) {
            close(fd);
        }
    }
};

std::string reader_missing(const std::string& looked) {
    return fmt::format("tableau files: cannot run {} ({}); reinstall odesim", tableau_reader::file_name,
                       looked);
}

/// Runs the reader (the first of tableau_reader_paths() that can be run) with `command` and `input` on its
/// stdin, and returns its stdout. The input goes in through an anonymous file, not a pipe, so that a reader
/// that stops early cannot leave odesim blocked or killed by SIGPIPE; its output comes back through a pipe,
/// read to its end. Throws TableauReaderMissing, naming where it looked, when no reader can be run or the
/// one run fails.
std::string run_reader(const char* command, const std::string& input) {
    std::string looked, reader;
    for (const std::filesystem::path& path : tableau_reader_paths()) {
        if (access(path.c_str(), X_OK) == 0) {
            reader = path.string();
            break;
        }
        looked += fmt::format("{}{}: {}", looked.empty() ? "" : "; ", path.string(), std::strerror(errno));
    }
    if (reader.empty()) {
        throw TableauReaderMissing(reader_missing(looked.empty() ? "no path to look in" : looked));
    }
    const auto fail = [&](const char* what) {
        return TableauReaderMissing(
            reader_missing(fmt::format("{}: {}: {}", reader, what, std::strerror(errno))));
    };
    Descriptor in{memfd_create("odesim-tableau-input", MFD_CLOEXEC)};
    if (in.fd < 0) {
        throw fail("memfd_create");
    }
    for (std::size_t done = 0; done < input.size();) {
        const ssize_t n = write(in.fd, input.data() + done, input.size() - done);
        if (n < 0 && errno != EINTR) {
            throw fail("write");
        }
        done += n > 0 ? static_cast<std::size_t>(n) : 0;
    }
    int ends[2];
    if (lseek(in.fd, 0, SEEK_SET) != 0 || pipe2(ends, O_CLOEXEC) != 0) {
        throw fail("pipe");
    }
    Descriptor out{ends[0]};
    Descriptor out_write{ends[1]};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in.fd, 0);
    posix_spawn_file_actions_adddup2(&actions, out_write.fd, 1);
    std::string argument = command;
    char* argv[] = {reader.data(), argument.data(), nullptr};
    pid_t pid = 0;
    const int spawned = posix_spawn(&pid, reader.c_str(), &actions, nullptr, argv, environ);
    posix_spawn_file_actions_destroy(&actions);
    if (spawned != 0) {
        errno = spawned;
        throw fail("posix_spawn");
    }
    close(out_write.fd);
    out_write.fd = -1;
    std::string output;
    char chunk[1 << 16];
    for (;;) {
        const ssize_t n = read(out.fd, chunk, sizeof chunk);
        if (n > 0) {
            output.append(chunk, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
            break;
        }
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        throw TableauReaderMissing(reader_missing(fmt::format("{}: stopped with status {}", reader, status)));
    }
    return output;
}

TableauReaderMissing garbled() {
    return TableauReaderMissing(
        reader_missing(fmt::format("{}: its answer is incomplete", tableau_reader::file_name)));
}

} // namespace

std::vector<std::filesystem::path> tableau_reader_paths() {
    std::vector<std::filesystem::path> paths;
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return paths;
    }
    const std::filesystem::path bin = exe.parent_path();
    paths.push_back((bin / ODESIM_READER_FROM_BIN / tableau_reader::file_name).lexically_normal());
    paths.push_back(bin / tableau_reader::file_name);
    // The build tree's reader, for an executable inside that tree only: an installed odesim never runs it.
    const std::filesystem::path tree = ODESIM_BUILD_TREE;
    const bool in_tree = std::mismatch(tree.begin(), tree.end(), bin.begin(), bin.end()).first == tree.end();
    if (in_tree && bin != tree) {
        paths.push_back(tree / tableau_reader::file_name);
    }
    return paths;
}

Coefficient evaluate_coefficient(const std::string& expression) {
    std::string input;
    tableau_reader::write_frame(input, expression);
    const std::string output = run_reader("evaluate", input);
    std::size_t pos = 0;
    tableau_reader::CoefficientRecord record{};
    const bool read = tableau_reader::read_record(output, pos, record);
    const std::optional<std::string_view> problem = tableau_reader::read_frame(output, pos);
    if (!read || !problem) {
        throw garbled();
    }
    if (record.ok != 0) {
        return {record.value, {}};
    }
    return {std::nullopt, std::string(*problem)};
}

std::vector<TableauFileRead> parse_tableau_files(const std::vector<TableauFileText>& files) {
    std::string input;
    for (const TableauFileText& f : files) {
        tableau_reader::write_frame(input, f.source);
        tableau_reader::write_frame(input, f.text);
    }
    const std::string output = run_reader("read", input);
    std::vector<TableauFileRead> read(files.size());
    std::size_t pos = 0;
    for (TableauFileRead& r : read) {
        tableau_reader::TableauRecord record{};
        const bool got = tableau_reader::read_record(output, pos, record);
        const std::optional<std::string_view> name = tableau_reader::read_frame(output, pos);
        const std::optional<std::string_view> summary = tableau_reader::read_frame(output, pos);
        const std::optional<std::string_view> error = tableau_reader::read_frame(output, pos);
        if (!got || !name || !summary || !error || record.stages < 0 ||
            record.stages > tableau_reader::max_stages) {
            throw garbled();
        }
        if (record.ok == 0) {
            r.error = std::string(*error);
            continue;
        }
        TableauFile& file = r.file;
        Tableau& t = file.tableau;
        t.name = std::string(*name);
        t.summary = std::string(*summary);
        const int s = record.stages;
        t.a = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            record.a, s, s);
        t.b = Eigen::Map<const Eigen::VectorXd>(record.b, s);
        t.c = Eigen::Map<const Eigen::VectorXd>(record.c, s);
        if (record.has_b_hat != 0) {
            t.b_hat = Eigen::Map<const Eigen::VectorXd>(record.b_hat, s);
        }
        if (record.has_order != 0) {
            file.declared_order = record.order;
        }
    }
    return read;
}

TableauFile parse_tableau_file(std::string_view text, const std::string& source) {
    TableauFileRead read = std::move(parse_tableau_files({{std::string(text), source}}).front());
    if (read.error) {
        throw TableauFileError(*read.error);
    }
    return std::move(read.file);
}

TableauFile read_tableau_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw TableauFileError(fmt::format("{}: cannot be read; allowed: a readable tableau file", path));
    }
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) {
        throw TableauFileError(fmt::format("{}: cannot be read; allowed: a readable tableau file", path));
    }
    return parse_tableau_file(text.str(), path);
}

} // namespace odesim
