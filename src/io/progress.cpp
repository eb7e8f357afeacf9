// The progress line of long runs.
#include "io/progress.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace odesim {

namespace {
constexpr double show_after_s = 1.0; // runs shorter than this never show a line
constexpr double refresh_every_s = 0.25;
} // namespace

double Progress::steady_clock_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Progress::Progress(double t_end_s, std::FILE* terminal, Clock clock)
    : t_end_s_(t_end_s), terminal_(terminal), clock_(clock), start_s_(clock_()), last_shown_s_(start_s_) {}

Progress::Progress(double end, std::FILE* terminal, Counting counting, Clock clock)
    : Progress(end, terminal, clock) {
    counting_ = counting;
}

std::FILE* Progress::stderr_if_terminal() {
    return ::isatty(STDERR_FILENO) == 1 ? stderr : nullptr;
}

void Progress::update(double t_s) {
    const double now_s = clock_();
    const double running_s = now_s - start_s_;
    if (running_s < show_after_s || (shown_ && now_s - last_shown_s_ < refresh_every_s)) {
        return;
    }
    const double fraction = t_end_s_ > 0.0 ? std::clamp(t_s / t_end_s_, 0.0, 1.0) : 0.0;
    // what is left, at the pace so far
    const std::string left =
        fraction > 0.0 ? fmt::format(", about {:.0f} s left", running_s * (1.0 - fraction) / fraction) : "";
    const std::string where = counting_ == Counting::time
                                  ? fmt::format("t = {:.6g} s of {:.6g} s", t_s, t_end_s_)
                                  : fmt::format("row {:.0f} of {:.0f}", t_s, t_end_s_);
    // \r and "erase to the end of the line": the line is rewritten in place.
    fmt::print(terminal_, "\rodesim: {:.0f} % ({}, {:.0f} s elapsed{})\x1b[K", 100.0 * fraction, where,
               running_s, left);
    std::fflush(terminal_);
    shown_ = true;
    last_shown_s_ = now_s;
}

void Progress::erase() {
    if (shown_) {
        fmt::print(terminal_, "\r\x1b[K");
        std::fflush(terminal_);
        shown_ = false;
    }
}

} // namespace odesim
