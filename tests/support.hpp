// Test helpers: run a method on a scene and measure its error against the closed form.
#pragma once

#include "analysis/comparison.hpp"
#include "core/ground_impact.hpp"
#include "core/integrate.hpp"
#include "methods/registry.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace odesim::test {

template <class Variant>
struct TypesOf;
template <class... M>
struct TypesOf<std::variant<M...>> {
    using type = ::testing::Types<M...>;
};

/// Every method of the registry, for typed tests: a method added there is tested here.
using AllMethods = TypesOf<BuiltinMethod>::type;

/// Largest position error of a run against the closed form: the cannon's to ground impact (ground_impact)
/// or over the horizon, the spring's over the horizon; the run's status in `status` if given. Compiled once
/// (support.cpp), for every method.
double max_error(const AnyMethod& method, const Cannon& cannon, double dt_s, const Horizon& horizon,
                 bool ground_impact, Status* status = nullptr);
double max_error(const AnyMethod& method, const Spring& spring, double dt_s, const Horizon& horizon,
                 Status* status = nullptr);

/// Largest position error over a cannon flight to ground impact.
template <Method M>
double cannon_max_error(const Cannon& cannon, double dt_s) {
    Status status{};
    const double e = max_error(AnyMethod{M{}}, cannon, dt_s, Horizon{}, true, &status);
    EXPECT_EQ(status, Status::landed);
    return e;
}

/// Largest position error of a spring run over [0, t_end_s].
template <Method M>
double spring_max_error(const Spring& spring, double dt_s, double t_end_s) {
    Horizon h;
    h.t_end_s = t_end_s;
    Status status{};
    const double e = max_error(AnyMethod{M{}}, spring, dt_s, h, &status);
    EXPECT_EQ(status, Status::completed);
    return e;
}

/// Least-squares slope of log(error) against log(dt).
inline double loglog_slope(const std::vector<double>& dt, const std::vector<double>& err) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    const double n = static_cast<double>(dt.size());
    for (std::size_t i = 0; i < dt.size(); ++i) {
        const double x = std::log(dt[i]);
        const double y = std::log(err[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace odesim::test
