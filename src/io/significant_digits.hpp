#pragma once
// A double to a given number of significant digits, the very bytes of
// std::to_chars(value, chars_format::general, digits) (printf's %.*g: the
// exactly rounded value, trailing zeros dropped), faster for the CSV
// writers' 15 digits (bench/significant_digits_check.cpp measures it and
// checks it on 10⁸ doubles).
//
// How: a normal double is f · 2^e with f < 2^53. Rounded to P digits it is
// m · 10^(E−P+1) with m = round(x · 10^k), k = P − 1 − E, E = floor(log10 x).
// For k ≥ 0, x · 10^k = (f · 5^k) · 2^(e+k): an exact integer product
// (f · 5^k < 2^128 for k ≤ 32) shifted right by −(e+k) bits, whose dropped
// bits say exactly whether the rest is below, at or above one half. So m
// is exact without Ryu's tables. What this does not reach goes to
// std::to_chars's own precision path, so the bytes are its bytes: an exact
// tie (printf's rounding mode decides it), |x| ≥ 10^P (k < 0), |x| below
// about 10^(P−33), subnormals, infinities, NaN and P > 15. Zero is "0" or
// "-0", as %g writes it.

#include <cstddef>

namespace steadyturn::io {

// Writes into [first, first + 32) (enough for any double at 17 digits);
// returns the end. `digits` in [1, 17].
char* to_chars_significant(char* first, double value, int digits);

}  // namespace steadyturn::io
