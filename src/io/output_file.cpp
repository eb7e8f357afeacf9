// Output destinations: stdout, or an atomically written file.
#include "io/output_file.hpp"

#include <cerrno>
#include <cstring>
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
    if (file_ == stdout) {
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
