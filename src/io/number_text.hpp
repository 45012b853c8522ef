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

// `value` rounded to `digits` significant digits, shortest form ("30", "12.3113415097918").
std::string format_significant(double value, int digits);

}  // namespace steadyturn::io
