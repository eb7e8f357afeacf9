// Trajectory CSV: an observer that writes one row per kept step, buffered, shortest round-trip numbers.
#pragma once

#include "core/scene.hpp"
#include "io/output_file.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <iterator>

namespace odesim {

/// A reference for the trajectory's exact columns: an observer that runs before the CSV and holds, for
/// the state it saw last, the closed-form state and the error (analysis/comparison.hpp's Comparison).
template <class R, class St>
concept ExactReference = requires(const R& r) {
    { r.exact() } -> std::convertible_to<const St&>;
    { r.error_m() } -> std::convertible_to<double>;
};

/// Columns: t_s, the scene's position and velocity names, and with a reference the closed form's
/// positions (<name>_exact) and the error err_m. Every `every`-th step is kept, the first and the
/// last rows always. Values use fmt's shortest representation that round-trips.
template <Scene S, ExactReference<typename S::StateType> Reference>
class TrajectoryCsv {
public:
    using St = typename S::StateType;

    /// exact: the reference whose columns are appended, or nullptr for none.
    TrajectoryCsv(OutputFile& out, std::int64_t every, const Reference* exact)
        : out_(out), every_(every), exact_(exact) {
        auto it = std::back_inserter(buffer_);
        fmt::format_to(it, "t_s");
        for (auto name : S::position_names) {
            fmt::format_to(it, ",{}", name);
        }
        for (auto name : S::velocity_names) {
            fmt::format_to(it, ",{}", name);
        }
        if (exact_ != nullptr) {
            for (auto name : S::position_names) {
                // "x_m" -> "x_exact_m"
                fmt::format_to(it, ",{}_exact_m", name.substr(0, name.size() - 2));
            }
            fmt::format_to(it, ",err_m");
        }
        buffer_.push_back('\n');
    }

    /// Called with n = 0, 1, 2, ... (as the time loop does): rows n = 0, every, 2·every, ... are kept, found
    /// by a comparison rather than a division per step.
    void operator()(std::int64_t n, double t_s, const St& s) {
        if (n == next_row_) {
            row(t_s, s);
            last_written_ = n;
            next_row_ = n + every_;
        }
    }

    /// The next state that gets a row (for a stretch of states without one).
    std::int64_t next_row() const { return next_row_; }

    /// The last row is kept whatever `every` says; then everything buffered is written.
    void finish(std::int64_t n, double t_s, const St& s) {
        if (last_written_ != n) {
            row(t_s, s);
        }
        flush();
    }

    void flush() {
        out_.write(buffer_.data(), buffer_.size());
        buffer_.clear();
    }

private:
    static constexpr std::size_t flush_bytes = std::size_t{1} << 16;
    /// The longest shortest-round-trip form of a double, "-2.2250738585072014e-308", and its separator.
    static constexpr std::size_t max_value_chars = 25;
    /// A row's worst case: t, x, v, the exact x and the error.
    static constexpr std::size_t max_row_chars = (2 + 3 * std::size_t{S::dim}) * max_value_chars;

    /// The values of a row are gathered first, then written in one loop: each in fmt's shortest round-trip
    /// form, its format compiled (FMT_COMPILE) and written through a plain pointer into room reserved for
    /// the row, fmt's fastest use (no format string parsed, no capacity checked per value). One loop, not
    /// one inlined copy of the formatting per column, keeps the row's code small; out of line, since the
    /// row is rare and the time loops inline the rest of the CSV's observer.
    [[gnu::noinline]] void row(double t_s, const St& s) {
        std::array<double, 2 + 3 * S::dim> values;
        std::size_t count = 0;
        values[count++] = t_s;
        for (int i = 0; i < S::dim; ++i) {
            values[count++] = s.x(i);
        }
        for (int i = 0; i < S::dim; ++i) {
            values[count++] = s.v(i);
        }
        if (exact_ != nullptr) {
            for (int i = 0; i < S::dim; ++i) {
                values[count++] = exact_->exact().x(i);
            }
            values[count++] = exact_->error_m();
        }
        const std::size_t size = buffer_.size();
        buffer_.resize(size + max_row_chars);
        char* p = buffer_.data() + size;
        for (std::size_t k = 0; k < count; ++k) {
            // +0.0 is "0", as fmt writes it, but without fmt: a shot at azimuth 0 has z and vz zero at
            // every row, and fmt takes 12 ns for a zero (a third of a 17-digit value's time). -0.0 goes
            // through fmt ("-0").
            if (std::bit_cast<std::uint64_t>(values[k]) == 0) {
                *p++ = '0';
            } else {
                p = fmt::format_to(p, FMT_COMPILE("{}"), values[k]);
            }
            *p++ = k + 1 < count ? ',' : '\n';
        }
        buffer_.resize(static_cast<std::size_t>(p - buffer_.data()));
        if (buffer_.size() >= flush_bytes) {
            flush();
        }
    }

    OutputFile& out_;
    std::int64_t every_;
    const Reference* exact_;
    std::int64_t last_written_ = -1;
    std::int64_t next_row_ = 0;
    fmt::memory_buffer buffer_;
};

} // namespace odesim
