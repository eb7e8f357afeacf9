// Trajectory CSV: an observer that writes one row per kept step, buffered, shortest round-trip numbers.
#pragma once

#include "core/scene.hpp"
#include "io/output_file.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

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

    void operator()(std::int64_t n, double t_s, const St& s) {
        if (n % every_ == 0) {
            row(t_s, s);
            last_written_ = n;
        }
    }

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

    /// One value in fmt's shortest round-trip form, its format compiled (FMT_COMPILE): no format string
    /// is parsed per value. next_value puts a comma before it.
    void value(double v) { fmt::format_to(std::back_inserter(buffer_), FMT_COMPILE("{}"), v); }
    void next_value(double v) {
        buffer_.push_back(',');
        value(v);
    }

    void row(double t_s, const St& s) {
        value(t_s);
        for (int i = 0; i < S::dim; ++i) {
            next_value(s.x(i));
        }
        for (int i = 0; i < S::dim; ++i) {
            next_value(s.v(i));
        }
        if (exact_ != nullptr) {
            for (int i = 0; i < S::dim; ++i) {
                next_value(exact_->exact().x(i));
            }
            next_value(exact_->error_m());
        }
        buffer_.push_back('\n');
        if (buffer_.size() >= flush_bytes) {
            flush();
        }
    }

    OutputFile& out_;
    std::int64_t every_;
    const Reference* exact_;
    std::int64_t last_written_ = -1;
    fmt::memory_buffer buffer_;
};

} // namespace odesim
