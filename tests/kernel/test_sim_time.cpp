#include <gtest/gtest.h>

#include "kernel/sim_time.h"

namespace leme {

TEST(SimTime, ParsesDecimalSecondsExactly) {
    // 0.1 s is exactly 10^8 ns; a double would give 0.1000000000000000055...
    EXPECT_EQ(parseSeconds("0.1"), 100'000'000);
    EXPECT_EQ(parseSeconds("120.5"), 120'500'000'000);
    EXPECT_EQ(parseSeconds("86400"), 86'400'000'000'000);
    EXPECT_EQ(parseSeconds("-1.000000001"), -1'000'000'001);
    EXPECT_EQ(parseSeconds("0.000000001"), 1);
}

TEST(SimTime, RefusesWhatIsNotATime) {
    EXPECT_FALSE(parseSeconds(""));
    EXPECT_FALSE(parseSeconds("abc"));
    EXPECT_FALSE(parseSeconds("1e3"));
    EXPECT_FALSE(parseSeconds("0.0000000001"));  // finer than a nanosecond
    EXPECT_FALSE(parseSeconds("."));
}

TEST(SimTime, FormatsShortestExactText) {
    EXPECT_EQ(formatSeconds(30'000'000'000), "30");
    EXPECT_EQ(formatSeconds(120'500'000'000), "120.5");
    EXPECT_EQ(formatSeconds(1), "0.000000001");
    EXPECT_EQ(formatSeconds(-1'500'000'000), "-1.5");
    for (Nanoseconds t : {0LL, 1LL, 999'999'999LL, 123'456'789'012LL}) {
        EXPECT_EQ(parseSeconds(formatSeconds(t)), t);
    }
}

}  // namespace leme

namespace leme {

// The largest time int64 nanoseconds hold is 9223372036.854775807 s; beyond is refused, not
// wrapped around.
TEST(SimTime, RefusesTimesBeyondInt64) {
    EXPECT_EQ(parseSeconds("9223372036.854775807"), INT64_MAX);
    EXPECT_FALSE(parseSeconds("9223372036.854775808"));
    EXPECT_FALSE(parseSeconds("9223372037"));
    EXPECT_FALSE(parseSeconds("99999999999999999999"));
}

}  // namespace leme
