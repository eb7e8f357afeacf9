// The long run's measured energy drift, energy oscillation and phase error against their theory from R(iy)
// or M(h), for every built-in and library method on the undamped spring.
#include "analysis/drift.hpp"

#include "cli/base/tableau_methods.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace odesim {
namespace {

std::vector<AnyMethod> every_method() {
    std::vector<AnyMethod> out = all_methods();
    for (const TableauRk& t : library_tableaus()) {
        out.emplace_back(t);
    }
    return out;
}

/// Measured within 5 % of theory where theory's figure is resolvable (above 10⁻⁹ per period, round-off's
/// size over a run); where it is below, as small as round-off and `allowed` leave it.
void expect_as_theory(double measured, double theory, const char* what, double allowed = 1e-9) {
    if (std::abs(theory) > 1e-9) {
        EXPECT_NEAR(measured, theory, 0.05 * std::abs(theory)) << what;
    } else {
        EXPECT_LT(std::abs(measured), std::max(1e-9, allowed)) << what;
    }
}

// y = ω·dt = 0.17 (dt = 0.1 s, ω = √3/s), 1000 periods: Euler gains energy (|R(iy)|² = 1 + y²) and
// diverges before the end; the others are stable there.
TEST(Drift, MeasuredAsTheoryForEveryMethod) {
    const Spring spring{SpringParams{}};
    const double dt = 0.1;
    for (const AnyMethod& m : every_method()) {
        SCOPED_TRACE(std::string(info(m).name));
        const DriftTheory theory = drift_theory(m, spring, dt);
        ASSERT_TRUE(theory.energy_drift_per_period && theory.energy_oscillation &&
                    theory.phase_error_per_period_rad);
        const DriftMeasured measured = measure_drift(m, spring, dt, 1000);
        EXPECT_EQ(measured.diverged, info(m).name == "euler");
        // without drift, a bounded oscillation's line may tilt: by less than 1 % of it over the 1000 periods
        expect_as_theory(measured.energy_drift_per_period, *theory.energy_drift_per_period, "drift",
                         1e-5 * *theory.energy_oscillation);
        expect_as_theory(measured.phase_error_per_period_rad, *theory.phase_error_per_period_rad, "phase");
        expect_as_theory(measured.energy_oscillation, *theory.energy_oscillation, "oscillation");
    }
}

// Over 10⁵ periods the symplectic methods' energy stays within their modified energy's band, whose
// half-range theory gives: ½·ln(1/(1 − y²/4)) for Verlet, ½·ln((1 + y/2)/(1 − y/2)) for symplectic Euler.
TEST(Drift, SymplecticMethodsKeepTheirEnergyBoundedOverAHundredThousandPeriods) {
    const Spring spring{SpringParams{}};
    const double dt = 0.1;
    const double y = std::sqrt(3.0) * dt;
    const std::vector<std::pair<AnyMethod, double>> cases{
        {AnyMethod(Verlet{}), 0.5 * std::log(1.0 / (1.0 - y * y / 4))},
        {AnyMethod(SymplecticEuler{}), 0.5 * std::log((1.0 + y / 2) / (1.0 - y / 2))}};
    for (const auto& [m, half_range] : cases) {
        SCOPED_TRACE(std::string(info(m).name));
        EXPECT_NEAR(*drift_theory(m, spring, dt).energy_oscillation, half_range, 1e-12);
        const DriftMeasured measured = measure_drift(m, spring, dt, 100'000);
        EXPECT_FALSE(measured.diverged);
        EXPECT_NEAR(measured.energy_oscillation, half_range, 0.05 * half_range);
        EXPECT_LT(measured.energy_error_max_rel,
                  std::exp(2.0 * half_range) - 1.0 + 1e-9); // bounded: no drift
        EXPECT_LT(std::abs(measured.energy_drift_per_period), 1e-9);
        // the phase: 2·asin(y/2) − y per step, for both
        EXPECT_NEAR(measured.phase_error_per_period_rad, (2 * std::asin(y / 2) - y) * spring.period_s() / dt,
                    1e-3 * std::abs(2 * std::asin(y / 2) - y) * spring.period_s() / dt);
    }
}

// The samples lie at the periods round(10^(j/10)) and on the run's own line: RK4's energy error at period k
// is e^(k·drift) − 1, its phase error k times the phase error per period (both to the fits' accuracy).
TEST(Drift, SeriesSamplesTheSameRun) {
    const Spring spring{SpringParams{}};
    const AnyMethod rk4{Rk4{}};
    const std::vector<DriftSample> s = drift_series(rk4, spring, 0.1, 1000);
    std::vector<std::int64_t> expected; // 1, 2, 3, 4, 5, 6, 8, 10, 13, 16, 20, ..., 794, 1000
    for (int j = 0; j <= 30; ++j) {
        const auto k = static_cast<std::int64_t>(std::lround(std::pow(10.0, j / 10.0)));
        if (expected.empty() || expected.back() != k) {
            expected.push_back(k);
        }
    }
    std::vector<std::int64_t> periods;
    for (const DriftSample& d : s) {
        periods.push_back(d.period);
        EXPECT_GE(d.t_s, static_cast<double>(d.period) * spring.period_s());
        EXPECT_LT(d.t_s, static_cast<double>(d.period) * spring.period_s() + 0.1);
    }
    EXPECT_EQ(periods, expected);
    const DriftMeasured m = measure_drift(rk4, spring, 0.1, 1000);
    for (const DriftSample& d : s) {
        const double k = d.t_s / spring.period_s();
        EXPECT_NEAR(d.energy_error_rel, std::expm1(k * m.energy_drift_per_period),
                    1e-3 * std::abs(d.energy_error_rel));
        EXPECT_NEAR(d.phase_error_rad, k * m.phase_error_per_period_rad, 1e-3 * std::abs(d.phase_error_rad));
    }
}

} // namespace
} // namespace odesim
