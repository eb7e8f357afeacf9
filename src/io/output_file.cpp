// Output destinations: stdout, or an atomically written file.
#include "io/output_file.hpp"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace odesim {

namespace {
std::string system_error(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
}

// The temporaries a signal handler must remove: fixed storage and lock-free flags, so that the handler
// only reads memory and calls unlink (both async-signal-safe).
struct TemporarySlot {
    std::atomic<int> state{0}; ///< 0 free, 1 being filled, 2 holds a live temporary's path
    char path[PATH_MAX]{};
};
static_assert(std::atomic<int>::is_always_lock_free);
constexpr int slot_count = 8; // a run opens at most two files at a time
TemporarySlot slots[slot_count];

int register_temporary(const std::string& path) {
    if (path.size() >= PATH_MAX) {
        return -1;
    }
    for (int i = 0; i < slot_count; ++i) {
        int expected = 0;
        if (slots[i].state.compare_exchange_strong(expected, 1)) {
            std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
            slots[i].state.store(2);
            return i;
        }
    }
    return -1;
}

void release_temporary(int slot) {
    if (slot >= 0) {
        slots[slot].state.store(0);
    }
}

extern "C" void remove_temporaries_and_reraise(int sig) {
    for (TemporarySlot& s : slots) {
        if (s.state.load() == 2) {
            ::unlink(s.path);
        }
    }
    // SA_RESETHAND restored the default action; the signal is blocked until this handler returns, then
    // it ends the process as if no handler had been installed.
    ::raise(sig);
}
} // namespace

void remove_temporaries_on_signal() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) {
        struct sigaction old {};
        ::sigaction(sig, nullptr, &old);
        if (old.sa_handler == SIG_IGN && sig != SIGPIPE) {
            continue;
        }
        struct sigaction act {};
        act.sa_handler = remove_temporaries_and_reraise;
        act.sa_flags = static_cast<int>(SA_RESETHAND);
        sigemptyset(&act.sa_mask);
        ::sigaction(sig, &act, nullptr);
    }
}

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
    if (path_ == "-") {
        file_ = stdout;
        return;
    }
    // A device, a FIFO or a terminal (/dev/null, /dev/stdout, a named pipe) is written in place: renaming
    // a temporary over it would replace the device with a regular file.
    struct stat st {};
    if (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
        file_ = std::fopen(path_.c_str(), "wb");
        if (file_ == nullptr) {
            throw IoError(system_error("cannot open", path_));
        }
        return;
    }
    // A symbolic link to a file keeps being a link: the file it names is the one replaced.
    std::error_code ec;
    if (std::filesystem::is_symlink(path_, ec)) {
        const std::filesystem::path target = std::filesystem::weakly_canonical(path_, ec);
        if (!ec) {
            path_ = target.string();
        }
    }
    temp_path_ = path_ + ".tmp.XXXXXX";
    // No signal between creating the temporary and registering it for removal.
    sigset_t all{};
    sigset_t before{};
    sigfillset(&all);
    ::sigprocmask(SIG_BLOCK, &all, &before);
    const int fd = ::mkstemp(temp_path_.data());
    const int mkstemp_errno = errno;
    slot_ = fd >= 0 ? register_temporary(temp_path_) : -1;
    ::sigprocmask(SIG_SETMASK, &before, nullptr);
    if (fd < 0) {
        errno = mkstemp_errno;
        throw IoError(system_error("cannot create", path_));
    }
    // mkstemp makes the file private (0600); give it the permissions a plain fopen would have.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
    file_ = ::fdopen(fd, "wb");
    if (file_ == nullptr) {
        ::close(fd);
        ::unlink(temp_path_.c_str());
        release_temporary(slot_);
        throw IoError(system_error("cannot open", path_));
    }
}

OutputFile::~OutputFile() {
    if (file_ != nullptr && file_ != stdout) {
        std::fclose(file_);
    }
    if (!committed_ && !temp_path_.empty()) {
        ::unlink(temp_path_.c_str());
    }
    release_temporary(slot_);
}

void OutputFile::write(const char* data, std::size_t size) {
    if (size > 0 && std::fwrite(data, 1, size, file_) != size) {
        throw IoError(system_error("cannot write", path_ == "-" ? std::string("stdout") : path_));
    }
}

void OutputFile::commit() {
    const std::string name = path_ == "-" ? std::string("stdout") : path_;
    if (std::fflush(file_) != 0 || std::ferror(file_)) {
        throw IoError(system_error("cannot write", name));
    }
    if (temp_path_.empty()) { // stdout, or a device written in place
        if (file_ != stdout) {
            std::FILE* f = file_;
            file_ = nullptr;
            if (std::fclose(f) != 0) {
                throw IoError(system_error("cannot write", name));
            }
        }
        committed_ = true;
        return;
    }
    std::FILE* f = file_;
    file_ = nullptr;
    if (::fsync(::fileno(f)) != 0 || std::fclose(f) != 0) {
        throw IoError(system_error("cannot write", name));
    }
    if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
        throw IoError(system_error("cannot rename the output to", name));
    }
    committed_ = true;
    release_temporary(slot_);
    slot_ = -1;
}

} // namespace odesim
