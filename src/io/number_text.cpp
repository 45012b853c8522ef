#include "io/number_text.hpp"
#include "io/plain_text.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "io/significant_digits.hpp"

namespace steadyturn::io {

namespace {

// YAML 1.2 core schema: [-+]?\.(inf|Inf|INF) and \.(nan|NaN|NAN).
std::optional<double> yaml_special(std::string_view text) {
    const std::string t = lowercase(text);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (t == ".inf" || t == "+.inf") return inf;
    if (t == "-.inf") return -inf;
    if (t == ".nan") return std::numeric_limits<double>::quiet_NaN();
    return std::nullopt;
}

}  // namespace

std::optional<double> parse_number(std::string_view text) {
    if (const auto special = yaml_special(text)) return special;
    // std::from_chars takes a leading '-' but not '+'.
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
        if (!text.empty() && (text.front() == '-' || text.front() == '+')) return std::nullopt;
    }
    if (text.empty()) return std::nullopt;
    double value = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

std::string format_number(double value) {
    // 32 characters hold any double in its shortest round-trip form.
    std::array<char, 32> buffer{};
    const auto [ptr, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), ec == std::errc() ? ptr : buffer.data());
}

}  // namespace steadyturn::io

namespace steadyturn::io {

std::string format_significant(double value, int digits) {
    std::string out;
    append_significant(out, value, digits);
    return out;
}

std::string format_digits(double value, int digits) {
    return digits == kShortestRoundTrip ? format_number(value) : format_significant(value, digits);
}

void append_significant(std::string& out, double value, int digits) {
    // 32 characters hold "-d.dddddddddddddddde-308" at 17 digits. The
    // bytes of std::to_chars(general, digits), faster (io/significant_digits.hpp).
    std::array<char, 32> buffer;
    out.append(buffer.data(), to_chars_significant(buffer.data(), value, digits));
}

std::string finite_or_empty(double value, int digits) {
    return std::isfinite(value) ? format_significant(value, digits) : std::string{};
}

}  // namespace steadyturn::io
