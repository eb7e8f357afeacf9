// What every command needs of a scene: the SceneSetup concept, which each scene's setup file meets, and
// the checks all of them share.
#pragma once

#include "analysis/comparison.hpp"
#include "cli/base/errors.hpp"
#include "cli/scenes/scene_flags.hpp"
#include "core/integrate.hpp"
#include "io/summary.hpp"
#include "methods/registry.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace odesim::cli {

/// An error norm a study reports besides the trajectory's: its name, the summary key that holds it, and
/// the scale it is measured against (m), or why there is none.
struct ExtraNorm {
    std::string_view name;
    std::string_view key;
    std::optional<double> scale_m;
    std::string_view no_scale_note;
};

/// A scene as the commands see it, built once from its flags, outside every loop. Its setup file gives:
///   name, description    the scene's subcommand and the [section] of its scenario files;
///   Flags, flags()       the values of its flags and its flag table (cli/scene_flags.hpp);
///   SceneType, EventType the scene (with its trajectory columns' names) and what ends a run; a scene whose
///   acceleration is not affine (not an
///                        AffineScene) runs the methods that need only the acceleration (runs_on), has no
///                        linear theory (no step modes, no stability limits), and no study but a run;
///   span_s, span_text    the time a run must cover, for step checks, and how messages name it;
///   horizon, event       what the time loop is given;
///   mean_rel_error_pct   the scene's relative error;
///   add_fields           the summary keys of the scene, after the common ones;
///   sweep_key            the one scene key a sweep row carries;
///   extra_norm           the order study's second norm, if the scene has one;
///   motion_scale_m, motion_scale_text, verdict_error_m
///                        what a run's verdict judges: its error (m) against the motion's scale (m).
template <class T>
concept SceneSetup = requires(const T& setup, const typename T::Flags& flags, Summary& s, const Outcome& o,
                              const Comparison<typename T::SceneType>& c, std::int64_t n) {
    { T::name } -> std::convertible_to<std::string_view>;
    { T::description } -> std::convertible_to<std::string_view>;
    { T::sweep_key } -> std::convertible_to<std::string_view>;
    { T::flags() } -> std::convertible_to<std::span<const SceneFlag<typename T::Flags>>>;
    requires Scene<typename T::SceneType>;
    // The trajectory's columns: the names of the position's and the velocity's components.
    requires T::SceneType::position_names.size() == T::SceneType::dim;
    requires T::SceneType::velocity_names.size() == T::SceneType::dim;
    T(flags);
    { setup.scene } -> std::convertible_to<const typename T::SceneType&>;
    { setup.flags_given } -> std::convertible_to<const typename T::Flags&>;
    { setup.span_s() } -> std::same_as<double>;
    { setup.span_text() } -> std::same_as<std::string>;
    { setup.horizon(n) } -> std::same_as<Horizon>;
    { setup.event() } -> std::same_as<typename T::EventType>;
    { setup.mean_rel_error_pct(c) } -> std::same_as<double>;
    setup.add_fields(s, o, c);
    { setup.extra_norm() } -> std::same_as<std::optional<ExtraNorm>>;
    { setup.motion_scale_m() } -> std::same_as<double>;
    { T::motion_scale_text } -> std::convertible_to<std::string_view>;
    { setup.verdict_error_m(o, c) } -> std::same_as<double>;
};

/// Declares the scene's flags on a (sub)command.
template <SceneSetup Setup>
void add_scene_flags(CLI::App& app, typename Setup::Flags& flags) {
    add_scene_flags<typename Setup::Flags>(app, flags, Setup::flags());
}

/// The scene's parameters as columns (for sweeps that concatenate rows).
template <SceneSetup Setup>
void add_parameter_columns(Summary& s, const Setup& setup) {
    add_parameter_columns<typename Setup::Flags>(s, setup.flags_given, Setup::flags());
}

/// Why a run over span_s (described as `what`) cannot take steps of dt_s, or "" when it can: the step is
/// longer than the run, or the run needs more than max_steps of them.
std::string step_refusal(double span_s, const std::string& what, double dt_s, std::int64_t max_steps);

/// Refuses a method the scene cannot run (runs_on): one that solves with the linearisation, on a scene
/// that is not affine.
template <SceneSetup Setup>
void check_method(const AnyMethod& method) {
    using S = typename Setup::SceneType;
    if (!runs_on<S>(method)) {
        std::string allowed;
        for (const AnyMethod& m : all_methods()) {
            if (runs_on<S>(m)) {
                allowed += fmt::format("{}{}", allowed.empty() ? "" : ", ", info(m).name);
            }
        }
        throw UsageError(fmt::format("--method: '{}' solves with the scene's linearisation, and the {}'s "
                                     "acceleration is not affine; allowed: {}, or an explicit tableau",
                                     info(method).name, Setup::name, allowed));
    }
}

/// Refuses steps the scene cannot take (step_refusal), naming the first.
template <SceneSetup Setup>
void check_steps(const Setup& setup, const std::vector<double>& steps, std::int64_t max_steps) {
    for (double dt : steps) {
        if (const std::string why = step_refusal(setup.span_s(), setup.span_text(), dt, max_steps);
            !why.empty()) {
            throw UsageError(why);
        }
    }
}

} // namespace odesim::cli
