// Output destinations: stdout, or an atomically written file.
#include "io/output_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>
#include <unistd.h>

namespace odesim {

namespace {
std::string system_error(const std::string& what, const std::string& path) {
    return what + " '" + path + "': " + std::strerror(errno);
}
} // namespace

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
    const int fd = ::mkstemp(temp_path_.data());
    if (fd < 0) {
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
}

} // namespace odesim
