// Grid values of the command line (io/grid_spec.hpp): ranges include their
// end within rounding, lists keep their order, and every bad value names the
// option and what was wrong.

#include <gtest/gtest.h>

#include <string>

#include "io/grid_spec.hpp"
#include "io/input_error.hpp"

namespace steadyturn::test {
namespace {

std::string error_of(const std::string& text, const io::Rule& rule = io::Rule::finite) {
    try {
        io::parse_grid_values(text, "--camber", rule);
    } catch (const io::InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(GridSpec, RangeIncludesItsEndWithinRounding) {
    const std::vector<double> tenths = io::parse_range("0:1:0.1", "--x");
    ASSERT_EQ(tenths.size(), 11u);  // 1/0.1 = 9.999999999999998 in doubles
    EXPECT_EQ(tenths.back(), 1.0);
    EXPECT_EQ(io::parse_range("0:50:1", "--x").size(), 51u);
    EXPECT_EQ(io::parse_range("-5:5:2.5", "--x"), (std::vector<double>{-5, -2.5, 0, 2.5, 5}));
    EXPECT_EQ(io::parse_range("3:3:1", "--x"), (std::vector<double>{3}));
    EXPECT_EQ(io::parse_range("0:1:0.3", "--x"), (std::vector<double>{0, 0.3, 0.6, 0.8999999999999999}));
}

TEST(GridSpec, ListsAndSingleValues) {
    EXPECT_EQ(io::parse_grid_values("-1, -0.5,0,0.5 ,1", "--slip"), (std::vector<double>{-1, -0.5, 0, 0.5, 1}));
    EXPECT_EQ(io::parse_grid_values("1100", "--load"), (std::vector<double>{1100}));
}

TEST(GridSpec, BadValuesNameTheOption) {
    EXPECT_EQ(error_of("0:50:0"), "--camber '0:50:0': step: expected a number > 0, got 0");
    EXPECT_EQ(error_of("0:50:-1"), "--camber '0:50:-1': step: expected a number > 0, got -1");
    EXPECT_EQ(error_of("50:0:1"), "--camber '50:0:1': end 0 is below start 50");
    EXPECT_EQ(error_of("nan:1:1"), "--camber 'nan:1:1': start: expected a finite number, got nan");
    EXPECT_EQ(error_of("0:50"), "--camber '0:50': expected a range start:end:step");
    EXPECT_EQ(error_of("0:1e9:1e-3"), "--camber '0:1e9:1e-3': 1000000000001 values, more than the limit of 1000000");
    EXPECT_EQ(error_of("1,,2"), "--camber '1,,2': value 2 is empty");
    EXPECT_EQ(error_of("1,abc"), "--camber '1,abc': value 2: expected a number, got 'abc'");
    EXPECT_EQ(error_of(""), "--camber '': value 1 is empty");
    EXPECT_EQ(error_of("0,-1", io::Rule::positive), "--camber '0,-1': value 1: expected a number > 0, got 0");
}

}  // namespace
}  // namespace steadyturn::test
