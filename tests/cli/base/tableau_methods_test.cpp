// Methods as tableaus: the library's files (src/methods/tableaus/) have their known orders, stability
// functions and limits; the built-in Runge–Kutta methods' tableaus agree with what the methods declare;
// a tableau file that declares a refuted order, or is not consistent, is refused.
#include "cli/base/tableau_methods.hpp"

#include "analysis/comparison.hpp"
#include "core/ground_impact.hpp"
#include "support.hpp"

#include <Eigen/QR>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace odesim::test {
namespace {

const std::filesystem::path library = ODESIM_TABLEAU_LIBRARY;

Tableau library_file(const std::string& name) {
    return load_tableau((library / (name + ".toml")).string()).tableau();
}

TEST(TableauLibrary, EveryFileHasItsKnownOrderAndItsName) {
    const std::map<std::string, int> known = {{"ralston", 2},
                                              {"kutta3", 3},
                                              {"heun3", 3},
                                              {"ssprk3", 3},
                                              {"rk38", 4},
                                              {"ralston4", 4},
                                              {"dopri5", 5},
                                              {"butcher6", 6},
                                              {"gauss-legendre-4", 4},
                                              {"gauss-legendre-6", 6},
                                              {"radau-iia-3", 3},
                                              {"radau-iia-5", 5},
                                              {"lobatto-iiic-2", 2},
                                              {"sdirk2", 2},
                                              {"sdirk3", 3},
                                              {"heun-euler", 2},
                                              {"bogacki-shampine", 3},
                                              {"fehlberg45", 4},
                                              {"cash-karp", 5},
                                              {"tsitouras5", 5},
                                              {"tr-bdf2", 2}};
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(library)) {
        ++files;
        const std::string stem = entry.path().stem().string();
        ASSERT_TRUE(known.contains(stem)) << entry.path() << " is not in this test's list";
        const Tableau t = load_tableau(entry.path().string()).tableau(); // its declared order is checked too
        EXPECT_EQ(t.name, stem);
        EXPECT_EQ(analyse(t).order, known.at(stem)) << stem;
        EXPECT_FALSE(t.summary.empty()) << stem;
    }
    EXPECT_EQ(files, static_cast<int>(known.size()));
}

// The embedded orders the pairs' papers publish: p(p̂) as their names give them.
TEST(TableauLibrary, EveryPairHasItsPublishedEmbeddedOrder) {
    const std::map<std::string, std::pair<int, int>> pairs = {
        {"heun-euler", {2, 1}}, {"bogacki-shampine", {3, 2}}, {"fehlberg45", {4, 5}}, {"cash-karp", {5, 4}},
        {"dopri5", {5, 4}},     {"tsitouras5", {5, 4}},       {"tr-bdf2", {2, 3}}};
    int found = 0;
    for (const TableauRk& m : library_tableaus()) {
        const Tableau& t = m.tableau();
        const TableauAnalysis a = analyse(t);
        ASSERT_EQ(t.is_pair(), pairs.contains(t.name))
            << t.name << ": a pair not in this test's list, or no b_hat";
        if (!t.is_pair()) {
            EXPECT_FALSE(a.embedded.has_value()) << t.name;
            continue;
        }
        ++found;
        ASSERT_TRUE(a.embedded.has_value()) << t.name;
        EXPECT_EQ(a.order, pairs.at(t.name).first) << t.name;
        EXPECT_EQ(a.embedded->order, pairs.at(t.name).second) << t.name;
        // The embedded method's real-axis limit is its own R's: that of the tableau with b̂ as b.
        EXPECT_EQ(a.embedded->real_axis_limit, stability(embedded_tableau(t)).real_axis_limit) << t.name;
    }
    EXPECT_EQ(found, static_cast<int>(pairs.size()));
    // At least six explicit pairs and one diagonally implicit.
    EXPECT_EQ(kind(library_tableau("tr-bdf2")->tableau()), TableauKind::diagonally_implicit);
}

// A known stable interval: Heun–Euler's embedded method is explicit Euler, whose R(z) = 1 + z is stable on
// [−2, 0], as Heun's own R = 1 + z + z²/2 is.
TEST(TableauLibrary, HeunEulersEmbeddedMethodIsEuler) {
    const TableauAnalysis a = analyse(library_tableau("heun-euler")->tableau());
    ASSERT_TRUE(a.embedded && a.embedded->real_axis_limit);
    EXPECT_NEAR(*a.embedded->real_axis_limit, 2.0, 1e-9);
    EXPECT_NEAR(*a.stability.real_axis_limit, 2.0, 1e-9);
}

TEST(TableauLibrary, TheCompiledInLibraryIsTheFiles) {
    const std::vector<TableauRk> compiled = library_tableaus();
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(library)) {
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    ASSERT_EQ(compiled.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        const TableauRk from_file = load_tableau(files[i].string());
        const std::string& name = from_file.tableau().name;
        EXPECT_EQ(compiled[i].name(), name);
        EXPECT_EQ(from_file.name(), name + " (" + files[i].string() + ")")
            << "a file's method names its path";
        EXPECT_EQ(compiled[i].tableau().a, from_file.tableau().a) << name;
        EXPECT_EQ(compiled[i].tableau().b, from_file.tableau().b) << name;
        EXPECT_EQ(compiled[i].tableau().c, from_file.tableau().c) << name;
        ASSERT_TRUE(library_tableau(name).has_value());
    }
    EXPECT_FALSE(library_tableau("rk4").has_value()) << "a built-in, not a library tableau";
}

