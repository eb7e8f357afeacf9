// The Method concept: a stateless one-step integrator with its name, order, cost and stability.
#pragma once

#include "core/scene.hpp"
#include "core/tableau.hpp"

#include <complex>
#include <concepts>
#include <string_view>

namespace odesim {

/// A method's step() is the innermost kernel of the time loop: always inlined into it. In a translation
/// unit that instantiates many loops GCC's stack-frame growth limit otherwise keeps RK4's step out of
/// line, and the call costs more than the step.
#define ODESIM_STEP [[gnu::always_inline]] static inline

/// Every method declares
///   name, order, stages (acceleration evaluations per step), implicit, symplectic, summary;
///   step(scene, state, dt): advances the state by dt in place, allocating nothing;
///   optionally prepare(scene, dt): a stepper for steps of dt with what they share computed once (see
///   PreparedMethodFor below; the time loop uses it when there is one).
/// Runge–Kutta methods also give their stability function R(z), z = λ·dt, for y' = λ·y;
/// the partitioned methods (symplectic Euler, Verlet) have no scalar R(z) and give instead the
/// 2×2 amplification matrix of the test oscillator x'' = -ω²·x - γ·x'.
template <class M>
concept Method = requires {
    { M::name } -> std::convertible_to<std::string_view>;
    { M::summary } -> std::convertible_to<std::string_view>;
    { M::order } -> std::convertible_to<int>;
    { M::stages } -> std::convertible_to<int>;
    { M::implicit } -> std::convertible_to<bool>;
    { M::symplectic } -> std::convertible_to<bool>;
};

/// A method that can step scene S: its step() accepts it (the affine-only methods refuse a Scene that is
/// not an AffineScene).
template <class M, class S>
concept MethodFor = Method<M> && Scene<S> && requires(const S& scene, typename S::StateType& s, double h) {
    M::step(scene, s, h);
};

/// For a prepared stepper's step(): always inlined into the loop, as ODESIM_STEP is.
#define ODESIM_PREPARED_STEP [[gnu::always_inline]] inline

/// For a loop whose every call is to be inlined: g++ otherwise leaves Eigen's small operations out of line
/// in a long loop (core/adaptive.hpp's). Nothing under AddressSanitizer or ThreadSanitizer, whose builds
/// check and do not time.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ODESIM_FLATTEN
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ODESIM_FLATTEN
#endif
#endif
#ifndef ODESIM_FLATTEN
#define ODESIM_FLATTEN __attribute__((flatten))
#endif

/// For a lambda that is part of a step (a stage's body in an unrolled loop): always inlined, written after
/// its parameter list.
#define ODESIM_INLINE_LAMBDA __attribute__((always_inline))

/// A method whose step of a fixed size h can be prepared once per run: M::prepare(scene, h) returns a
/// stepper whose step(scene, state) advances the state by h as M::step(scene, state, h) does, with what
/// is the same at every step computed once (the implicit methods and Verlet factor their matrix, which
/// on an affine scene depends on h only).
template <class M, class S>
concept PreparedMethodFor = MethodFor<M, S> && requires(const S& scene, typename S::StateType& s, double h) {
    M::prepare(scene, h).step(scene, s);
};

/// The stepper of a method with nothing to prepare: M::step with a fixed h.
template <class M>
struct FixedStep {
    double h;
    template <class S>
    ODESIM_PREPARED_STEP void step(const S& scene, typename S::StateType& s) const {
        M::step(scene, s, h);
    }
};

/// The stepper the time loop uses for steps of h on this scene.
template <class M, class S>
requires MethodFor<M, S>
auto stepper(const S& scene, double h) {
    if constexpr (PreparedMethodFor<M, S>) {
        return M::prepare(scene, h);
    } else {
        return FixedStep<M>{h};
    }
}

/// R(z) of an explicit Runge–Kutta method of order p with p stages (p ≤ 4): the Taylor polynomial of e^z,
///   R(z) = Σ_{k=0..p} z^k/k! = 1 + z·(1 + z·(1/2! + … + z·(1/(p-1)! + z/p!))),  by Horner's rule.
template <int P>
std::complex<double> taylor_stability(std::complex<double> z) {
    static_assert(P >= 1 && P <= 4, "an explicit method of order > 4 needs more stages than its order");
    constexpr double factorial[] = {1.0, 1.0, 2.0, 6.0, 24.0};
    std::complex<double> r = 1.0 / factorial[P - 1] + z / factorial[P];
    for (int k = P - 2; k >= 0; --k) {
        r = 1.0 / factorial[k] + z * r;
    }
    return r;
}

/// Runge–Kutta methods that give their Butcher tableau (the partitioned methods have none).
template <class M>
concept HasTableau = Method<M> && requires {
    { M::tableau() } -> std::same_as<Tableau>;
};

/// Methods whose stability on y' = λ·y is a scalar function R(z).
template <class M>
concept HasStabilityFunction = Method<M> && requires(std::complex<double> z) {
    { M::stability(z) } -> std::same_as<std::complex<double>>;
};

} // namespace odesim
