#include <gtest/gtest.h>

#include "kernel/journal.h"
#include "kernel/literal.h"

namespace leme {

TEST(Literal, ScalarsAndLists) {
    auto scalar = parseLiteral("  -1.5e-3 ");
    ASSERT_TRUE(scalar);
    EXPECT_FALSE(scalar->isList);
    EXPECT_EQ(scalar->items, std::vector<std::string>{"-1.5e-3"});

    auto list = parseLiteral("[0, 0.5 ,1,  -2]");
    ASSERT_TRUE(list);
    EXPECT_TRUE(list->isList);
    EXPECT_EQ(list->items, (std::vector<std::string>{"0", "0.5", "1", "-2"}));
    EXPECT_EQ(list->toText(), "[0,0.5,1,-2]");
}

TEST(Literal, ErrorsSayWhere) {
    LiteralError error;
    EXPECT_FALSE(parseLiteral("[1, 2", &error));
    EXPECT_EQ(error.offset, 5u);
    EXPECT_FALSE(parseLiteral("1 2", &error));
    EXPECT_EQ(error.offset, 2u);
    EXPECT_EQ(error.message, "unexpected text after the value");
    EXPECT_FALSE(parseLiteral("", &error));
}

// A journal holds one command a line: a string with a line break would split its line and the
// replay would read something else (found in the remote server's review).
TEST(Literal, StringsCannotHoldLineBreaks) {
    LiteralError error;
    EXPECT_FALSE(parseLiteral("\"one\ntwo\"", &error));
    EXPECT_EQ(error.offset, 4u);
    EXPECT_FALSE(parseLiteral("\"one\rtwo\"", &error));
    const auto tab = parseLiteral("\"one\ttwo\"");
    ASSERT_TRUE(tab);
    EXPECT_EQ(tab->items.front(), "one\ttwo");
}

TEST(Literal, DoublesRoundTripExactly) {
    for (double v : {0.1, 1.0 / 3.0, 1e300, -2.5e-308, 6378137.0}) {
        EXPECT_EQ(std::stod(formatDouble(v)), v);
    }
    EXPECT_EQ(formatDouble(0.1), "0.1");
    EXPECT_EQ(formatDouble(7078137.0), "7078137");
    EXPECT_EQ(formatDouble(1e-3), "0.001");
    EXPECT_EQ(formatDouble(1.5e11), "150000000000");
    EXPECT_EQ(formatDouble(3.986004418e14), "398600441800000");
    EXPECT_EQ(formatDouble(1e300), "1e+300");
    EXPECT_EQ(formatDouble(2.5e-7), "2.5e-07");
}

// A '#' starts a comment only outside a quoted string (a device path may hold one).
TEST(Literal, CommentsStartOutsideQuotes) {
    EXPECT_EQ(commentStart("set A.B 1 # why"), 10u);
    EXPECT_EQ(commentStart(R"(set A.B "/dev/x#1" # why)"), 19u);
    EXPECT_EQ(commentStart(R"(set A.B "a\"#b")"), std::string_view::npos);
    EXPECT_EQ(commentStart("no comment"), std::string_view::npos);
    std::vector<JournalEntry> entries;
    std::string error;
    ASSERT_TRUE(parseJournal("0.5 set ObcIF.ObcIF_P_Device \"/dev/serial#2\"  # the second port\n",
                             "j.journal", entries, error))
        << error;
    ASSERT_EQ(entries.size(), 1u);
    ASSERT_TRUE(entries[0].command.value.isString);
    EXPECT_EQ(entries[0].command.value.items.at(0), "/dev/serial#2");
}

}  // namespace leme
