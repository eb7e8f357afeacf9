// A progress line for long runs, on stderr when it is a terminal.
#pragma once

#include <cstdint>
#include <cstdio>
#include <limits>

namespace odesim {

/// An observer that, once a run has taken about a second, shows
/// "odesim: 42 % (t = 4.2 s of 10 s, 1 s elapsed, about 2 s left)" on a terminal, rewritten in place a few
/// times a second and erased when the run ends (a sweep's says "row 1200 of 40000"). Inert without a
/// terminal (runs get stderr only when it is one, so the line never reaches a file, a pipe or the CSV).
/// Its cost in the loop is one test of the step count per step; the clock is read every 65536 steps.
class Progress {
public:
    /// A clock: seconds since any fixed origin, never decreasing. Runs use steady_clock_s; tests pass a
    /// fake one, so that what is shown when does not depend on how fast the machine is.
    using Clock = double (*)();

    /// std::chrono::steady_clock, in seconds: the default clock.
    static double steady_clock_s();

    /// t_end_s: where the run is expected to end (the duration, a flight's closed-form impact time);
    /// terminal: where the line goes, nullptr for none; clock: where the time comes from (not null),
    /// read once here (the run's start) and then only at the steps the line is checked at.
    Progress(double t_end_s, std::FILE* terminal, Clock clock = steady_clock_s);

    /// What the line counts: a run's time ("t = 4.2 s of 10 s"), or a study's rows ("row 1200 of 40000").
    enum class Counting { time, rows };
    Progress(double end, std::FILE* terminal, Counting counting, Clock clock = steady_clock_s);

    /// Shows the line for `done` of the end (when the clock says so), outside a time loop: a sweep's rows.
    void show(double done) {
        if (terminal_ != nullptr) {
            update(done);
        }
    }
    /// Erases the line, if shown.
    void clear() { erase(); }

    /// stderr when it is a terminal, else nullptr.
    static std::FILE* stderr_if_terminal();

    template <class St>
    void operator()(std::int64_t n, double t_s, const St& /*s*/) {
        if (terminal_ != nullptr && (n & check_mask) == 0) {
            update(t_s);
        }
    }
    /// The first state from n on at which the line may be updated (for a stretch of states without one).
    std::int64_t next_check(std::int64_t n) const {
        if (terminal_ == nullptr) {
            return std::numeric_limits<std::int64_t>::max();
        }
        return (n & check_mask) == 0 ? n : (n | check_mask) + 1;
    }
    template <class St>
    void finish(std::int64_t /*n*/, double /*t_s*/, const St& /*s*/) {
        erase();
    }

private:
    static constexpr std::int64_t check_mask = (std::int64_t{1} << 16) - 1;

    void update(double t_s);
    void erase();

    double t_end_s_;
    std::FILE* terminal_;
    Counting counting_ = Counting::time;
    Clock clock_;
    bool shown_ = false;
    double start_s_;      // clock_() when the run started
    double last_shown_s_; // clock_() when the line was last written
};

} // namespace odesim
