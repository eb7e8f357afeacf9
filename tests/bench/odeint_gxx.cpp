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

template <class Driver>
void time_driver(const char* name, Driver driver, const CannonSystem& system, const Array6& y0, double dt_s,
                 std::int64_t steps) {
    using clock = std::chrono::steady_clock;
    std::vector<double> ns_per_step;
    Array6 y = y0;
    const clock::time_point start = clock::now();
    while (ns_per_step.size() < 7 || clock::now() - start < std::chrono::milliseconds(300)) {
        y = y0;
        const clock::time_point t0 = clock::now();
        driver(system, y, dt_s, steps);
        const clock::time_point t1 = clock::now();
        ns_per_step.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() /
                              static_cast<double>(steps));
    }
    std::sort(ns_per_step.begin(), ns_per_step.end());
    std::printf("%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", name, ns_per_step[ns_per_step.size() / 2],
                y[0], y[1], y[2], y[3], y[4], y[5]);
}

} // namespace

/// RUNS runs of DRIVER, their total time in nanoseconds on stdout.
template <class Driver>
void time_runs(Driver driver, const CannonSystem& system, const Array6& y0, double dt_s, std::int64_t steps,
               long runs) {
    using clock = std::chrono::steady_clock;
    double total_ns = 0.0;
    double sink = 0.0;
    for (long r = 0; r < runs; ++r) {
        Array6 y = y0;
        const clock::time_point t0 = clock::now();
        driver(system, y, dt_s, steps);
        const clock::time_point t1 = clock::now();
        total_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
        sink += y[0];
    }
    std::printf("%.17g %.17g\n", total_ns, sink);
}

int main(int argc, char** argv) {
    if (argc != 11 && argc != 13) {
        std::fprintf(stderr,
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
    using namespace odesim::bench;
    if (argc == 13) {
        const std::string_view driver = argv[11];
        const long runs = std::strtol(argv[12], nullptr, 10);
        if (driver == "runge_kutta4/integrate_n_steps") {
            time_runs(odeint_n_steps<OdeintRk4, CannonSystem>, system, y0, dt_s, steps, runs);
        } else if (driver == "runge_kutta4/do_step") {
            time_runs(odeint_do_step<OdeintRk4, CannonSystem>, system, y0, dt_s, steps, runs);
        } else if (driver == "runge_kutta4_classic/do_step") {
            time_runs(odeint_do_step<OdeintRk4Classic, CannonSystem>, system, y0, dt_s, steps, runs);
        } else if (driver == "euler/integrate_n_steps") {
            time_runs(odeint_n_steps<OdeintEuler, CannonSystem>, system, y0, dt_s, steps, runs);
        } else if (driver == "euler/do_step") {
            time_runs(odeint_do_step<OdeintEuler, CannonSystem>, system, y0, dt_s, steps, runs);
        } else if (driver == "hand_rk4") {
            time_runs(hand_rk4<CannonSystem>, system, y0, dt_s, steps, runs);
        } else {
            std::fprintf(stderr, "odeint_gxx: unknown driver '%s'\n", argv[11]);
            return 2;
        }
        return 0;
    }
    time_driver("runge_kutta4/integrate_n_steps", odeint_n_steps<OdeintRk4, CannonSystem>, system, y0, dt_s,
                steps);
    time_driver("runge_kutta4/do_step", odeint_do_step<OdeintRk4, CannonSystem>, system, y0, dt_s, steps);
    time_driver("runge_kutta4_classic/do_step", odeint_do_step<OdeintRk4Classic, CannonSystem>, system, y0,
                dt_s, steps);
    time_driver("euler/integrate_n_steps", odeint_n_steps<OdeintEuler, CannonSystem>, system, y0, dt_s,
                steps);
    time_driver("euler/do_step", odeint_do_step<OdeintEuler, CannonSystem>, system, y0, dt_s, steps);
    time_driver("hand_rk4", hand_rk4<CannonSystem>, system, y0, dt_s, steps);
    return 0;
}
