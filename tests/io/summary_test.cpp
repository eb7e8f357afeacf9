// Summaries: JSON and CSV shapes, shortest round-trip numbers, missing values instead of NaN or Inf.
#include "io/summary.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace odesim {
namespace {

Summary sample() {
    Summary s;
    s.add("scene", "cannon");
    s.add("dt_s", 0.1);
    s.add("steps", std::int64_t{42});
    s.add("err_m", std::numeric_limits<double>::quiet_NaN());
    s.add("big_m", std::numeric_limits<double>::infinity());
    return s;
}

TEST(Summary, NonFiniteValuesAreStoredAsMissing) {
    const Summary s = sample();
    EXPECT_TRUE(std::holds_alternative<std::monostate>(*s.find("err_m")));
    EXPECT_TRUE(std::holds_alternative<std::monostate>(*s.find("big_m")));
    EXPECT_EQ(std::get<double>(*s.find("dt_s")), 0.1);
    EXPECT_EQ(s.find("nothing"), nullptr);
}

TEST(Summary, JsonHasEveryKeyInOrderAndNullForMissing) {
    EXPECT_EQ(to_json(sample()), "{\n  \"scene\": \"cannon\",\n  \"dt_s\": 0.1,\n  \"steps\": 42,\n"
                                 "  \"err_m\": null,\n  \"big_m\": null\n}\n");
}

TEST(Summary, CsvIsAHeaderAndOneRow) {
    EXPECT_EQ(to_csv(sample()), "scene,dt_s,steps,err_m,big_m\ncannon,0.1,42,,\n");
}

TEST(Summary, CsvRowIsTheCsvWithoutItsHeader) {
    // What a sweep writes after its first row: every kind of value, a key and a string that need quoting.
    Summary s = sample();
    s.add("hit", true);
    s.add("note, quoted", "a \"b\", c\nd");
    s.add("n", std::int64_t{-7});
    const std::string csv = to_csv(s);
    EXPECT_EQ(csv, "scene,dt_s,steps,err_m,big_m,hit,\"note, quoted\",n\n"
                   "cannon,0.1,42,,,true,\"a \"\"b\"\", c\nd\",-7\n");
    EXPECT_EQ(to_csv_row(s), csv.substr(csv.find('\n') + 1));
    EXPECT_EQ(to_csv_table({s, s}), csv + to_csv_row(s));
}

TEST(Summary, NumbersRoundTrip) {
    Summary s;
    const double third = 1.0 / 3.0;
    s.add("x", third);
    const std::string csv = to_csv(s);
    const std::string value = csv.substr(csv.find('\n') + 1, csv.size() - csv.find('\n') - 2);
    EXPECT_EQ(std::stod(value), third);
}

TEST(Summary, BooleansAreJsonBooleans) {
    Summary s;
    s.add("hit", true);
    s.add("ok", false);
    EXPECT_EQ(to_json(s), "{\n  \"hit\": true,\n  \"ok\": false\n}\n");
    EXPECT_EQ(to_csv(s), "hit,ok\ntrue,false\n");
}

TEST(Summary, StringsAreEscaped) {
    Summary s;
    s.add("name", "a \"b\", c");
    EXPECT_EQ(to_json(s), "{\n  \"name\": \"a \\\"b\\\", c\"\n}\n");
    EXPECT_EQ(to_csv(s), "name\n\"a \"\"b\"\", c\"\n");
}

TEST(Summary, FormatFollowsTheExtension) {
    EXPECT_TRUE(is_summary_path("run.json"));
    EXPECT_TRUE(is_summary_path("dir/run.csv"));
    EXPECT_FALSE(is_summary_path("run.txt"));
    EXPECT_FALSE(is_summary_path(".json"));
    EXPECT_EQ(format_for_path(sample(), "a.csv"), to_csv(sample()));
    EXPECT_EQ(format_for_path(sample(), "a.json"), to_json(sample()));
}

} // namespace
} // namespace odesim
