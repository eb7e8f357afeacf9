// State of a particle scene: position and velocity as fixed-size Eigen vectors.
// D = 3 for the cannon, D = 1 for the spring; nothing here allocates.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace odesim {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

/// Position x (m) and velocity v (m/s) of one particle.
///
/// For D = 1 each half starts a 16-byte slot of its own. Side by side (x at byte 0, v at byte 8), the
/// spring's two doubles looked to g++ (12, -O3) like one vector: it packed every step's update as
/// (x, v) += h·(v', a), which adds a shuffle to the step's chain and unpacks v again for the next
/// acceleration (spring, explicit Euler 5.4 ns a step against clang's 4.9, symplectic Euler 6.7 against
/// 5.4). Apart, both compilers keep x and v in scalar registers. For D = 3 the layout is Eigen's own.
template <int D>
struct State {
    alignas(D == 1 ? 16 : alignof(Vec<D>)) Vec<D> x = Vec<D>::Zero();
    alignas(D == 1 ? 16 : alignof(Vec<D>)) Vec<D> v = Vec<D>::Zero();
};

/// The acceleration of a scene is affine in the state: a(x, v) = Ax·x + Av·v + a0.
/// Implicit methods and the stability analysis use these blocks of the Jacobian.
template <int D>
struct Linearisation {
    Mat<D> dadx = Mat<D>::Zero(); ///< ∂a/∂x (1/s²)
    Mat<D> dadv = Mat<D>::Zero(); ///< ∂a/∂v (1/s)
    Vec<D> a0 = Vec<D>::Zero();   ///< a(0, 0) (m/s²)
};

/// Calls f(a, b) on the components of s in pairs: within x and within v as they lie in registers, and for
/// an odd D the last x and the last v each paired with itself ((x0, x1), (v0, v1), (x2, x2), (v2, v2) for
/// the cannon; (x, x), (v, v) for the spring). Paired with each other, (x2, v2) as one vector, they led
/// clang to keep x2 and v2 in one register through the whole step, shuffled apart and together again on
/// the step's chain of dependent operations at every step: explicit Euler took 4.67 ns a step on the
/// cannon and 4.86 on the spring, against 3.60 and 3.84 with the pairs apart (clang 14; g++ 3.8 to 4.0
/// and 3.9 either way).
template <int D, class F>
[[gnu::always_inline]] inline void for_each_pair(const State<D>& s, F&& f) {
    for (int i = 0; i + 1 < D; i += 2) {
        f(s.x(i), s.x(i + 1));
        f(s.v(i), s.v(i + 1));
    }
    if constexpr (D % 2 == 1) {
        f(s.x(D - 1), s.x(D - 1));
        f(s.v(D - 1), s.v(D - 1));
    }
}

/// A value inside a step (D = 1) made a scalar of its own register, as an empty asm's operand (keep_scalar
/// of a state, below, says why that costs nothing), where clang would pair it with a value of the same
/// shape computed beside it. The trapezoid's two accelerations,
/// a(x, v) + a(x + h/2·v, 0), were packed into one register, (x, x + h/2·v) multiplied by ω² as a pair and
/// unpacked to be summed, on the step's chain: spring at dt 1e-4 s, 10.1 -> 8.5 ns a step (g++ 8.5), the
/// cannon unchanged (clang 14).
template <int D>
[[gnu::always_inline]] inline void keep_scalar(Vec<D>& a) {
    if constexpr (D == 1) {
        asm("" : "+x"(a(0)));
    }
}

/// Between two steps of a fixed-step loop (core/integrate.hpp), a component is made a scalar of its own
/// register, as an empty asm's operand, so that clang cannot carry it into the next step packed with
/// another. clang 14's SLP vectorizer otherwise pairs the step's last updates (x += h·(..), v += h·(..))
/// in one register and keeps them so around the loop; every acceleration then unpacks the pair on the
/// step's chain of dependent operations, and every update packs it again. The asm emits no instruction
/// (the component already lives in an SSE register), and g++, which keeps them apart anyway, is unchanged.
/// Which component, measured per loop (ns a step, clang, cannon at dt 1e-5 s, spring at 1e-4 s):
/// - the spring's x, in every loop: midpoint 10.6 -> 8.2, Heun 11.8 -> 9.0, the tableau loop's rk38
///   26.9 -> 16.9 and dopri5 46.5 -> 36.1, RK4 16.1 either way (with v made scalar too, RK4 took 17.9: its
///   stages' updates pair x and v to their gain);
/// - the cannon's last x, x(2) (the odd one, which no pair holds), in the unrolled loop of one- and
///   two-stage steps (`short_steps`): Heun 9.1 -> 7.6 and Verlet 8.3 -> 7.7, the others within 2 %. In the
///   tableau loop it cost rk38 7 % and dopri5 16 %, so that loop keeps clang's own choice.
template <bool short_steps, int D>
[[gnu::always_inline]] inline void keep_scalar(State<D>& s) {
    if constexpr (D == 1) {
        keep_scalar(s.x);
    } else if constexpr (D == 3 && short_steps) {
        asm("" : "+x"(s.x(2)));
    }
}

/// True when every component is finite and below `limit` in magnitude.
///
/// Always inlined: it is called after every step, and g++ (12, -O3) keeps it out of line on its own, a
/// call per step that costs it more than the step itself for explicit Euler on the cannon (2.4 × clang's
/// ns_per_step). Inlined, its few vector operations schedule among the step's.
template <int D>
[[gnu::always_inline]] inline bool is_bounded(const State<D>& s, double limit) {
    // The predicate is one comparison per component, `|c| < limit`, so that NaN fails it. The components
    // are taken in pairs, as two-lane vectors (the GCC and clang vector extension), without branches: a
    // chain of them splits the scheduling of the step around it (about 25 % of an RK4 cannon step,
    // measured with odesim_bench).
    using Pair = double __attribute__((vector_size(16)));
    using Mask = long long __attribute__((vector_size(16)));
    const Pair lim = {limit, limit};
    // First the sum of the pairs' magnitudes, lane by lane, against the limit. A sum of non-negative
    // doubles is at least each of its terms (rounding is monotone), so a sum below the limit puts every
    // component below it; NaN and infinity carry into the sum and fail (as does a sum that overflows, or
    // reaches the limit, with every term below it: the comparisons below then decide). For the cannon that
    // is four masks, three additions and one comparison, where the comparisons themselves take four
    // comparisons and three ors: fewer operations beside the step's own chain of dependent ones.
    Pair sum = {0.0, 0.0};
    bool first = true;
    for_each_pair(s, [&](double a, double b) {
        const Pair magnitude = {std::abs(a), std::abs(b)};
        sum = first ? magnitude : sum + magnitude;
        first = false;
    });
    const Mask below = sum < lim;
    if ((below[0] & below[1]) != 0) [[likely]] {
        return true;
    }
    // Near the limit, or not finite: the comparisons themselves.
    Mask failed = {0, 0};
    for_each_pair(s, [&](double a, double b) { failed |= ~(Pair{std::abs(a), std::abs(b)} < lim); });
    return (failed[0] | failed[1]) == 0;
}

} // namespace odesim
