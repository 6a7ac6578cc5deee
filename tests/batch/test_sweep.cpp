// The sweep file (batch/sweep.h) and the counter-based draws (batch/random_draw.h), without MPI.
// References: the grid's size and order as docs/batch.md defines them, the arithmetic of a
// range, the moments of the uniform and normal distributions, and the errors' file:line:column.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "batch/random_draw.h"
#include "batch/sweep.h"

namespace leme::batch {
namespace {

struct Parsed {
    bool ok = false;
    Sweep sweep;
    std::vector<std::string> errors;
};

// One file per test process: CTest runs these tests side by side, and a shared name let one
// test read another's sweep.
std::string sweepPath() {
    return (std::filesystem::temp_directory_path() /
            ("leme_test_sweep_" + std::to_string(::getpid()) + ".sweep"))
        .string();
}

Parsed parse(const std::string& text) {
    const std::filesystem::path path = sweepPath();
    std::ofstream(path) << text;
    Parsed p;
    p.ok = parseSweepFile(path.string(), p.sweep, p.errors);
    std::filesystem::remove(path);
    return p;
}

const std::string kHead = "scenario ../baseline\nuntil 10\nkeep final A.Y_X\n";

TEST(BatchSweep, GridIsTheProductFirstVarySlowest) {
    Parsed p = parse(kHead +
                     "runs 2\nvary A.P_A list 1, [1, 2], \"x, y\"\nvary A.P_B range 0 1 count 3\n");
    ASSERT_TRUE(p.ok) << p.errors.front();
    EXPECT_EQ(p.sweep.gridPoints(), 9u);
    EXPECT_EQ(p.sweep.runCount(), 18u);
    // Run K: point K / runs; the last list fastest.
    auto values = [&](std::size_t k) {
        auto v = runParameters(p.sweep, k);
        return v[0].text + " | " + v[1].text;
    };
    EXPECT_EQ(values(0), "1 | 0");
    EXPECT_EQ(values(1), "1 | 0");  // the second sample of point 0
    EXPECT_EQ(values(2), "1 | 0.5");
    EXPECT_EQ(values(5), "1 | 1");
    EXPECT_EQ(values(6), "[1, 2] | 0");
    EXPECT_EQ(values(17), "\"x, y\" | 1");
}

TEST(BatchSweep, RangeStepIsFromPlusIStep) {
    Parsed p = parse(kHead + "vary A.P_A range 0.1 0.5 step 0.1\n");
    ASSERT_TRUE(p.ok) << p.errors.front();
    ASSERT_EQ(p.sweep.parameters[0].values.size(), 5u);  // 0.5 is kept within rounding
    EXPECT_EQ(p.sweep.parameters[0].values[2], "0.30000000000000004");  // 0.1 + 2 * 0.1 in doubles
    EXPECT_EQ(p.sweep.parameters[0].values[4], "0.5");
}

TEST(BatchSweep, DrawsDependOnSeedRunAndParameterOnly) {
    Parsed p = parse(kHead +
                     "seed 5\nruns 1000\nvary A.P_A uniform -2 3\n"
                     "vary A.P_B normal 10 0.5\n");
    ASSERT_TRUE(p.ok) << p.errors.front();
    // Run 700 alone, or after all the others: the same text.
    const auto alone = runParameters(p.sweep, 700);
    for (std::size_t k = 0; k < 700; ++k) runParameters(p.sweep, k);
    EXPECT_EQ(runParameters(p.sweep, 700)[0].text, alone[0].text);
    EXPECT_EQ(runParameters(p.sweep, 700)[1].text, alone[1].text);
    // Another seed, other values.
    Parsed q = parse(kHead +
                     "seed 6\nruns 1000\nvary A.P_A uniform -2 3\n"
                     "vary A.P_B normal 10 0.5\n");
    EXPECT_NE(runParameters(q.sweep, 700)[0].text, alone[0].text);
}

TEST(BatchRandomDraw, KnownAnswersPinTheCampaignsValues) {
    // A stored campaign can be run again only while these hold. The references come from an
    // independent Python transcription of batch/random_draw.cpp's formula, its SplitMix64 mix
    // checked against the published first output for seed 0 (0xE220A8397B1DCDAF).
    EXPECT_EQ(uniformDraw(0, 0, 0, 0), 0.1296456182997474);
    EXPECT_EQ(uniformDraw(2014, 13, 1, 0), 0.2131470350140836);
    EXPECT_EQ(uniformDraw(7, 19, 3, 1), 0.9802247959737908);
    // Box-Muller through libm: the same bits with glibc; within an ulp or two elsewhere.
    EXPECT_NEAR(normalDraw(2014, 13, 1), -0.6923041728382751, 1e-15);
}

TEST(BatchSweep, RunCountThatWouldOverflowIsRefused) {
    // 65536^4 = 2^64: a product in std::size_t wraps to 0 and would pass any limit.
    std::string text = kHead;
    for (const char* path : {"A.P_A", "A.P_B", "A.P_C", "A.P_D"}) {
        text += std::string("vary ") + path + " range 1 65536 count 65536\n";
    }
    Parsed p = parse(text);
    ASSERT_FALSE(p.ok);
    ASSERT_EQ(p.errors.size(), 1u);
    EXPECT_NE(p.errors[0].find("more than 100 000 000 runs"), std::string::npos) << p.errors[0];
}

TEST(BatchSweep, UnclosedQuoteAndHugeIntegerSpanAreErrors) {
    Parsed p = parse(kHead +
                     "seed 1\nvary A.P_A list 1, \"two, 3\nvary A.P_B integer 0 "
                     "9007199254740992\n");
    ASSERT_FALSE(p.ok);
    const std::string f = sweepPath();
    const std::vector<std::string> expected = {
        f + ":5:20: error: vary A.P_A list: a quote that is not closed",
        f + ":6:22: error: vary A.P_B integer: expected whole numbers LOW <= HIGH, fewer than "
            "2^53 apart"};
    EXPECT_EQ(p.errors, expected);
}

TEST(BatchRandomDraw, MomentsOfUniformAndNormal) {
    // 200 000 draws: the sample mean within 5 standard errors of the distribution's.
    const int n = 200000;
    double su = 0, suu = 0, sn = 0, snn = 0;
    for (int k = 0; k < n; ++k) {
        const double u = uniformDraw(42, static_cast<std::uint64_t>(k), 3, 0);
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        su += u;
        suu += u * u;
        const double z = normalDraw(42, static_cast<std::uint64_t>(k), 3);
        sn += z;
        snn += z * z;
    }
    EXPECT_NEAR(su / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
    EXPECT_NEAR(suu / n - (su / n) * (su / n), 1.0 / 12, 0.002);
    EXPECT_NEAR(sn / n, 0.0, 5 / std::sqrt(n));
    EXPECT_NEAR(snn / n, 1.0, 5 * std::sqrt(2.0 / n));
}

TEST(BatchSweep, IntegerDrawsAreEquallyLikelyWholeNumbersInclusive) {
    Parsed p = parse(kHead + "seed 9\nruns 60000\nvary A.P_Seed integer -2 3\n");
    ASSERT_TRUE(p.ok) << p.errors.front();
    std::map<std::string, int> counts;
    for (std::size_t k = 0; k < 60000; ++k) ++counts[runParameters(p.sweep, k)[0].text];
    ASSERT_EQ(counts.size(), 6u);  // -2 .. 3, both ends included
    for (const auto& [value, count] : counts) {
        // Binomial(60000, 1/6): mean 10000, standard deviation 91; within 5 of them.
        EXPECT_NEAR(count, 10000, 5 * 91.3) << value;
    }
}

TEST(BatchSweep, ErrorsNameTheLineColumnAndField) {
    Parsed p = parse(
        "scenario ../baseline\n"
        "until ten\n"                       // 2
        "vary A.P_A range 1 10 stride 2\n"  // 3
        "vary A.P_B list 1, , 3\n"          // 4
        "vary A.P_C normal 0 -1\n"          // 5
        "vary A.P_D uniform 0 1\n"          // 6: no seed
        "runs 0\n"                          // 7
        "frobnicate\n"                      // 8
        "keep final A.Y_X\n");
    ASSERT_FALSE(p.ok);
    const std::string f = sweepPath();
    const std::vector<std::string> expected = {
        f + ":2:7: error: until: expected a non-negative time in seconds, got \"ten\"",
        f + ":3:23: error: vary A.P_A range: expected step or count, got \"stride\"",
        f + ":4:20: error: vary A.P_B list: value 2 \"\": empty",
        f + ":5:21: error: vary A.P_C normal: expected a standard deviation >= 0",
        f + ":7:6: error: runs: expected a count from 1, got \"0\"",
        f + ":8:1: error: unknown statement \"frobnicate\" (expected scenario, journal, start, "
            "until, seed, runs, vary or keep)",
        f + ":6:6: error: vary A.P_D: a random parameter needs `seed N`"};
    EXPECT_EQ(p.errors, expected);
}

}  // namespace
}  // namespace leme::batch
