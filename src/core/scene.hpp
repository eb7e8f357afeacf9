// The Scene concepts: what the time loop, the methods and the analysis may ask of a scene.
#pragma once

#include "core/state.hpp"

#include <concepts>

namespace odesim {

/// A scene is a second-order system x'' = a(x, x') with a closed-form solution: all an explicit method
/// and the comparison with the closed form need.
template <class S>
concept Scene = requires(const S& scene, const typename S::StateType& s, double t_s) {
    { S::dim } -> std::convertible_to<int>;
    { scene.acceleration(s.x, s.v) } -> std::same_as<Vec<S::dim>>;
    { scene.initial_state() } -> std::same_as<typename S::StateType>;
    { scene.exact(t_s) } -> std::same_as<typename S::StateType>;
};

/// A scene whose acceleration is affine in the state, a(x, v) = Ax·x + Av·v + a0, and which says so by
/// giving these blocks. The implicit methods, Verlet's exact velocity update and the linear stability
/// theory solve with them: on a scene that is not affine they would be wrong, so they require this.
template <class S>
concept AffineScene = Scene<S> && requires(const S& scene) {
    { scene.linearisation() } -> std::same_as<Linearisation<S::dim>>;
};

/// f(y) = (v, a(x, v)) as a state.
template <Scene S>
typename S::StateType derivative(const S& scene, const typename S::StateType& y) {
    typename S::StateType f;
    f.x = y.v;
    f.v = scene.acceleration(y.x, y.v);
    return f;
}

} // namespace odesim
