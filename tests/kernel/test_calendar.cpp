#include <gtest/gtest.h>

#include "kernel/calendar.h"
#include "kernel/time_keeper.h"

namespace leme {

TEST(Calendar, ParsesAndFormatsUtc) {
    auto t = parseUtc("2014-03-20T12:00:00Z");
    ASSERT_TRUE(t);
    EXPECT_EQ(formatUtc(*t), "2014-03-20T12:00:00Z");
    EXPECT_EQ(formatUtc(*t + 1'250'000'000), "2014-03-20T12:00:01.25Z");
    EXPECT_EQ(formatUtc(*parseUtc("2000-01-01T00:00:00Z")), "2000-01-01T00:00:00Z");
    EXPECT_EQ(*parseUtc("2000-01-01T00:00:00Z"), 0);
}

TEST(Calendar, RefusesMalformedDates) {
    EXPECT_FALSE(parseUtc("2014-03-20 12:00:00Z"));
    EXPECT_FALSE(parseUtc("2014-03-20T12:00:00"));  // UTC only: the Z is required
    EXPECT_FALSE(parseUtc("2014-02-30T12:00:00Z"));
    EXPECT_FALSE(parseUtc("2013-02-29T12:00:00Z"));
    EXPECT_FALSE(parseUtc("2014-13-01T12:00:00Z"));
}

TEST(Calendar, RefusesYearsOutsideInt64Nanoseconds) {
    // 2^63 ns is 292 years: a year 1007 epoch overflowed (found by tests/fuzz/fuzz_scenario).
    EXPECT_FALSE(parseUtc("1007-03-20T12:00:00Z"));
    EXPECT_FALSE(parseUtc("1707-01-01T00:00:00Z"));
    EXPECT_FALSE(parseUtc("2292-12-31T23:59:59.999999999Z"));
    EXPECT_FALSE(parseUtc("9999-12-31T23:59:59Z"));
    EXPECT_TRUE(parseUtc("1708-01-01T00:00:00Z"));
    EXPECT_TRUE(parseUtc("2291-12-31T23:59:59.999999999Z"));
}

// IERS Bulletin C: TAI - UTC = 35 s from 2012-07-01, 36 s from 2015-07-01, 37 s from 2017-01-01.
TEST(Calendar, LeapSecondsFollowTheIersTable) {
    EXPECT_EQ(leapSecondsAt(*parseUtc("2014-03-20T12:00:00Z")), 35);
    EXPECT_EQ(leapSecondsAt(*parseUtc("2015-07-01T00:00:00Z")), 36);
    EXPECT_EQ(leapSecondsAt(*parseUtc("2015-06-30T23:59:59Z")), 35);
    EXPECT_EQ(leapSecondsAt(*parseUtc("2020-01-01T00:00:00Z")), 37);
    // The leap second 2016-12-31T23:59:60 is a real second: 2 s of TAI between these.
    EXPECT_EQ(*parseUtc("2017-01-01T00:00:00Z") - *parseUtc("2016-12-31T23:59:59Z"),
              2 * kNanosecondsPerSecond);
}

// J2000.0 is JD 2451545.0 TT = 2000-01-01T11:58:55.816 UTC (Astronomical Almanac, B3).
TEST(Calendar, JulianDates) {
    const auto j2000Utc = *parseUtc("2000-01-01T11:58:55.816Z");
    EXPECT_NEAR(julianDateTt(j2000Utc), 2451545.0, 1e-9);
    // 2014-03-20T12:00:00 UTC is JD 2456737.0 (UTC); TT is 67.184 s later.
    const auto epoch = *parseUtc("2014-03-20T12:00:00Z");
    EXPECT_NEAR(julianDateUtc(epoch), 2456737.0, 1e-9);
    EXPECT_NEAR((julianDateTt(epoch) - julianDateUtc(epoch)) * 86400.0, 67.184, 1e-4);
}

TEST(TimeKeeper, EpochAndMissionTimeFollowSimulationTime) {
    TimeKeeper tk;
    tk.setEpoch(*parseUtc("2014-03-20T12:00:00Z"));
    tk.setMissionStart(*parseUtc("2014-03-20T11:00:00Z"));
    tk.setSimulationTime(90 * kNanosecondsPerSecond);
    EXPECT_EQ(tk.epochTimeUtc(), "2014-03-20T12:01:30Z");
    EXPECT_EQ(tk.missionTime(), 3690 * kNanosecondsPerSecond);
}

TEST(TimeKeeper, SpeedSpelling) {
    Speed speed;
    std::string error;
    ASSERT_TRUE(parseSpeed("accelerated:250", speed, error));
    EXPECT_EQ(speed.mode, SpeedMode::Accelerated);
    EXPECT_EQ(speed.factor, 250.0);
    EXPECT_EQ(formatSpeed(speed), "accelerated:250");
    EXPECT_FALSE(parseSpeed("accelerated:5000", speed, error));
    EXPECT_NE(error.find("[0.01, 1000]"), std::string::npos);
    EXPECT_FALSE(parseSpeed("accelerated:0.001", speed, error));
    EXPECT_FALSE(parseSpeed("fast", speed, error));
    ASSERT_TRUE(parseSpeed("realtime", speed, error));
    EXPECT_EQ(speed.mode, SpeedMode::RealTime);
}

}  // namespace leme
