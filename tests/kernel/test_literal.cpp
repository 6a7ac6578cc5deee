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
}

}  // namespace leme
