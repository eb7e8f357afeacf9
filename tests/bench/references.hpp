// What the benchmark compares odesim's loop with: Boost.Odeint's steppers and a hand-written RK4 loop,
// all on the cannon written as a first-order system with std::array<double, 6> state.
#pragma once

#include "scenes/cannon.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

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
// compiled on its own and none is folded into the benchmark harness.

/// odeint's steppers on the cannon's state.
using OdeintRk4 = boost::numeric::odeint::runge_kutta4<Array6>;
/// Its hand-unrolled RK4 (same coefficients): with either compiler the fastest of odeint's RK4 variants here.
using OdeintRk4Classic = boost::numeric::odeint::runge_kutta4_classic<Array6>;
using OdeintEuler = boost::numeric::odeint::euler<Array6>;

// integrate_n_steps takes the stepper by value, and copying it copies odeint's scratch arrays before
// their first use: GCC's -Wuninitialized then reports them (a false positive in Boost.Odeint's code,
// which writes them before reading). Off for this driver.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/// `steps` steps of an odeint Stepper through odeint's own driver, integrate_n_steps (t_n = n·dt).
template <class Stepper, class System>
[[gnu::noinline]] void odeint_n_steps(const System& system, Array6& y, double dt_s, std::int64_t steps) {
    boost::numeric::odeint::integrate_n_steps(Stepper{}, system, y, 0.0, dt_s,
                                              static_cast<std::size_t>(steps));
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

/// `steps` steps of an odeint Stepper through a plain do_step loop, t_n = n·dt: odeint's fastest driver
/// for a fixed step (integrate_n_steps adds an observer call and its own bookkeeping per step).
template <class Stepper, class System>
[[gnu::noinline]] void odeint_do_step(const System& system, Array6& y, double dt_s, std::int64_t steps) {
    Stepper stepper;
    for (std::int64_t n = 0; n < steps; ++n) {
        stepper.do_step(system, y, static_cast<double>(n) * dt_s, dt_s);
    }
}

/// The floor: classical RK4 on y' = f(y) written out with plain arrays, no library, no checks:
///   k1 = f(y), k2 = f(y + h/2·k1), k3 = f(y + h/2·k2), k4 = f(y + h·k3),
///   y_{n+1} = y + h/6·k1 + h/3·k2 + h/3·k3 + h/6·k4,
/// the sum accumulated as the stages come (as odeint also does), so that only h/6·k4 is left once the
/// last stage is known: the step is a chain of dependent operations, and this is its shortest form.
/// The system and the state are local copies, so that nothing goes through memory inside the loop.
template <class System>
[[gnu::noinline]] void hand_rk4(const System& system, Array6& state, double h, std::int64_t steps) {
    const System f = system;
    const double h2 = 0.5 * h;
    const double h3 = h / 3.0;
    const double h6 = h / 6.0;
    Array6 y = state;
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
    state = y;
}

} // namespace odesim::bench
