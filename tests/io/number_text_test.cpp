// Numbers as text (io/number_text.hpp): strict parsing of the whole string,
// YAML's .inf/.nan, and printing that reads back as the same double.

#include <gtest/gtest.h>

#include <cmath>

#include "io/number_text.hpp"

namespace steadyturn::test {
namespace {

TEST(NumberText, ParsesWholeDecimalNumbersOnly) {
    EXPECT_EQ(io::parse_number("1600"), 1600.0);
    EXPECT_EQ(io::parse_number("-0.06"), -0.06);
    EXPECT_EQ(io::parse_number("+1e-3"), 1e-3);
    EXPECT_EQ(io::parse_number("-1.61e-8"), -1.61e-8);
    for (const char* bad : {"abc", "1.5x", "0x10", "", "1 2", "+-1", "+", "--1"}) {
        EXPECT_FALSE(io::parse_number(bad).has_value()) << bad;
    }
}

TEST(NumberText, YamlSpecialsAreNonFinite) {
    EXPECT_TRUE(std::isnan(io::parse_number(".nan").value()));
    EXPECT_TRUE(std::isnan(io::parse_number(".NaN").value()));
    EXPECT_EQ(io::parse_number(".inf"), HUGE_VAL);
    EXPECT_EQ(io::parse_number("-.Inf"), -HUGE_VAL);
}

TEST(NumberText, FormatRoundTripsInTheShortestForm) {
    EXPECT_EQ(io::format_number(0.1), "0.1");
    EXPECT_EQ(io::format_number(1100.0), "1100");
    EXPECT_EQ(io::format_number(-0.06), "-0.06");
    for (const double x : {M_PI, 1.0 / 3.0, 617.259211107302, -1.61e-8, 5e-324}) {
        EXPECT_EQ(io::parse_number(io::format_number(x)), x);
    }
}

}  // namespace
}  // namespace steadyturn::test
