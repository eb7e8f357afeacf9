// What the benchmark compares odesim's loop with: Boost.Odeint's steppers and a hand-written RK4 loop,
// all on the cannon written as a first-order system with std::array<double, 6> state.
#pragma once

#include "scenes/cannon.hpp"

#include <boost/numeric/odeint.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <limits>

namespace odesim::bench {

/// y = (x, y, z, vx, vy, vz) in m and m/s.
using Array6 = std::array<double, 6>;

/// The cannon's ODE as an odeint user writes it, from the same parameters as odesim's Cannon:
///   x' = v,  v' = -k·v + g,  k = b/m (1/s), g = (0, -g, 0) (m/s²).
struct CannonSystem {
    double drag_rate_per_s;
    double gravity_mps2;

    CannonSystem(double drag_rate, double gravity) : drag_rate_per_s(drag_rate), gravity_mps2(gravity) {}
    explicit CannonSystem(const CannonParams& p)
        : CannonSystem(p.drag_kg_per_s / p.mass_kg, p.gravity_mps2) {}

    void operator()(const Array6& y, Array6& dydt, double /*t_s*/) const {
        dydt[0] = y[3];
        dydt[1] = y[4];
        dydt[2] = y[5];
        dydt[3] = -drag_rate_per_s * y[3];
        dydt[4] = -drag_rate_per_s * y[4] - gravity_mps2;
        dydt[5] = -drag_rate_per_s * y[5];
    }
};

/// The scene's initial state (x = 0, v = muzzle velocity) as an Array6.
inline Array6 initial_array(const Cannon& cannon) {
    const Cannon::StateType s = cannon.initial_state();
    return {s.x(0), s.x(1), s.x(2), s.v(0), s.v(1), s.v(2)};
}

// Each driver below, like odesim::integrate, is one out-of-line call per run, so that every loop is
// compiled on its own and none is folded into the benchmark harness. It is handed the system and the
// initial state by value and returns the final state: both are locals of the timed function, as in an
// odeint user's program, so that the compiler may keep them in registers from step to step. (Passed by
// reference, next to a system whose doubles might alias it, odeint's state went through memory at every
// step: 2 to 4 times slower, the form no user writes.) Each has a twin below, example_*, written as
// odeint's own examples are, which the benchmark's fairness check times against it.
//
// Each is also flattened (every call inside it inlined): g++ inlines odeint's do_step into a function
// only where it is called from one place, as in a user's program, which steps with one stepper at one
// place; here, with each stepper used by several drivers, it would call do_step out of line, 3 times
// slower for runge_kutta4 (62 ns a step against 21 on the 2-core machine). Flattened, every reference is
// odeint at its fastest whatever the number of drivers in the program.
//
// Every driver returns its whole final state, which the benchmark checks against odesim's: a loop whose
// result only x feeds is timed without y and z, which the compiler drops as dead code (12 ns a step for
// runge_kutta4, not 21).

/// odeint's steppers on the cannon's state.
using OdeintRk4 = boost::numeric::odeint::runge_kutta4<Array6>;
/// Its hand-unrolled RK4 (same coefficients).
using OdeintRk4Classic = boost::numeric::odeint::runge_kutta4_classic<Array6>;
using OdeintEuler = boost::numeric::odeint::euler<Array6>;
/// Its Dormand–Prince 5(4), whose do_step at a fixed step reuses the last stage (first same as last).
using OdeintDopri5 = boost::numeric::odeint::runge_kutta_dopri5<Array6>;

/// A reference driver: `steps` steps of dt_s from y0 (t_n = n·dt), the state it ends in.
template <class System>
using DriverOf = Array6 (*)(System system, Array6 y0, double dt_s, std::int64_t steps);

// integrate_n_steps takes the stepper by value, and copying it copies odeint's scratch arrays before
// their first use: GCC's -Wuninitialized then reports them (a false positive in Boost.Odeint's code,
// which writes them before reading). Off for this driver and its twin.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/// `steps` steps of an odeint Stepper through odeint's own driver, integrate_n_steps (t_n = n·dt).
template <class Stepper, class System>
[[gnu::noinline, gnu::flatten]] Array6 odeint_n_steps(System system, Array6 y0, double dt_s,
                                                      std::int64_t steps) {
    Array6 y = y0;
    boost::numeric::odeint::integrate_n_steps(Stepper{}, system, y, 0.0, dt_s,
                                              static_cast<std::size_t>(steps));
    return y;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

/// `steps` steps of an odeint Stepper through a plain do_step loop, t_n = n·dt: odeint's fastest driver
/// for a fixed step (integrate_n_steps adds an observer call and its own bookkeeping per step).
template <class Stepper, class System>
[[gnu::noinline, gnu::flatten]] Array6 odeint_do_step(System system, Array6 y0, double dt_s,
                                                      std::int64_t steps) {
    Stepper stepper;
    Array6 y = y0;
    for (std::int64_t n = 0; n < steps; ++n) {
        stepper.do_step(system, y, static_cast<double>(n) * dt_s, dt_s);
    }
    return y;
}

/// odeint's controlled Dormand–Prince 5(4) as its users write it: make_controlled(atol, rtol,
/// runge_kutta_dopri5) through integrate_adaptive from 0 to t_end_s, the first step dt0_s; the final state
/// and the steps it accepted (integrate_adaptive's count).
struct AdaptiveEnd {
    Array6 y;
    std::int64_t accepted_steps;
};
[[gnu::noinline, gnu::flatten]] inline AdaptiveEnd odeint_dopri5_adaptive(CannonSystem system, Array6 y0,
                                                                          double t_end_s, double dt0_s,
                                                                          double atol, double rtol) {
    namespace odeint = boost::numeric::odeint;
    Array6 y = y0;
    const std::size_t steps =
        odeint::integrate_adaptive(odeint::make_controlled(atol, rtol, odeint::runge_kutta_dopri5<Array6>()),
                                   system, y, 0.0, t_end_s, dt0_s);
    return {y, static_cast<std::int64_t>(steps)};
}

/// The floor: classical RK4 on y' = f(y) written out with plain arrays, no library, no checks:
///   k1 = f(y), k2 = f(y + h/2·k1), k3 = f(y + h/2·k2), k4 = f(y + h·k3),
///   y_{n+1} = y + h/6·k1 + h/3·k2 + h/3·k3 + h/6·k4,
/// the sum accumulated as the stages come (as odeint also does), so that only h/6·k4 is left once the
/// last stage is known: the step is a chain of dependent operations, and this is its shortest form.
template <class System>
inline Array6 hand_rk4_loop(const System& f, Array6 y, double h, std::int64_t steps) {
    const double h2 = 0.5 * h;
    const double h3 = h / 3.0;
    const double h6 = h / 6.0;
    for (std::int64_t n = 0; n < steps; ++n) {
        Array6 k;
        Array6 stage;
        Array6 next;
        f(y, k, 0.0);
        for (std::size_t i = 0; i < 6; ++i) {
            next[i] = y[i] + h6 * k[i];
            stage[i] = y[i] + h2 * k[i];
        }
        f(stage, k, 0.0);
        for (std::size_t i = 0; i < 6; ++i) {
            next[i] += h3 * k[i];
            stage[i] = y[i] + h2 * k[i];
        }
        f(stage, k, 0.0);
        for (std::size_t i = 0; i < 6; ++i) {
            next[i] += h3 * k[i];
            stage[i] = y[i] + h * k[i];
        }
        f(stage, k, 0.0);
        for (std::size_t i = 0; i < 6; ++i) {
            y[i] = next[i] + h6 * k[i];
        }
    }
    return y;
}

template <class System>
[[gnu::noinline, gnu::flatten]] Array6 hand_rk4(System system, Array6 y0, double h, std::int64_t steps) {
    return hand_rk4_loop(system, y0, h, steps);
}

// --- the same steppers written as in odeint's own examples ---------------------------------------------
// (libs/numeric/odeint/examples/harmonic_oscillator.cpp, lorenz.cpp: the system a functor holding its
// parameters by value, built where it is used; the state a local std::array filled in place; the stepper
// a local; a do_step loop or integrate_n_steps.) The parameters come from example_numbers, volatiles
// that the program sets before it times, so that each is read at run time and none folds into a constant.
// Each twin is flattened like its reference: in a user's program, with one stepper used at one place,
// g++ inlines do_step unasked, and the twin is then odeint at its fastest.

/// The inputs of the example forms: drag rate (1/s), g (m/s²), the initial state, dt (s), steps.
struct ExampleInputs {
    double drag_rate_per_s;
    double gravity_mps2;
    Array6 y0;
    double dt_s;
    std::int64_t steps;
};
inline volatile double example_numbers[9];
inline volatile std::int64_t example_steps;

inline void set_example_inputs(const ExampleInputs& in) {
    example_numbers[0] = in.drag_rate_per_s;
    example_numbers[1] = in.gravity_mps2;
    for (std::size_t i = 0; i < 6; ++i) {
        example_numbers[2 + i] = in.y0[i];
    }
    example_numbers[8] = in.dt_s;
    example_steps = in.steps;
}

/// An example's inputs, each read once from its volatile.
struct ExampleRead {
    CannonSystem cannon{example_numbers[0], example_numbers[1]};
    Array6 x{example_numbers[2], example_numbers[3], example_numbers[4],
             example_numbers[5], example_numbers[6], example_numbers[7]};
    double dt = example_numbers[8];
    std::int64_t steps = example_steps;
};

template <class Stepper>
[[gnu::noinline, gnu::flatten]] Array6 example_do_step() {
    ExampleRead in;
    Array6 x = in.x;
    Stepper stepper;
    for (std::int64_t n = 0; n < in.steps; ++n) {
        stepper.do_step(in.cannon, x, static_cast<double>(n) * in.dt, in.dt);
    }
    return x;
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
template <class Stepper>
[[gnu::noinline, gnu::flatten]] Array6 example_n_steps() {
    ExampleRead in;
    Array6 x = in.x;
    boost::numeric::odeint::integrate_n_steps(Stepper{}, in.cannon, x, 0.0, in.dt,
                                              static_cast<std::size_t>(in.steps));
    return x;
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

[[gnu::noinline, gnu::flatten]] inline Array6 example_hand_rk4() {
    ExampleRead in;
    return hand_rk4_loop(in.cannon, in.x, in.dt, in.steps);
}

/// A reference and its example twin, under the name the benchmark gives it.
struct Reference {
    const char* name;
    DriverOf<CannonSystem> harness;
    Array6 (*example)();
};

/// Every reference, in the order the benchmark and odeint_gxx list them.
inline constexpr Reference references[] = {
    {"runge_kutta4/integrate_n_steps", odeint_n_steps<OdeintRk4, CannonSystem>, example_n_steps<OdeintRk4>},
    {"runge_kutta4/do_step", odeint_do_step<OdeintRk4, CannonSystem>, example_do_step<OdeintRk4>},
    {"runge_kutta4_classic/do_step", odeint_do_step<OdeintRk4Classic, CannonSystem>,
     example_do_step<OdeintRk4Classic>},
    {"euler/integrate_n_steps", odeint_n_steps<OdeintEuler, CannonSystem>, example_n_steps<OdeintEuler>},
    {"euler/do_step", odeint_do_step<OdeintEuler, CannonSystem>, example_do_step<OdeintEuler>},
    {"hand_rk4", hand_rk4<CannonSystem>, example_hand_rk4},
};

/// The fairness check's figures for one reference: the fastest of `runs` runs of each form, in ns a step.
struct Fairness {
    double harness_ns;
    double example_ns;
};

/// Times the harness form and the example form of `r` alternately, `runs` times each, on the inputs
/// `in`; fastest of each (noise only adds time). The harness must not be slower than the example by more
/// than fairness_tolerance: a slower harness would flatter whatever is compared with it.
inline constexpr double fairness_tolerance = 1.10;
inline Fairness time_fairness(const Reference& r, const ExampleInputs& in, int runs) {
    using clock = std::chrono::steady_clock;
    set_example_inputs(in);
    const CannonSystem system{in.drag_rate_per_s, in.gravity_mps2};
    double harness = std::numeric_limits<double>::infinity();
    double example = harness;
    double sink = 0.0;
    for (int i = 0; i < runs; ++i) {
        const clock::time_point t0 = clock::now();
        sink += r.harness(system, in.y0, in.dt_s, in.steps)[0];
        const clock::time_point t1 = clock::now();
        sink += r.example()[0];
        const clock::time_point t2 = clock::now();
        harness = std::min(harness, std::chrono::duration<double, std::nano>(t1 - t0).count());
        example = std::min(example, std::chrono::duration<double, std::nano>(t2 - t1).count());
    }
    const volatile double keep = sink;
    static_cast<void>(keep);
    const auto steps = static_cast<double>(in.steps);
    return {harness / steps, example / steps};
}

} // namespace odesim::bench
