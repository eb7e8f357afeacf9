// odeint_gxx: the benchmark's references (odeint's runge_kutta4 and euler through both drivers, its
// runge_kutta4_classic, and the hand-written RK4 loop) compiled by g++ -O3, which makes odeint's range
// algebra about 2.5 times faster than clang does: odesim_bench runs this program and takes, for each
// reference, the faster of the two compilers, so that no ratio is flattered by the compiler odesim happens to
// be built with.
//
//   odeint_gxx DRAG_RATE_PER_S GRAVITY_MPS2 X Y Z VX VY VZ DT_S STEPS
// prints one line per driver, "name ns_per_step x y z vx vy vz" (the state after STEPS steps, in shortest
// round-trip form, for odesim_bench's same-work check). Every parameter is read from the command line, so
// none can be folded into a constant. Timing: runs repeated until at least 0.3 s and 7 runs, median.
//
//   odeint_gxx ... STEPS DRIVER RUNS
// times DRIVER alone (one of the names above): RUNS runs of STEPS steps, and prints their total time in
// nanoseconds. odesim_bench runs this as one iteration of a benchmark, so that Google Benchmark interleaves
// the g++ references' repetitions with its own (--benchmark_enable_random_interleaving).
//
//   odeint_gxx ... STEPS fairness RUNS
// the fairness check's figures: for each reference, "name harness_ns example_ns", the fastest of RUNS
// alternate runs of the harness form and of the same stepper written as in odeint's examples.
#include "references.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

namespace {

using odesim::bench::Array6;
using odesim::bench::CannonSystem;
using odesim::bench::Reference;
using odesim::bench::references;

/// The full run's line for one reference: its median ns per step and the state it ends in.
void time_driver(const Reference& r, const CannonSystem& system, const Array6& y0, double dt_s,
                 std::int64_t steps) {
    using clock = std::chrono::steady_clock;
    std::vector<double> ns_per_step;
    Array6 y = y0;
    const clock::time_point start = clock::now();
    while (ns_per_step.size() < 7 || clock::now() - start < std::chrono::milliseconds(300)) {
        const clock::time_point t0 = clock::now();
        y = r.harness(system, y0, dt_s, steps);
        const clock::time_point t1 = clock::now();
        ns_per_step.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                              static_cast<double>(steps));
    }
    std::sort(ns_per_step.begin(), ns_per_step.end());
    std::printf("%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", r.name, ns_per_step[ns_per_step.size() / 2],
                y[0], y[1], y[2], y[3], y[4], y[5]);
}

/// RUNS runs of one reference, their total time in nanoseconds (and the sum of their final x, so that the
/// runs cannot be optimised away) on stdout.
void time_runs(const Reference& r, const CannonSystem& system, const Array6& y0, double dt_s,
               std::int64_t steps, long runs) {
    using clock = std::chrono::steady_clock;
    double total_ns = 0.0;
    double sink = 0.0;
    for (long run = 0; run < runs; ++run) {
        const clock::time_point t0 = clock::now();
        const Array6 y = r.harness(system, y0, dt_s, steps);
        const clock::time_point t1 = clock::now();
        total_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
        sink += y[0];
    }
    std::printf("%.17g %.17g\n", total_ns, sink);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 11 && argc != 13) {
        std::fprintf(
            stderr,
            "usage: odeint_gxx DRAG_RATE_PER_S GRAVITY_MPS2 X Y Z VX VY VZ DT_S STEPS [DRIVER RUNS]\n");
        return 2;
    }
    const CannonSystem system{std::strtod(argv[1], nullptr), std::strtod(argv[2], nullptr)};
    Array6 y0;
    for (std::size_t i = 0; i < 6; ++i) {
        y0[i] = std::strtod(argv[3 + i], nullptr);
    }
    const double dt_s = std::strtod(argv[9], nullptr);
    const std::int64_t steps = std::strtoll(argv[10], nullptr, 10);
    if (argc == 13) {
        const std::string_view name = argv[11];
        const long runs = std::strtol(argv[12], nullptr, 10);
        if (name == "fairness") {
            const odesim::bench::ExampleInputs in{system.drag_rate_per_s, system.gravity_mps2, y0, dt_s,
                                                  steps};
            for (const Reference& r : references) {
                const odesim::bench::Fairness f = odesim::bench::time_fairness(r, in, static_cast<int>(runs));
                std::printf("%s %.17g %.17g\n", r.name, f.harness_ns, f.example_ns);
            }
            return 0;
        }
        for (const Reference& r : references) {
            if (r.name == name) {
                time_runs(r, system, y0, dt_s, steps, runs);
                return 0;
            }
        }
        std::fprintf(stderr, "odeint_gxx: unknown driver '%s'\n", argv[11]);
        return 2;
    }
    for (const Reference& r : references) {
        time_driver(r, system, y0, dt_s, steps);
    }
    return 0;
}
