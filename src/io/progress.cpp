// The progress line of long runs.
#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace odesim {

namespace {
constexpr double show_after_s = 1.0; // runs shorter than this never show a line
constexpr double refresh_every_s = 0.25;
} // namespace

Progress::Progress(double t_end_s, std::FILE* terminal)
    : t_end_s_(t_end_s), terminal_(terminal), start_(clock::now()), last_shown_(start_) {}

std::FILE* Progress::stderr_if_terminal() {
    return ::isatty(STDERR_FILENO) == 1 ? stderr : nullptr;
}

void Progress::update(double t_s) {
    const clock::time_point now = clock::now();
    const double running_s = std::chrono::duration<double>(now - start_).count();
    if (running_s < show_after_s ||
        (shown_ && std::chrono::duration<double>(now - last_shown_).count() < refresh_every_s)) {
        return;
    }
    const double pct = t_end_s_ > 0.0 ? std::clamp(100.0 * t_s / t_end_s_, 0.0, 100.0) : 0.0;
    // \r and "erase to the end of the line": the line is rewritten in place.
    fmt::print(terminal_, "\rodesim: {:.0f} % (t = {:.6g} s of {:.6g} s, {:.0f} s elapsed)\x1b[K", pct, t_s,
               t_end_s_, running_s);
    std::fflush(terminal_);
    shown_ = true;
    last_shown_ = now;
}

void Progress::erase() {
    if (shown_) {
        fmt::print(terminal_, "\r\x1b[K");
        std::fflush(terminal_);
        shown_ = false;
    }
}

} // namespace odesim
