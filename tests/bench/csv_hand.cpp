// csv_hand: the hand-written program a trajectory run of the CLI is measured against (odesim_bench). It
// does the same job with nothing else: the drag-free cannon stepped by classical RK4 at a fixed dt from
// t = 0 until the first state below the ground, each row "t,x,y,z,vx,vy,vz" formatted by fmt in shortest
// round-trip form into a 64 KiB buffer written with fwrite. Each value's format is compiled (FMT_COMPILE)
// and written through a plain pointer into room reserved for the row: fmt's fastest use (about 10 %
// faster here than one compiled format per row through a back_inserter), as odesim's writer does.
//
//   csv_hand VX VY VZ GRAVITY_MPS2 DT_S PATH     (prints the number of rows written on stdout)
// Every parameter comes from the command line, so that none is folded into a constant.
#include <fmt/compile.h>
#include <fmt/format.h>

#include <array>
#include <cstdio>
#include <cstdlib>

namespace {

using Array6 = std::array<double, 6>;

/// y' = (v, 0, -g, 0): the drag-free cannon as a first-order system.
Array6 slope(const Array6& y, double g) {
    return {y[3], y[4], y[5], 0.0, -g, 0.0};
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 7) {
        std::fprintf(stderr, "usage: csv_hand VX VY VZ GRAVITY_MPS2 DT_S PATH\n");
        return 2;
    }
    Array6 y{0.0,
             0.0,
             0.0,
             std::strtod(argv[1], nullptr),
             std::strtod(argv[2], nullptr),
             std::strtod(argv[3], nullptr)};
    const double g = std::strtod(argv[4], nullptr);
    const double h = std::strtod(argv[5], nullptr);
    std::FILE* out = std::fopen(argv[6], "wb");
    if (out == nullptr) {
        std::perror(argv[6]);
        return 1;
    }
    constexpr std::size_t flush_bytes = std::size_t{1} << 16;
    fmt::memory_buffer buffer;
    long rows = 0;
    for (long n = 0;; ++n) {
        // Room for the row's worst case (each value at most 24 characters and its separator), then each
        // value written through a plain pointer: fmt's fastest use.
        const std::size_t size = buffer.size();
        buffer.resize(size + 7 * 25);
        char* p = fmt::format_to(buffer.data() + size, FMT_COMPILE("{}"), static_cast<double>(n) * h);
        for (double v : y) {
            *p++ = ',';
            p = fmt::format_to(p, FMT_COMPILE("{}"), v);
        }
        *p++ = '\n';
        buffer.resize(static_cast<std::size_t>(p - buffer.data()));
        ++rows;
        if (buffer.size() >= flush_bytes) {
            std::fwrite(buffer.data(), 1, buffer.size(), out);
            buffer.clear();
        }
        if (n > 0 && y[1] < 0.0) {
            break;
        }
        const Array6 k1 = slope(y, g);
        Array6 stage;
        for (std::size_t i = 0; i < 6; ++i) {
            stage[i] = y[i] + 0.5 * h * k1[i];
        }
        const Array6 k2 = slope(stage, g);
        for (std::size_t i = 0; i < 6; ++i) {
            stage[i] = y[i] + 0.5 * h * k2[i];
        }
        const Array6 k3 = slope(stage, g);
        for (std::size_t i = 0; i < 6; ++i) {
            stage[i] = y[i] + h * k3[i];
        }
        const Array6 k4 = slope(stage, g);
        for (std::size_t i = 0; i < 6; ++i) {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    std::fwrite(buffer.data(), 1, buffer.size(), out);
    std::fclose(out);
    std::printf("%ld\n", rows);
    return 0;
}