TEST(TableauLibrary, KnownStableIntervals) {
    const double sqrt3 = std::sqrt(3.0);
    const double two_sqrt2 = 2.0 * std::sqrt(2.0);
    for (const char* name : {"kutta3", "heun3", "ssprk3"}) {
        const TableauAnalysis a = analyse(library_file(name));
        EXPECT_NEAR(*a.stability.real_axis_limit, 2.5127, 5e-5) << name;
        EXPECT_NEAR(*a.stability.imag_axis_limit, sqrt3, 1e-9) << name;
    }
    for (const char* name : {"rk38", "ralston4"}) {
        const TableauAnalysis a = analyse(library_file(name));
        EXPECT_NEAR(*a.stability.real_axis_limit, 2.7853, 5e-5) << name;
        EXPECT_NEAR(*a.stability.imag_axis_limit, two_sqrt2, 1e-9) << name;
    }
    EXPECT_NEAR(*analyse(library_file("dopri5")).stability.real_axis_limit, 3.3066, 5e-5);
}

TEST(TableauLibrary, Dopri5IsTheQuinticTaylorPolynomialPlusZ6Over600) {
    const Tableau t = library_file("dopri5");
    for (const std::complex<double> z :
         {std::complex<double>(-1.0, 0.0), {-2.5, 1.0}, {0.3, -0.7}, {-3.0, 2.0}}) {
        std::complex<double> taylor = 0.0;
        std::complex<double> term = 1.0;
        for (int k = 0; k <= 5; ++k) {
            taylor += term;
            term *= z / static_cast<double>(k + 1);
        }
        const std::complex<double> expected = taylor + std::pow(z, 6) / 600.0;
        EXPECT_NEAR(std::abs(*stability_function(t, z) - expected), 0.0, 1e-12 * std::abs(expected)) << z;
    }
}

TEST(TableauLibrary, AAndLStability) {
    struct Expect {
        const char* name;
        bool a_stable;
        bool l_stable;
    };
    for (const Expect& e : {Expect{"gauss-legendre-4", true, false}, Expect{"gauss-legendre-6", true, false},
                            Expect{"radau-iia-3", true, true}, Expect{"radau-iia-5", true, true},
                            Expect{"lobatto-iiic-2", true, true}, Expect{"sdirk2", true, true},
                            Expect{"sdirk3", true, false}, Expect{"rk38", false, false}}) {
        const TableauAnalysis a = analyse(library_file(e.name));
        EXPECT_EQ(a.stability.a_stable, e.a_stable) << e.name;
        EXPECT_EQ(a.stability.l_stable, e.l_stable) << e.name;
        if (e.a_stable) {
            EXPECT_FALSE(a.stability.real_axis_limit.has_value()) << e.name << ": the whole negative axis";
        }
    }
}

/// The largest position error of a tableau method's run against the closed form (to ground impact on the
/// cannon).
double max_error(const TableauRk& m, const Cannon& cannon, double dt_s, const Horizon& horizon) {
    return test::max_error(AnyMethod{m}, cannon, dt_s, horizon, true);
}
double max_error(const TableauRk& m, const Spring& spring, double dt_s, const Horizon& horizon) {
    return test::max_error(AnyMethod{m}, spring, dt_s, horizon);
}

/// Errors of steps halving: the four smallest, of eight halving from dt_hi, whose error is above 10⁻¹³ m
/// (a thousand times the round-off of positions near 1 m), where the error is nearest its asymptotic form
/// and round-off leaves it room, even at sixth order.
struct Convergence {
    std::vector<double> dts;
    std::vector<double> errs;
};

template <class S>
Convergence convergence(const TableauRk& m, const S& scene, double dt_hi, const Horizon& horizon) {
    Convergence all;
    for (double dt = dt_hi; all.dts.size() < 8; dt /= 2) {
        all.dts.push_back(dt);
        all.errs.push_back(max_error(m, scene, dt, horizon));
    }
    std::size_t end = 0;
    while (end < all.errs.size() && all.errs[end] > 1e-13) {
        ++end;
    }
    EXPECT_GE(end, 4U) << m.name() << ": fewer than four steps above round-off";
    end = std::max<std::size_t>(end, 4);
    const auto first = static_cast<std::ptrdiff_t>(end) - 4;
    const auto last = static_cast<std::ptrdiff_t>(end);
    return {{all.dts.begin() + first, all.dts.begin() + last},
            {all.errs.begin() + first, all.errs.begin() + last}};
}

