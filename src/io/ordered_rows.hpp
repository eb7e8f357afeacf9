// Rows computed on a pool of threads and written in their order, through a window of bounded size: what
// lets `odesim sweep` run a grid of any size on every core with the bytes of a single thread.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace odesim {

/// Rows finished ahead of the one being written, at most, per thread: what bounds the memory.
inline constexpr std::size_t window_per_job = 1024;

/// Rows a worker computes at a time: one hand-over to the writer per block rather than per row.
constexpr std::size_t block_rows = 64;

/// Computes the rows of `rows` on `jobs` threads and writes them in order to `out` (out.write(data, size)):
/// a worker takes the next block of rows unless it is more than the window ahead of the block being
/// written; the writer (the calling thread) writes each block as it is ready. `rows` gives rows() (how
/// many), line(r, cache) (the text of row r, given a worker's own Rows::Cache, value-initialised) and must
/// be safe to call from several threads at once. The first exception of a worker, or of out.write, stops
/// the others and is rethrown here, after every thread has ended. `on_written`, when given, is called by the
/// writer after each block with the number of rows written so far (a progress line).
template <class Rows, class Out>
void write_in_order(const Rows& rows, std::size_t jobs, Out& out,
                    const std::function<void(std::size_t)>& on_written = {}) {
    const std::size_t n = rows.rows();
    const std::size_t blocks = (n + block_rows - 1) / block_rows;
    const std::size_t window = std::min(blocks, window_per_job * jobs / block_rows + 1);
    std::vector<std::optional<std::string>> ready(std::max<std::size_t>(window, 1));
    std::mutex mutex;
    std::condition_variable block_done;
    std::condition_variable block_written;
    std::size_t written = 0; // blocks written
    std::size_t next = 0;    // the next block to compute
    bool stop = false;
    std::exception_ptr failure;

    auto work = [&] {
        typename Rows::Cache cache{};
        for (;;) {
            std::size_t b = 0;
            {
                std::unique_lock lock(mutex);
                block_written.wait(lock, [&] { return stop || next >= blocks || next < written + window; });
                if (stop || next >= blocks) {
                    return;
                }
                b = next++;
            }
            try {
                std::string text;
                for (std::size_t r = b * block_rows; r < std::min(n, (b + 1) * block_rows); ++r) {
                    text += rows.line(r, cache);
                }
                std::lock_guard lock(mutex);
                ready[b % ready.size()] = std::move(text);
            } catch (...) {
                std::lock_guard lock(mutex);
                if (!failure) {
                    failure = std::current_exception();
                }
                stop = true;
            }
            block_done.notify_one();
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t i = 0; i < std::min(jobs, blocks); ++i) {
        pool.emplace_back(work);
    }
    for (std::size_t b = 0; b < blocks; ++b) {
        std::string text;
        {
            std::unique_lock lock(mutex);
            block_done.wait(lock, [&] { return stop || ready[b % ready.size()].has_value(); });
            if (stop) {
                break;
            }
            text = std::move(*ready[b % ready.size()]);
            ready[b % ready.size()].reset();
            written = b + 1;
        }
        block_written.notify_all();
        try {
            out.write(text.data(), text.size());
            if (on_written) {
                on_written(std::min(n, (b + 1) * block_rows)); // the rows written so far
            }
        } catch (...) { // the writer's own failure (a full disk, say): the workers stop, then it is rethrown
            std::lock_guard lock(mutex);
            failure = std::current_exception();
            stop = true;
            break;
        }
    }
    {
        std::lock_guard lock(mutex);
        stop = true;
    }
    block_written.notify_all();
    for (std::thread& t : pool) {
        t.join();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
}

} // namespace odesim
