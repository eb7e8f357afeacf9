// libFuzzer target: arbitrary argument vectors and scenario-file contents through the real command line
// (odesim::cli::run_odesim), with a bounded run.
//
// An input is NUL-separated fields: the first is the contents of the scenario file fuzz.toml (which the
// arguments may name with --config fuzz.toml), the others are argv[1..]. Every input runs in a private
// scratch folder, and an argument holding '/' is dropped, so no input reaches a file outside it. After the
// run, stdout and every file the run wrote are checked: a NaN or an infinity in any of them, or an exit
// code outside 0..4, aborts (a finding, like a sanitizer report).
#include "cli/app.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace {

constexpr std::size_t max_args = 32;

std::string read_file(const char* path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A token (cells are split on separators) that spells a non-finite number.
bool has_non_finite(std::string_view text) {
    std::string token;
    auto bad = [&] {
        std::string t;
        for (char c : token) {
            t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        }
        if (!t.empty() && (t[0] == '-' || t[0] == '+')) {
            t.erase(0, 1);
        }
        return t == "nan" || t == "inf" || t == "infinity";
    };
    for (char c : text) {
        if (c == ',' || c == '\n' || c == ' ' || c == ':' || c == '"' || c == '\t') {
            if (bad()) {
                return true;
            }
            token.clear();
        } else {
            token += c;
        }
    }
    return bad();
}

void check_output(const std::string& what, const std::string& text) {
    if (has_non_finite(text)) {
        std::fprintf(stderr, "fuzz_cli: a non-finite value in %s\n", what.c_str());
        std::abort();
    }
}

/// The scratch folder's files; the scenario file and the captured stdout are kept, the rest checked and
/// removed.
void check_and_clean_scratch() {
    DIR* dir = ::opendir(".");
    if (dir == nullptr) {
        std::abort();
    }
    std::vector<std::string> names;
    while (const dirent* e = ::readdir(dir)) {
        const std::string name = e->d_name;
        if (name != "." && name != ".." && name != "fuzz.toml" && name != "stdout.txt") {
            names.push_back(name);
        }
    }
    ::closedir(dir);
    for (const std::string& name : names) {
        if (name.find(".tmp.") != std::string::npos) {
            std::fprintf(stderr, "fuzz_cli: a temporary file was left behind: %s\n", name.c_str());
            std::abort();
        }
        check_output(name, read_file(name.c_str()));
        ::unlink(name.c_str());
    }
}

int stdout_fd = -1;

} // namespace

extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
    char scratch[] = "/tmp/odesim-fuzz.XXXXXX";
    if (::mkdtemp(scratch) == nullptr || ::chdir(scratch) != 0) {
        std::perror("fuzz_cli: scratch folder");
        std::abort();
    }
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> fields(1);
    for (std::size_t i = 0; i < size; ++i) {
        if (data[i] == 0) {
            fields.emplace_back();
        } else {
            fields.back() += static_cast<char>(data[i]);
        }
    }
    {
        std::ofstream config("fuzz.toml", std::ios::binary | std::ios::trunc);
        config << fields[0];
    }
    std::vector<std::string> args{"odesim"};
    for (std::size_t i = 1; i < fields.size() && args.size() <= max_args; ++i) {
        if (fields[i].find('/') == std::string::npos) {
            args.push_back(fields[i]);
        }
    }
    std::vector<const char*> argv;
    for (const std::string& a : args) {
        argv.push_back(a.c_str());
    }
    argv.push_back(nullptr);

    // stdout goes to a file of the scratch folder, checked after the run.
    std::fflush(stdout);
    const int capture = ::open("stdout.txt", O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (capture < 0) {
        std::abort();
    }
    if (stdout_fd < 0) {
        stdout_fd = ::dup(1);
    }
    ::dup2(capture, 1);
    ::close(capture);
    std::clearerr(stdout);

    odesim::cli::RunBounds bounds;
    bounds.max_steps = 20'000;
    bounds.max_points = 16;
    bounds.max_min_time_ms = 1.0;
    const int code = odesim::cli::run_odesim(static_cast<int>(args.size()), argv.data(), bounds);

    std::fflush(stdout);
    ::dup2(stdout_fd, 1);
    if (code < 0 || code > 4) {
        std::fprintf(stderr, "fuzz_cli: exit code %d is not one of the documented 0..4\n", code);
        std::abort();
    }
    check_output("stdout", read_file("stdout.txt"));
    check_and_clean_scratch();
    return 0;
}
