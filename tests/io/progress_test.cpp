// The progress line: silent for short runs and without a terminal, rewritten in place, erased at the end.
#include "io/progress.hpp"

#include "core/state.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

namespace odesim {
namespace {

std::string contents(std::FILE* f) {
    std::fflush(f);
    std::rewind(f);
    std::string out;
    for (int c = std::fgetc(f); c != EOF; c = std::fgetc(f)) {
        out += static_cast<char>(c);
    }
    return out;
}

const State<1> any_state{};

TEST(Progress, ShortRunShowsNothing) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    Progress p(10.0, f);
    for (std::int64_t n = 0; n <= 3 * 65536; ++n) {
        p(n, 1e-4 * static_cast<double>(n), any_state);
    }
    p.finish(3 * 65536, 19.66, any_state);
    EXPECT_EQ(contents(f), "");
    std::fclose(f);
}

TEST(Progress, AfterASecondTheLineIsShownInPlaceAndErased) {
    std::FILE* f = std::tmpfile();
    ASSERT_NE(f, nullptr);
    Progress p(10.0, f);
    p(0, 0.0, any_state);
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    p(65536, 4.2, any_state); // a step count the line is checked at
    p(65537, 4.3, any_state); // not checked: no second line
    const std::string shown = contents(f);
    EXPECT_EQ(shown.rfind("\rodesim: 42 % (t = 4.2 s of 10 s, 1 s elapsed)\x1b[K", 0), 0u) << shown;
    EXPECT_EQ(shown.find('\n'), std::string::npos) << "the line must be rewritten in place";
    std::fseek(f, 0, SEEK_END);
    p.finish(65537, 10.0, any_state);
    const std::string all = contents(f);
    EXPECT_EQ(all.substr(shown.size()), "\r\x1b[K") << "erased at the end";
    std::fclose(f);
}

} // namespace
} // namespace odesim
