// A progress line for long runs, on stderr when it is a terminal.
#pragma once

#include <chrono>
#include <cstdint>

namespace odesim {

/// An observer that, once a run has taken about a second, shows "odesim: 42 % (t = 4.2 s of 10 s)" on
/// stderr, rewritten in place a few times a second and erased when the run ends. Inert unless enabled
/// (main enables it only when stderr is a terminal, so it never reaches a file, a pipe or the CSV). Its
/// cost in the loop is one test of the step count per step; the clock is read every 65536 steps.
class Progress {
public:
    /// t_end_s: where the run is expected to end (the duration, a flight's closed-form impact time).
    Progress(double t_end_s, bool enabled);

    /// Whether stderr is a terminal.
    static bool stderr_is_terminal();

    template <class St>
    void operator()(std::int64_t n, double t_s, const St& /*s*/) {
        if (enabled_ && (n & check_mask) == 0) {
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
    bool enabled_;
    bool shown_ = false;
    clock::time_point start_;
    clock::time_point last_shown_;
};

} // namespace odesim
