// io::to_chars_significant writes the very bytes of std::to_chars(general,
// digits), the reference it replaces (printf's %.*g, exact rounding): on the
// edge cases (±0, subnormals, the limits, 1e-5 and 1e15 where %g switches
// notation, rounding ties) at every precision, and on two million doubles
// of tests/support/double_samples.hpp at 15 digits and every precision
// 1–17. bench/significant_digits_check.cpp runs the same comparison on 10⁸
// doubles and more (docs/map.md "Benchmark").

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "io/number_text.hpp"
#include "io/significant_digits.hpp"
#include "support/double_samples.hpp"

namespace steadyturn {
namespace {

std::string reference(double value, int digits) {
    char text[64];
    return {text, std::to_chars(text, text + sizeof text, value, std::chars_format::general, digits).ptr};
}

std::string fast(double value, int digits) {
    char text[32];
    return {text, io::to_chars_significant(text, value, digits)};
}

TEST(SignificantDigits, EdgeCasesAtEveryPrecision) {
    for (const double value : test::kFormatterEdgeCases) {
        for (int digits = 1; digits <= io::kMaxSignificantDigits; ++digits) {
            EXPECT_EQ(fast(value, digits), reference(value, digits)) << value << " at " << digits << " digits";
        }
    }
    // The notation switches of %.15g, spelled out.
    EXPECT_EQ(fast(-0.0, 15), "-0");
    EXPECT_EQ(fast(1e-5, 15), "1e-05");
    EXPECT_EQ(fast(1e-4, 15), "0.0001");
    EXPECT_EQ(fast(1e15, 15), "1e+15");
    EXPECT_EQ(fast(999999999999999.0, 15), "999999999999999");
    EXPECT_EQ(fast(5e-324, 15), "4.94065645841247e-324");
}

TEST(SignificantDigits, TwoMillionDoublesAsStdToChars) {
    constexpr long kSamples = 2'000'000;
    test::DoubleSamples samples(20261215);
    long mismatches = 0;
    for (long i = 0; i < kSamples; ++i) {
        const double value = samples.next();
        // Every sample at the writers' default; each also at one of 1–17.
        const int other = 1 + static_cast<int>(i % io::kMaxSignificantDigits);
        for (const int digits : {io::kDefaultSignificantDigits, other}) {
            if (fast(value, digits) == reference(value, digits)) continue;
            if (++mismatches <= 10) ADD_FAILURE() << value << " at " << digits << " digits: " << fast(value, digits);
        }
    }
    EXPECT_EQ(mismatches, 0);
}

}  // namespace
}  // namespace steadyturn
