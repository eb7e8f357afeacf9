// A progress line for long runs, on stderr when it is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>

namespace odesim {

/// An observer that, once a run has taken about a second, shows "odesim: 42 % (t = 4.2 s of 10 s)" on a
/// terminal, rewritten in place a few times a second and erased when the run ends. Inert without a
/// terminal (runs get stderr only when it is one, so the line never reaches a file, a pipe or the CSV).
/// Its cost in the loop is one test of the step count per step; the clock is read every 65536 steps.
class Progress {
public:
    /// t_end_s: where the run is expected to end (the duration, a flight's closed-form impact time);
    /// terminal: where the line goes, nullptr for none.
    Progress(double t_end_s, std::FILE* terminal);

    /// stderr when it is a terminal, else nullptr.
    static std::FILE* stderr_if_terminal();

    template <class St>
    void operator()(std::int64_t n, double t_s, const St& /*s*/) {
        if (terminal_ != nullptr && (n & check_mask) == 0) {
            update(t_s);
        }
    }
    template <class St>
    void finish(std::int64_t /*n*/, double /*t_s*/, const St& /*s*/) {
        erase();
    }

private:
    static constexpr std::int64_t check_mask = (std::int64_t{1} << 16) - 1;
    using clock = std::chrono::steady_clock;

    void update(double t_s);
    void erase();

    double t_end_s_;
    std::FILE* terminal_;
    bool shown_ = false;
    clock::time_point start_;
    clock::time_point last_shown_;
};

} // namespace odesim
