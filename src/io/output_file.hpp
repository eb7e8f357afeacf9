// Output destinations: stdout, or a file written atomically (temporary file in the same folder, renamed on
// commit).
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace odesim {

/// A failure to write output; main maps it to exit code 1.
struct IoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// "-" is stdout. A regular file (or a new path) is written to a temporary file beside it, which commit()
/// flushes and renames over the path; destroyed without commit() (an error, an exception) it removes the
/// temporary, so a failed run never leaves a partial file and never touches an existing one. A symbolic
/// link is followed (the file it names is replaced, the link stays); a path that exists and is not a
/// regular file (/dev/null, /dev/stdout, a FIFO) is written in place.
class OutputFile {
public:
    explicit OutputFile(std::string path);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    std::FILE* stream() const { return file_; }
    const std::string& path() const { return path_; }

    /// Write `size` bytes or throw IoError.
    void write(const char* data, std::size_t size);

    /// Flush and, for a file, rename the temporary over the final path; throws IoError on failure.
    void commit();

private:
    std::string path_;
    std::string temp_path_;
    int slot_ = -1; ///< where the signal handler finds temp_path_; -1: not registered
    std::FILE* file_ = nullptr;
    bool committed_ = false;
};

/// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT and SIGPIPE that remove the temporary files of
/// the OutputFiles still open, then end the process by the same signal (so an interrupted run leaves no
/// temporary behind, and a reader closing the pipe ends the run quietly). A signal ignored at start
/// (nohup, a background job) stays ignored, except SIGPIPE.
void remove_temporaries_on_signal();

} // namespace odesim
