#include "io/significant_digits.hpp"

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>

namespace steadyturn::io {
namespace {

// A buffer that holds any double in any of std::to_chars's forms.
constexpr std::size_t kBufferChars = 32;
// 10^15 < 2^53: m fits the table below, and past 15 digits --precision's
// rare 16 and 17 are left to std::to_chars.
constexpr int kMaxFastDigits = 15;
// printf's %g: fixed notation while the exponent X of the rounded value
// satisfies digits > X >= -4 (C11 7.21.6.1).
constexpr int kFixedMinExponent = -4;

// value = ±d0.d1d2…d(count−1) × 10^exponent, digits as characters.
struct Decimal {
    std::array<char, 17> digit{};
    int count = 0;
    int exponent = 0;
};

__extension__ typedef unsigned __int128 Uint128;  // GCC/Clang: exact 116-bit products

// 5^k exactly, k ≤ kMaxScale: f · 5^k < 2^53 · 5^32 < 2^128.
constexpr int kMaxScale = 32;
constexpr std::array<Uint128, kMaxScale + 1> kPowersOfFive = [] {
    std::array<Uint128, kMaxScale + 1> p{};
    p[0] = 1;
    for (std::size_t k = 1; k < p.size(); ++k) p[k] = 5 * p[k - 1];
    return p;
}();
constexpr std::array<std::uint64_t, kMaxFastDigits + 1> kPowersOfTen = [] {
    std::array<std::uint64_t, kMaxFastDigits + 1> p{};
    p[0] = 1;
    for (std::size_t k = 1; k < p.size(); ++k) p[k] = 10 * p[k - 1];
    return p;
}();
constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";
// floor(n · log10 2) = (n · 78913) >> 18 for |n| ≤ 1650 (Ryu's log10Pow2).
constexpr int kLog10Of2Times2To18 = 78913;
constexpr int kLog10Of2Shift = 18;
constexpr int kMantissaBits = 52;  // explicit bits of a double's significand
constexpr int kExponentBias = 1023;

// |value| (normal) = f · 2^e rounded to `digits` significant digits:
// m · 10^(exponent − digits + 1), 10^(digits−1) ≤ m < 10^digits, computed
// exactly: x · 10^k = f · 5^k · 2^(e+k) is an integer f · 5^k shifted right,
// so the dropped bits say exactly whether it is below, above or at half.
// False where that is out of reach (10^k beyond the table, |value| ≥
// 10^digits) or at an exact tie, left to std::to_chars.
bool round_exactly(double magnitude, int digits, Decimal& d) {
    const auto bits = std::bit_cast<std::uint64_t>(magnitude);
    const auto biased = static_cast<int>(bits >> kMantissaBits);  // the sign bit is 0
    const std::uint64_t f = (bits & ((std::uint64_t{1} << kMantissaBits) - 1)) | (std::uint64_t{1} << kMantissaBits);
    const int e = biased - kExponentBias - kMantissaBits;
    const int binary_exponent = e + kMantissaBits + 1;  // as std::frexp's: x in [2^(b−1), 2^b)
    // x ≥ 2^(binary_exponent − 1): floor(log10 x) is this or one more.
    int exponent = ((binary_exponent - 1) * kLog10Of2Times2To18) >> kLog10Of2Shift;
    std::uint64_t m = 0;
    do {
        const int k = digits - 1 - exponent;
        const int shift = -(e + k);
        if (k < 0 || k > kMaxScale || shift <= 0 || shift >= 128) return false;
        const Uint128 n = f * kPowersOfFive[static_cast<std::size_t>(k)];
        const Uint128 half = Uint128{1} << (shift - 1);
        const Uint128 dropped = n & ((half << 1) - 1);
        if (dropped == half) return false;  // an exact tie
        m = static_cast<std::uint64_t>(n >> shift) + (dropped > half ? 1 : 0);
        // 10^digits: the estimate was one too low, or the rounding carried.
        if (m >= kPowersOfTen[static_cast<std::size_t>(digits)]) ++exponent;
    } while (m >= kPowersOfTen[static_cast<std::size_t>(digits)]);
    d.count = digits;
    d.exponent = exponent;
    int k = digits;
    for (; k >= 2; k -= 2, m /= 100) {  // two digits a step: half the divisions
        const char* pair = &kDigitPairs[2 * (m % 100)];
        d.digit[static_cast<std::size_t>(k - 2)] = pair[0];
        d.digit[static_cast<std::size_t>(k - 1)] = pair[1];
    }
    if (k == 1) d.digit[0] = static_cast<char>('0' + m);
    while (d.count > 1 && d.digit[static_cast<std::size_t>(d.count - 1)] == '0') --d.count;
    return true;
}

char* write_exponent(char* out, int exponent) {
    *out++ = 'e';
    *out++ = exponent < 0 ? '-' : '+';
    const int magnitude = std::abs(exponent);
    if (magnitude >= 100) *out++ = static_cast<char>('0' + magnitude / 100);
    *out++ = static_cast<char>('0' + magnitude / 10 % 10);  // at least two digits, as printf
    *out++ = static_cast<char>('0' + magnitude % 10);
    return out;
}

// %g's layout of the rounded digits (no trailing zeros after the point).
char* write_general(char* out, const Decimal& d, int digits) {
    const char* digit = d.digit.data();
    if (d.exponent >= digits || d.exponent < kFixedMinExponent) {
        *out++ = digit[0];
        if (d.count > 1) {
            *out++ = '.';
            for (int k = 1; k < d.count; ++k) *out++ = digit[k];
        }
        return write_exponent(out, d.exponent);
    }
    if (d.exponent < 0) {
        *out++ = '0';
        *out++ = '.';
        for (int k = -1; k > d.exponent; --k) *out++ = '0';
        for (int k = 0; k < d.count; ++k) *out++ = digit[k];
        return out;
    }
    for (int k = 0; k <= d.exponent; ++k) *out++ = k < d.count ? digit[k] : '0';
    if (d.count > d.exponent + 1) {
        *out++ = '.';
        for (int k = d.exponent + 1; k < d.count; ++k) *out++ = digit[k];
    }
    return out;
}

char* to_chars_precision(char* first, double value, int digits) {
    return std::to_chars(first, first + kBufferChars, value, std::chars_format::general, digits).ptr;
}

}  // namespace

char* to_chars_significant(char* first, double value, int digits) {
    const int kind = std::fpclassify(value);
    if (kind == FP_ZERO) {
        if (std::signbit(value)) *first++ = '-';
        *first++ = '0';
        return first;
    }
    Decimal d;
    if (kind != FP_NORMAL || digits < 1 || digits > kMaxFastDigits || !round_exactly(std::abs(value), digits, d)) {
        return to_chars_precision(first, value, digits);
    }
    if (value < 0) *first++ = '-';
    return write_general(first, d, digits);
}

}  // namespace steadyturn::io
