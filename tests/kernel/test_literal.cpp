#include <gtest/gtest.h>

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

}  // namespace leme
