#pragma once
// Doubles that exercise a significant-digit formatter (io/significant_digits.hpp),
// shared by its unit test (a few million) and bench/significant_digits_check.cpp
// (10⁸ and more): the edge cases, then a fixed sequence (std::mt19937_64's is
// set by the C++ standard) that cycles through
//  - random bit patterns: every exponent, subnormals, NaN and ±inf included;
//  - magnitudes spread evenly in log10 over 1e-20 … 1e20, the range of a map;
//  - decimals of 16 significant digits ending in 5: the rounding ties and
//    near-ties of 15-digit output;
//  - small integers and short decimals (k / 1000): trailing-zero stripping;
//  - 10^n ± an ulp: the switches between fixed and exponent notation.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

namespace steadyturn::test {

inline constexpr std::array kFormatterEdgeCases{
    0.0, -0.0, 5e-324, -5e-324, 2.2250738585072009e-308, 2.2250738585072014e-308, 1.7976931348623157e308,
    -1.7976931348623157e308, 1e-5, 9.99999999999999e-6, 9.999999999999995e-6, 1e-4, 1e15, -1e15, 1e16,
    999999999999999.5, 999999999999999.4, 99999999999999.95, 0.1, 0.5, 1.5, 2.5, 0.3, 1.0 / 3.0, 123456789012345.5,
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN(), 1e-32, 1e-33, 9.5e-33};

class DoubleSamples {
public:
    explicit DoubleSamples(std::uint64_t seed) : random_(seed) {}

    double next() {
        switch (kind_++ % kKinds) {
            case 0: return std::bit_cast<double>(random_());
            case 1: return sign() * std::pow(10.0, uniform(-20.0, 20.0));
            case 2: {
                char text[40];
                std::snprintf(text, sizeof text, "%llu5e%d",
                              static_cast<unsigned long long>(kLow15 + random_() % (kHigh15 - kLow15)),
                              static_cast<int>(random_() % kTieExponents) - kTieExponents / 2);
                return sign() * std::strtod(text, nullptr);
            }
            case 3: return sign() * static_cast<double>(random_() % kShortRange) / kShortScale;
            default: {
                const double power = std::pow(10.0, static_cast<double>(random_() % kPowerRange) - kPowerRange / 2);
                const int steps = static_cast<int>(random_() % 3) - 1;  // one ulp down, none, one up
                return steps < 0 ? std::nextafter(power, 0.0) : steps > 0 ? std::nextafter(power, 1e308) : power;
            }
        }
    }

private:
    static constexpr int kKinds = 5;
    static constexpr std::uint64_t kLow15 = 100'000'000'000'000;  // 15 digits, then the final 5
    static constexpr std::uint64_t kHigh15 = 1'000'000'000'000'000;
    static constexpr int kTieExponents = 60;
    static constexpr std::uint64_t kShortRange = 2'000'000;
    static constexpr double kShortScale = 1000.0;
    static constexpr int kPowerRange = 60;

    double sign() { return random_() & 1 ? -1.0 : 1.0; }
    // 53 random bits as a fraction in [0, 1), by hand: std::uniform_real_distribution's
    // algorithm is the library's, the engine's sequence is the standard's.
    double uniform(double low, double high) {
        return low + (high - low) * std::ldexp(static_cast<double>(random_() >> kDroppedBits), -kFractionBits);
    }
    static constexpr int kFractionBits = 53;
    static constexpr int kDroppedBits = 64 - kFractionBits;

    std::mt19937_64 random_;
    unsigned kind_ = 0;
};

}  // namespace steadyturn::test
