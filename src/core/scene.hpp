// The Scene concept: what the time loop, the methods and the analysis may ask of a scene.
#pragma once

#include "core/state.hpp"

#include <concepts>

namespace odesim {

/// A scene is a second-order system x'' = a(x, x') with a closed-form solution.
template <class S>
concept Scene = requires(const S& scene, const typename S::StateType& s, double t_s) {
    { S::dim } -> std::convertible_to<int>;
    { scene.acceleration(s.x, s.v) } -> std::same_as<Vec<S::dim>>;
    { scene.initial_state() } -> std::same_as<typename S::StateType>;
    { scene.exact(t_s) } -> std::same_as<typename S::StateType>;
    { scene.linearisation() } -> std::same_as<Linearisation<S::dim>>;
};

} // namespace odesim
