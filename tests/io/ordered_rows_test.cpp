// Rows computed on a pool of threads and written in order: the bytes of one thread for any number of
// threads, whatever order the rows finish in; the window bounds how far ahead the workers run; a worker's
// exception reaches the caller without a hang. Built twice: in the unit tests, and alone under
// ThreadSanitizer (odesim_tsan_tests, tests/CMakeLists.txt), which fails the test on any data race.
#include "io/ordered_rows.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <thread>

namespace odesim::test {
namespace {

/// Row r is its number on a line; rows take uneven time, so that they finish out of order.
struct NumberRows {
    std::size_t n;
    std::size_t fail_at = static_cast<std::size_t>(-1);
    const std::atomic<std::size_t>* lines_written = nullptr; ///< what the writer has written so far
    std::size_t jobs = 1;
    mutable std::atomic<std::size_t> furthest_ahead{0};
    mutable std::atomic<std::size_t> calls{0};
    using Cache = std::size_t; // rows this worker computed

    std::size_t rows() const { return n; }
    std::string line(std::size_t r, Cache& mine) const {
        ++mine;
        ++calls;
        if (r == fail_at) {
            throw std::runtime_error("row failed");
        }
        if (lines_written != nullptr) {
            const std::size_t written = lines_written->load();
            std::size_t ahead = furthest_ahead.load();
            while (r > written && r - written > ahead &&
                   !furthest_ahead.compare_exchange_weak(ahead, r - written)) {
            }
        }
        volatile double spin = 0.0;
        for (std::size_t i = 0; i < (r * 7919) % 2000; ++i) {
            spin = spin + static_cast<double>(i);
        }
        return std::to_string(r) + "\n";
    }
};

struct Collect {
    std::string text;
    std::atomic<std::size_t> lines{0};
    void write(const char* data, std::size_t size) {
        text.append(data, size);
        std::size_t count = 0;
        for (std::size_t i = 0; i < size; ++i) {
            count += data[i] == '\n' ? 1 : 0;
        }
        lines += count;
    }
};

std::string sequential(std::size_t n) {
    std::string s;
    for (std::size_t r = 0; r < n; ++r) {
        s += std::to_string(r) + "\n";
    }
    return s;
}

TEST(OrderedRows, AnyNumberOfThreadsWritesTheRowsInOrder) {
    for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{63}, std::size_t{64}, std::size_t{65},
                          std::size_t{5000}}) {
        for (const std::size_t jobs : {1U, 2U, 3U, 8U}) {
            const NumberRows rows{n};
            Collect out;
            write_in_order(rows, jobs, out);
            EXPECT_EQ(out.text, sequential(n)) << n << " rows on " << jobs << " threads";
            EXPECT_EQ(rows.calls.load(), n) << "each row is computed once";
        }
    }
}

TEST(OrderedRows, TheWorkersRunAtMostAWindowAhead) {
    for (const std::size_t jobs : {1U, 2U, 4U}) {
        Collect out;
        const std::size_t n = 40 * window_per_job * jobs;
        const NumberRows rows{n, static_cast<std::size_t>(-1), &out.lines, jobs};
        write_in_order(rows, jobs, out);
        EXPECT_EQ(out.text, sequential(n));
        // The window is window_per_job rows a thread, counted in whole blocks, plus the block in hand.
        EXPECT_LE(rows.furthest_ahead.load(), window_per_job * jobs + 2 * block_rows) << jobs << " threads";
        EXPECT_GT(rows.furthest_ahead.load(), 0U);
    }
}

TEST(OrderedRows, AWorkersExceptionReachesTheCaller) {
    for (const std::size_t jobs : {1U, 2U, 8U}) {
        const NumberRows rows{100000, 777};
        Collect out;
        EXPECT_THROW(write_in_order(rows, jobs, out), std::runtime_error) << jobs << " threads";
        EXPECT_LT(rows.calls.load(), std::size_t{100000}) << "the others stop";
        EXPECT_EQ(out.text, sequential(out.lines.load())) << "what was written is in order";
        EXPECT_LE(out.lines.load(), std::size_t{777}) << "nothing from the failed block or after it";
    }
}

/// An output that fails on its third write, as a full disk would.
struct FailingOut {
    int writes = 0;
    void write(const char*, std::size_t) {
        if (++writes == 3) {
            throw std::runtime_error("disk full");
        }
    }
};

TEST(OrderedRows, TheWritersExceptionStopsTheWorkersAndReachesTheCaller) {
    for (const std::size_t jobs : {1U, 2U, 8U}) {
        const NumberRows rows{100000};
        FailingOut out;
        EXPECT_THROW(write_in_order(rows, jobs, out), std::runtime_error) << jobs << " threads";
        EXPECT_EQ(out.writes, 3);
        EXPECT_LT(rows.calls.load(), std::size_t{100000}) << "the workers stop";
    }
}

} // namespace
} // namespace odesim::test
