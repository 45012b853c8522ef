#pragma once
// Numbers as text, both ways, shared by the YAML reader, the grid options and
// the CSV writer so that all three accept and print numbers alike.

#include <optional>
#include <string>
#include <string_view>

namespace steadyturn::io {

// The whole of `text` as a decimal number ("1600", "-0.06", "+1e-3"), or the
// YAML 1.2 specials ".inf", "-.inf", ".nan" (any case); nullopt otherwise
// ("abc", "1.5x", "0x10", "", "1 2"). Non-finite results are returned, not
// rejected: a Rule decides, so the message can name the rule broken.
std::optional<double> parse_number(std::string_view text);

// The shortest text that reads back as exactly `value` (std::to_chars).
std::string format_number(double value);

// Output precision of CSV and JSON numbers unless --precision says
// otherwise: 15 significant digits hold a double to 1e-15 relative (below
// every tolerance of MODEL.md) without printing the last-ulp noise of unit
// conversions (30° → rad → 29.999999999999996°).
inline constexpr int kDefaultSignificantDigits = 15;
// --precision: 1 to 17 significant digits (17 round-trip every double).
inline constexpr int kMaxSignificantDigits = 17;

// `value` rounded to `digits` significant digits, shortest form ("30", "12.3113415097918").
std::string format_significant(double value, int digits);

// format_significant for a finite value; "" (an empty cell, never "nan")
// otherwise.
std::string finite_or_empty(double value, int digits);

// format_significant, or format_number for kShortestRoundTrip: for the
// outputs whose default is the shortest exact form (tyre, fit).
inline constexpr int kShortestRoundTrip = 0;
std::string format_digits(double value, int digits);

// The same text appended to `out`, with no string of its own: the CSV
// writers build a whole row in one buffer (std::to_chars, general format).
void append_significant(std::string& out, double value, int digits);

}  // namespace steadyturn::io
