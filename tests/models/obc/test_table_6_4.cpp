// Thesis Table 6.4 (section 6.4.3.5): the twelve test cases of the attitude determination FDIR,
// replayed from scenarios/fdir/table-6-4.journal. Each case lasts 30 s; at its end the attitude
// determination must be in the mode the table expects.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "kernel/journal.h"
#include "tests/models/obc/obc_test_support.h"

namespace leme {

using namespace obc_test;

TEST(Table64, EveryCaseEndsInTheExpectedAttitudeDeterminationMode) {
    auto sim = loadScenarioFolder("scenarios/fdir");
    ASSERT_TRUE(sim);
    const std::string file = std::string(LEME_SOURCE_DIR) + "/scenarios/fdir/table-6-4.journal";
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal(text.str(), file, entries, error)) << error;
    sim->scheduleJournal(std::move(entries));

    // Table 6.4, "Det. Mode" row: 0 NONE, 1 STR, 2 TRIAD, 3 GYRO.
    const int expected[12] = {1, 2, 3, 0, 1, 3, 0, 2, 0, 2, 0, 2};
    for (int k = 1; k <= 12; ++k) {
        ASSERT_TRUE(sim->run(seconds(30.0 * k - 1.0)));
        EXPECT_EQ(value(*sim, "AttDet.AttDet_Y_Mode"), expected[k - 1]) << "case " << k;
        EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_AttDetMode"), expected[k - 1]) << "case " << k;
        EXPECT_EQ(value(*sim, "FDIR.FDIR_Y_AttDetFault") != 0, expected[k - 1] == 0) << k;
        // The setup is sunlit throughout; case 11 forces the eclipse, and a forced eclipse is
        // what every reader sees (issue 13): the shadow fraction says umbra too.
        EXPECT_EQ(value(*sim, "Eclipse.Eclipse_Y_ShadowFraction"), k == 11 ? 1.0 : 0.0)
            << "case " << k;
    }
    // case 6 needed a q_init although case 5 invalidated it: the STR refreshed it
    EXPECT_TRUE(sim->run(seconds(400)));
    EXPECT_EQ(value(*sim, "Eclipse.Eclipse_Y_ShadowFraction"), 0.0);
}

}  // namespace leme
