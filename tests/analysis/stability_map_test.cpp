// The measured stability map: where the theory is clear (|R(z)| more than 0.02 from 1), a run of the map's
// spring is bounded exactly where |R(z)| < 1, for every method with a stability function (built-in and
// library tableaus); the partitioned methods, which have none, are bounded on the imaginary axis below
// Im z = 2 and unbounded beyond it (ω·dt < 2, the leapfrog limit).
#include "analysis/stability_map.hpp"

#include "cli/base/tableau_methods.hpp"
#include "support.hpp"

#include <complex>
#include <string>

namespace odesim::test {
namespace {

template <class M>
MapPoint map_point(const M& method, std::complex<double> z) {
    return measure_map_point(z, 1000, [&](const Spring& spring, const Horizon& h, TenthsObserver& obs) {
        return integrate(method, spring, 1.0, h, NoEvent{}, obs);
    });
}

/// Every point of a 31 × 31 grid over the map's default quarter, -4 <= Re z <= 0, 0 <= Im z <= 4, where
/// |R(z)| is more than 0.02 away from 1: measured bounded iff |R(z)| < 1. Returns how many were compared.
template <class M, class R>
int expect_map_agrees_with_theory(const M& method, const R& stability, const std::string& name) {
    int compared = 0;
    for (int i = 0; i <= 30; ++i) {
        for (int j = 0; j <= 30; ++j) {
            const std::complex<double> z(-4.0 + 4.0 * i / 30.0, 4.0 * j / 30.0);
            const double r = std::abs(stability(z));
            if (std::abs(r - 1.0) <= 0.02) {
                continue;
            }
            ++compared;
            const MapPoint p = map_point(method, z);
            EXPECT_EQ(p.bounded, r < 1.0)
                << name << " at z = " << z << ": |R| = " << r << ", growth " << p.growth_per_step;
        }
    }
    return compared;
}

template <class M>
class StabilityMap : public ::testing::Test {};
TYPED_TEST_SUITE(StabilityMap, AllMethods);

TYPED_TEST(StabilityMap, MeasuredAgreesWithTheoryWhereTheoryIsClear) {
    using M = TypeParam;
    if constexpr (HasStabilityFunction<M>) {
        const int compared = expect_map_agrees_with_theory(
            M{}, [](std::complex<double> z) { return M::stability(z); }, std::string(M::name));
        EXPECT_GT(compared, 800) << "most of the grid is clear of |R| = 1";
    }
}

TYPED_TEST(StabilityMap, PartitionedMethodsHoldTheImaginaryAxisBelowTwo) {
    using M = TypeParam;
    if constexpr (!HasStabilityFunction<M>) {
        for (double y = 0.1; y < 1.95; y += 0.1) {
            EXPECT_TRUE(map_point(M{}, {0.0, y}).bounded) << M::name << " at Im z = " << y;
        }
        for (double y = 2.05; y <= 4.0; y += 0.1) {
            EXPECT_FALSE(map_point(M{}, {0.0, y}).bounded) << M::name << " at Im z = " << y;
        }
    }
}

TEST(StabilityMap, LibraryTableausAgreeWithTheirStabilityFunction) {
    for (const char* name :
         {"ralston", "ssprk3", "rk38", "dopri5", "gauss-legendre-4", "radau-iia-3", "sdirk2"}) {
        const TableauRk t = *library_tableau(name);
        expect_map_agrees_with_theory(
            t, [&](std::complex<double> z) { return t.stability(z); }, name);
    }
}

} // namespace
} // namespace odesim::test
