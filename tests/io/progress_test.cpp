// The progress line: silent for short runs and without a terminal, shown after a second, refreshed at most
// every 0.25 s, rewritten in place, erased at the end. A fake clock sets the time: nothing sleeps, and the
// texts (such as "1 s elapsed") do not depend on how loaded the machine is.
#include "io/progress.hpp"

#include "core/state.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace odesim {
namespace {

// The fake clock: the tests set now_s; reads counts the calls. It starts far from 0 so that a Progress
// that forgot to subtract its start would show.
double now_s = 0.0;
int reads = 0;
double fake_clock() {
    ++reads;
    return now_s;
}

const State<1> any_state{};
constexpr std::int64_t checked = 65536; // the line is checked at multiples of this step count
const std::string erase = "\r\x1b[K";

std::string line(const std::string& text) {
    return "\rodesim: " + text + "\x1b[K";
}

class ProgressTest : public ::testing::Test {
protected:
    void SetUp() override {
        now_s = 100.0;
        reads = 0;
        f_ = std::tmpfile();
        ASSERT_NE(f_, nullptr);
    }
    void TearDown() override {
        if (f_ != nullptr) {
            std::fclose(f_);
        }
    }
    // Everything written so far.
    std::string written() {
        std::fflush(f_);
        std::rewind(f_);
        std::string out;
        for (int c = std::fgetc(f_); c != EOF; c = std::fgetc(f_)) {
            out += static_cast<char>(c);
        }
        return out;
    }
    std::FILE* f_ = nullptr;
};

TEST_F(ProgressTest, ShortRunShowsNothing) {
    Progress p(10.0, f_, fake_clock);
    for (std::int64_t n = 0; n <= 3 * checked; ++n) {
        if (n % checked == 0) {
            now_s = 100.0 + 0.3 * static_cast<double>(n / checked); // up to 0.9 s
        }
        p(n, 1e-4 * static_cast<double>(n), any_state);
    }
    p.finish(3 * checked, 19.66, any_state);
    EXPECT_EQ(written(), "") << "nothing shown, so nothing to erase";
}

TEST_F(ProgressTest, AfterASecondTheLineIsShownInPlaceAndErased) {
    Progress p(10.0, f_, fake_clock);
    p(0, 0.0, any_state);
    now_s = 100.9375;
    p(checked, 3.9, any_state); // checked, but not a second yet
    EXPECT_EQ(written(), "");
    now_s = 101.1;
    p(2 * checked, 4.2, any_state);
    EXPECT_EQ(written(), line("42 % (t = 4.2 s of 10 s, 1 s elapsed, about 2 s left)"));
    now_s = 102.0;
    p(2 * checked + 1, 4.3, any_state); // not a step the line is checked at: no second line
    EXPECT_EQ(written(), line("42 % (t = 4.2 s of 10 s, 1 s elapsed, about 2 s left)"));
    p.finish(2 * checked + 1, 10.0, any_state);
    EXPECT_EQ(written(), line("42 % (t = 4.2 s of 10 s, 1 s elapsed, about 2 s left)") + erase)
        << "erased at the end";
    EXPECT_EQ(written().find('\n'), std::string::npos) << "the line must be rewritten in place";
}

TEST_F(ProgressTest, RefreshedAtMostEveryQuarterSecond) {
    Progress p(20.0, f_, fake_clock);
    const auto at = [&](double running_s, std::int64_t k, double t_s) {
        now_s = 100.0 + running_s;
        p(k * checked, t_s, any_state);
    };
    at(1.0, 1, 2.0);   // shown: a second has passed
    at(1.125, 2, 3.0); // too soon after the last one
    at(1.25, 3, 4.0);  // 0.25 s after the last one: shown
    at(1.375, 4, 5.0); // too soon
    at(1.4375, 5, 6.0);
    at(2.25, 6, 25.0);     // shown, at most 100 %
    at(2.484375, 7, 26.0); // too soon, if only just (0.234375 s)
    EXPECT_EQ(written(), line("10 % (t = 2 s of 20 s, 1 s elapsed, about 9 s left)") +
                             line("20 % (t = 4 s of 20 s, 1 s elapsed, about 5 s left)") +
                             line("100 % (t = 25 s of 20 s, 2 s elapsed, about 0 s left)"));
    p.finish(7 * checked, 26.0, any_state);
    const std::string all = written();
    EXPECT_EQ(all.substr(all.size() - erase.size()), erase);
    EXPECT_EQ(all.find('\n'), std::string::npos) << "the line must be rewritten in place";
}

TEST_F(ProgressTest, TheClockIsReadOnlyAtTheCheckedSteps) {
    Progress p(10.0, f_, fake_clock);
    EXPECT_EQ(reads, 1) << "the start";
    for (std::int64_t n = 1; n < 3 * checked; ++n) {
        p(n, 0.0, any_state);
    }
    EXPECT_EQ(reads, 3) << "at steps 65536 and 131072";
}

TEST_F(ProgressTest, NoTerminalNothingAtAll) {
    Progress p(10.0, nullptr, fake_clock);
    for (std::int64_t n = 0; n <= 4 * checked; ++n) {
        now_s = 100.0 + 1e-4 * static_cast<double>(n); // up to 26 s
        p(n, 1e-4 * static_cast<double>(n), any_state);
    }
    p.finish(4 * checked, 10.0, any_state);
    EXPECT_EQ(reads, 1) << "only the start: without a terminal the line is never checked";
}

TEST_F(ProgressTest, TheDefaultClockIsSteady) {
    const double a = Progress::steady_clock_s();
    const double b = Progress::steady_clock_s();
    EXPECT_LE(a, b);
    Progress p(10.0, nullptr); // the callers' form: the steady clock by default
    p(0, 0.0, any_state);
    p.finish(0, 0.0, any_state);
    Progress rows(10.0, nullptr, Progress::Counting::rows, fake_clock); // without a terminal: inert
    now_s = 1e6;
    rows.show(5.0);
    rows.clear();
}

// A sweep's line counts rows, shown through show() and erased by clear().
TEST_F(ProgressTest, RowsOfAStudy) {
    Progress p(40000.0, f_, Progress::Counting::rows, fake_clock);
    p.show(100.0); // before a second: nothing
    EXPECT_EQ(written(), "");
    now_s = 102.0;
    p.show(10000.0);
    EXPECT_EQ(written(), line("25 % (row 10000 of 40000, 2 s elapsed, about 6 s left)"));
    p.clear();
    EXPECT_EQ(written(), line("25 % (row 10000 of 40000, 2 s elapsed, about 6 s left)") + erase);
}

} // namespace
} // namespace odesim
