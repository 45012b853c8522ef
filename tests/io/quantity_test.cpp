// Numbers with units (io/quantity.hpp) and trim targets (io/trim_target.hpp).

#include <gtest/gtest.h>

#include <numbers>

#include "io/input_error.hpp"
#include "io/quantity.hpp"
#include "io/trim_target.hpp"

namespace steadyturn::io {
namespace {

TEST(Quantity, ConvertsToSI) {
    EXPECT_DOUBLE_EQ(parse_quantity_si("40km/h", "--speed", Dimension::speed), 40.0 / 3.6);
    EXPECT_DOUBLE_EQ(parse_quantity_si("11.1 m/s", "--speed", Dimension::speed), 11.1);
    EXPECT_DOUBLE_EQ(parse_quantity_si("30m", "--radius", Dimension::length), 30.0);
    EXPECT_DOUBLE_EQ(parse_quantity_si("1e3m", "--radius", Dimension::length), 1000.0);
    EXPECT_DOUBLE_EQ(parse_quantity_si("-35deg", "--roll", Dimension::angle), -35.0 * std::numbers::pi / 180.0);
    EXPECT_DOUBLE_EQ(parse_quantity_si("9.81m/s2", "x", Dimension::acceleration), 9.81);
    EXPECT_DOUBLE_EQ(parse_quantity_si("1g", "x", Dimension::acceleration), kStandardGravity_mps2);
}

TEST(Quantity, BareNumbersAndWrongUnitsNameTheOption) {
    auto message = [](const char* text, Dimension d) {
        try {
            parse_quantity_si(text, "--speed", d);
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_EQ(message("40", Dimension::speed), "--speed '40': expected a speed with its unit (m/s, km/h, mph), e.g. 40km/h");
    EXPECT_EQ(message("1e3", Dimension::speed), "--speed '1e3': expected a speed with its unit (m/s, km/h, mph), e.g. 40km/h");
    EXPECT_EQ(message("40m", Dimension::speed), "--speed '40m': expected a speed with its unit (m/s, km/h, mph), e.g. 40km/h");
    EXPECT_EQ(message("x km/h", Dimension::speed), "--speed 'x km/h': expected a finite number before the unit, got 'x'");
    // The article follows the dimension's name.
    EXPECT_EQ(message("30", Dimension::angle),
              "--speed '30': expected an angle with its unit (deg, rad), e.g. 35deg");
    EXPECT_EQ(message("0.7", Dimension::acceleration).rfind("--speed '0.7': expected an acceleration with its unit", 0),
              0u);
}

TEST(TrimTarget, CompactFormInEitherOrder) {
    const solver::TrimTarget a = parse_trim_target("40km/h@30m", "--trim");
    EXPECT_DOUBLE_EQ(*a.speed_mps, 40.0 / 3.6);
    EXPECT_DOUBLE_EQ(*a.radius_m, 30.0);
    EXPECT_FALSE(a.roll_rad);
    const solver::TrimTarget b = parse_trim_target("22deg@30m", "--trim");
    EXPECT_DOUBLE_EQ(*b.radius_m, 30.0);
    EXPECT_FALSE(b.speed_mps);
    EXPECT_EQ(target_label(a), "40km/h@30m");
    EXPECT_EQ(target_label(b), "30m@22deg");
    EXPECT_THROW(parse_trim_target("40km/h@50km/h", "--trim"), InputError);
    EXPECT_THROW(parse_trim_target("40km/h", "--trim"), InputError);
    EXPECT_THROW(parse_trim_target("40km/h@2s", "--trim"), InputError);
}

}  // namespace
}  // namespace steadyturn::io
