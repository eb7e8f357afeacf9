// The trajectory CSV writer: its header, which rows it keeps, and that every value is fmt's shortest
// round-trip form, whatever its length, across the 64 KiB flushes.
#include "io/trajectory_csv.hpp"

#include "analysis/comparison.hpp"
#include "scenes/cannon.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace odesim {
namespace {

namespace fs = std::filesystem;

using Csv = TrajectoryCsv<Cannon, Comparison<Cannon>>;

struct TrajectoryCsvTest : ::testing::Test {
    fs::path path = fs::temp_directory_path() /
                    fs::path("odesim-csv-" + std::to_string(::getpid()) + "-" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".csv");
    void TearDown() override { fs::remove(path); }

    /// The file's lines, the header first.
    std::vector<std::string> lines() const {
        std::ifstream in(path);
        std::vector<std::string> out;
        for (std::string line; std::getline(in, line);) {
            out.push_back(line);
        }
        return out;
    }

    /// Writes rows n = 0..last (state components all equal to `value`, t = n) with `every`.
    void write(std::int64_t last, std::int64_t every, double value, const Comparison<Cannon>* exact) {
        OutputFile out(path.string());
        Csv csv(out, every, exact);
        Cannon::StateType s;
        s.x.setConstant(value);
        s.v.setConstant(value);
        for (std::int64_t n = 0; n <= last; ++n) {
            csv(n, static_cast<double>(n), s);
        }
        csv.finish(last, static_cast<double>(last), s);
        out.commit();
    }
};

TEST_F(TrajectoryCsvTest, HeaderNamesTheSceneColumnsAndTheExactOnes) {
    write(0, 1, 0.0, nullptr);
    EXPECT_EQ(lines().at(0), "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps");
    const Cannon cannon{CannonParams{}};
    Comparison<Cannon> comparison(cannon);
    comparison(0, 0.0, cannon.initial_state());
    write(0, 1, 0.0, &comparison);
    EXPECT_EQ(lines().at(0), "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,x_exact_m,y_exact_m,z_exact_m,err_m");
}

TEST_F(TrajectoryCsvTest, KeepsEveryNthRowAndTheLastOne) {
    write(7, 3, 1.5, nullptr);
    const std::vector<std::string> rows = lines();
    ASSERT_EQ(rows.size(), 1u + 4u); // 0, 3, 6, and the last, 7
    EXPECT_EQ(rows[1].substr(0, 2), "0,");
    EXPECT_EQ(rows[2].substr(0, 2), "3,");
    EXPECT_EQ(rows[3].substr(0, 2), "6,");
    EXPECT_EQ(rows[4].substr(0, 2), "7,");
    write(6, 3, 1.5, nullptr); // the last row is a kept one: not written twice
    EXPECT_EQ(lines().size(), 1u + 3u);
}

// The longest shortest-round-trip forms there are (24 characters), and both zeros (+0.0 is written
// without fmt, -0.0 by it), in every column, over enough rows to cross several 64 KiB flushes: every value
// reads back exactly and is fmt's own "{}" text.
TEST_F(TrajectoryCsvTest, LongestValuesRoundTripAcrossFlushes) {
    for (double value : {-2.2250738585072014e-308, -1.7976931348623157e308, 4.9406564584124654e-324,
                         -0.1234567890123456, 0.0, -0.0}) {
        const std::int64_t last = 20'000; // about 3.5 MB with the longest values
        write(last, 1, value, nullptr);
        const std::vector<std::string> rows = lines();
        ASSERT_EQ(rows.size(), static_cast<std::size_t>(last) + 2u) << value;
        const std::string cells = fmt::format("{0},{0},{0},{0},{0},{0}", value);
        for (std::size_t i = 1; i < rows.size(); ++i) {
            ASSERT_EQ(rows[i], fmt::format("{},{}", static_cast<double>(i - 1), cells)) << "row " << i;
        }
        EXPECT_EQ(std::strtod(cells.c_str(), nullptr), value);
        EXPECT_EQ(std::signbit(std::strtod(cells.c_str(), nullptr)), std::signbit(value));
    }
}

} // namespace
} // namespace odesim