/// The order p shows in the errors: the log-log slope over the three smallest steps is p to 0.15; or, for
/// a method whose next term is still large down to round-off (the slope above p: Tsitouras's pair, whose
/// h^p coefficient is made small), the errors are C_p·h^p + C_{p+1}·h^{p+1} to 3 % over the four steps
/// (a least-squares fit of e/h^p, linear in h), with the h^p term at least a third of the smallest step's.
void expect_order(const Convergence& c, int p, const std::string& what) {
    const double slope =
        test::loglog_slope({c.dts.begin() + 1, c.dts.end()}, {c.errs.begin() + 1, c.errs.end()});
    if (slope <= p + 0.15) {
        EXPECT_NEAR(slope, p, 0.15) << what;
        return;
    }
    Eigen::MatrixXd x(4, 2);
    Eigen::VectorXd y(4);
    for (int i = 0; i < 4; ++i) {
        const double h = c.dts[static_cast<std::size_t>(i)];
        x(i, 0) = 1.0;
        x(i, 1) = h;
        y(i) = c.errs[static_cast<std::size_t>(i)] / std::pow(h, p);
    }
    const Eigen::Vector2d coef = x.colPivHouseholderQr().solve(y);
    const Eigen::VectorXd fit = x * coef;
    for (int i = 0; i < 4; ++i) {
        EXPECT_NEAR(fit(i) / y(i), 1.0, 0.03) << what << ": slope " << slope << ", e/h^p " << y.transpose();
    }
    EXPECT_GE(coef(0), y(3) / 3.0) << what << ": the h^" << p << " term is not there (slope " << slope << ")";
}

TEST(TableauLibrary, MeasuredOrdersOnBothScenesAreTheComputedOnes) {
    for (const auto& entry : std::filesystem::directory_iterator(library)) {
        const TableauRk m = load_tableau(entry.path().string());
        CannonParams cp;
        cp.drag_kg_per_s = 50.0;
        expect_order(convergence(m, Cannon(cp), 0.064, Horizon{}), m.order(),
                     std::string(m.name()) + " on the cannon");
        SpringParams sp;
        sp.damping_kg_per_s = 3.0;
        Horizon h;
        h.t_end_s = 10.0;
        expect_order(convergence(m, Spring(sp), 0.64, h), m.order(),
                     std::string(m.name()) + " on the spring");
    }
}

/// The built-in Runge–Kutta methods' tableaus: their order, stages and R(z) are what the methods declare.
template <class M>
class BuiltinTableau : public ::testing::Test {};
TYPED_TEST_SUITE(BuiltinTableau, test::AllMethods);

TYPED_TEST(BuiltinTableau, AgreesWithTheMethod) {
    using M = TypeParam;
    if constexpr (HasTableau<M>) {
        const Tableau t = M::tableau();
        EXPECT_EQ(t.name, M::name);
        EXPECT_EQ(analyse(t).order, M::order);
        EXPECT_EQ(t.stages(), M::stages);
        EXPECT_EQ(kind(t) != TableauKind::explicit_, M::implicit);
        for (const std::complex<double> z : {std::complex<double>(-0.5, 0.0), {-1.5, 0.8}, {0.2, 2.0}}) {
            EXPECT_NEAR(std::abs(*stability_function(t, z) - M::stability(z)), 0.0, 1e-13) << z;
        }
    } else {
        static_assert(!HasStabilityFunction<M>, "a method with R(z) but no tableau: give it one");
        EXPECT_TRUE(M::symplectic) << "only the partitioned methods have no tableau";
    }
}

/// A file in a fresh temporary folder.
std::string write_file(const std::string& name, const std::string& text) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "odesim-tableau-test";
    std::filesystem::create_directories(dir);
    const std::filesystem::path path = dir / name;
    std::ofstream(path) << text;
    return path.string();
}

std::string refusal(const std::string& path) {
    try {
        load_tableau(path);
    } catch (const TableauFileError& e) {
        return e.what();
    }
    ADD_FAILURE() << path << " was accepted";
    return {};
}

TEST(LoadTableau, RefusesADeclaredOrderTheConditionsRefuteWithBothNumbers) {
    const std::string path =
        write_file("claims3.toml", "[tableau]\nname = \"r\"\na = [[0, 0], [\"2/3\", 0]]\n"
                                   "b = [\"1/4\", \"3/4\"]\norder = 3\n");
    const std::string message = refusal(path);
    EXPECT_NE(message.find(path + ": tableau.order: 3 declared, but the order conditions give 2"),
              std::string::npos)
        << message;
}

TEST(LoadTableau, RefusesAMethodThatIsNotConsistent) {
    const std::string path = write_file("half.toml", "[tableau]\nname = \"h\"\na = [[0]]\nb = [0.5]\n");
    const std::string message = refusal(path);
    EXPECT_NE(
        message.find(path + ": tableau.b: the weights sum to 0.5, so the method is not consistent (order 0)"),
        std::string::npos)
        << message;
}

TEST(LoadTableau, PassesOnTheFilesRefusalOfItsForm) {
    const std::string path = write_file("bad.toml", "[tableau]\nname = \"x\"\n");
    EXPECT_NE(refusal(path).find(path + ": tableau.a: missing"), std::string::npos);
}

} // namespace
} // namespace odesim::test
