#include "io/quantity.hpp"

#include <array>
#include <cctype>
#include <cmath>

#include "io/input_error.hpp"
#include "io/number_text.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

constexpr double kMpsPerKmh = 1.0 / kKmhPerMps;
constexpr double kSecondsPerMillisecond = 1e-3;
// International mile, 1609.344 m exactly, per hour.
constexpr double kMpsPerMph = 1609.344 / 3600.0;

struct UnitEntry {
    Unit unit;
    bool alias;  // accepted, but not listed in messages
};

constexpr std::array kUnits{
    UnitEntry{{"s", Dimension::time, 1.0}, false},
    UnitEntry{{"ms", Dimension::time, kSecondsPerMillisecond}, false},
    UnitEntry{{"sec", Dimension::time, 1.0}, true},
    UnitEntry{{"m", Dimension::length, 1.0}, false},
    UnitEntry{{"m/s", Dimension::speed, 1.0}, false},
    UnitEntry{{"km/h", Dimension::speed, kMpsPerKmh}, false},
    UnitEntry{{"mph", Dimension::speed, kMpsPerMph}, false},
    UnitEntry{{"kph", Dimension::speed, kMpsPerKmh}, true},
    UnitEntry{{"deg", Dimension::angle, kRadPerDeg}, false},
    UnitEntry{{"rad", Dimension::angle, 1.0}, false},
    UnitEntry{{"deg/s", Dimension::angular_rate, kRadPerDeg}, false},
    UnitEntry{{"rad/s", Dimension::angular_rate, 1.0}, false},
    UnitEntry{{"deg/sec", Dimension::angular_rate, kRadPerDeg}, true},
    UnitEntry{{"g", Dimension::acceleration, kStandardGravity_mps2}, false},
    UnitEntry{{"m/s^2", Dimension::acceleration, 1.0}, false},
    UnitEntry{{"m/s2", Dimension::acceleration, 1.0}, true},
    UnitEntry{{"m/s²", Dimension::acceleration, 1.0}, true},
};

const std::array<Unit, kUnits.size()> kUnitList = [] {
    std::array<Unit, kUnits.size()> list{};
    for (std::size_t i = 0; i < kUnits.size(); ++i) list[i] = kUnits[i].unit;
    return list;
}();

// An example for messages, one per dimension.
std::string_view example(Dimension d) {
    switch (d) {
        case Dimension::time: return "1.5s";
        case Dimension::length: return "30m";
        case Dimension::speed: return "40km/h";
        case Dimension::angle: return "35deg";
        case Dimension::angular_rate: return "30deg/s";
        case Dimension::acceleration: return "0.7g";
    }
    return "";
}

// Where the number ends and the unit begins: the unit is the trailing run of
// letters, '/', '^' and digits after the last letter-or-slash boundary.
std::size_t unit_start(std::string_view text) {
    std::size_t k = text.size();
    auto unit_char = [](char c) {
        return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '/' || c == '^';
    };
    // Trailing digits belong to the unit only when a unit character precedes
    // them ("m/s2", "m/s^2"); otherwise they are the number.
    std::size_t j = k;
    while (j > 0 && std::isdigit(static_cast<unsigned char>(text[j - 1])) != 0) --j;
    if (j > 0 && j < k && unit_char(text[j - 1])) k = j;
    while (k > 0 && unit_char(text[k - 1])) --k;
    // An exponent marker belongs to the number: "1e3m" is 1e3 m, not 1 "em".
    if (k > 0 && k < text.size() && (text[k] == 'e' || text[k] == 'E') && k + 1 < text.size() &&
        (text[k + 1] == '-' || text[k + 1] == '+' || std::isdigit(static_cast<unsigned char>(text[k + 1])) != 0)) {
        return text.size();
    }
    return k;
}

std::string_view trim_spaces(std::string_view s) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    return s;
}

InputError quantity_error(std::string_view option, std::string_view text, const std::string& what) {
    return InputError(std::string(option) + " '" + std::string(text) + "': " + what);
}

std::string all_unit_names() {
    std::string out;
    for (const UnitEntry& e : kUnits) {
        if (!e.alias) out += (out.empty() ? "" : ", ") + std::string(e.unit.name);
    }
    return out;
}

}  // namespace

std::span<const Unit> known_units() { return kUnitList; }

std::optional<Unit> find_unit(std::string_view name) {
    for (const UnitEntry& e : kUnits) {
        if (e.unit.name == name) return e.unit;
    }
    return std::nullopt;
}

std::string unit_names(Dimension d) {
    std::string out;
    for (const UnitEntry& e : kUnits) {
        if (e.unit.dimension == d && !e.alias) out += (out.empty() ? "" : ", ") + std::string(e.unit.name);
    }
    return out;
}

std::string_view dimension_name(Dimension d) {
    switch (d) {
        case Dimension::time: return "time";
        case Dimension::length: return "length";
        case Dimension::speed: return "speed";
        case Dimension::angle: return "angle";
        case Dimension::angular_rate: return "angular rate";
        case Dimension::acceleration: return "acceleration";
    }
    return "quantity";
}

Quantity parse_quantity(std::string_view text, std::string_view option) {
    const std::string_view t = trim_spaces(text);
    const std::size_t split = unit_start(t);
    const std::string_view number_text = trim_spaces(t.substr(0, split));
    const std::string_view unit_text = t.substr(split);
    const std::optional<double> number = parse_number(number_text);
    if (unit_text.empty()) {
        throw quantity_error(option, text, "expected a number with its unit (" + all_unit_names() + "), e.g. 40km/h");
    }
    const std::optional<Unit> unit = find_unit(unit_text);
    if (!unit) {
        throw quantity_error(option, text, "unknown unit '" + std::string(unit_text) + "' (expected one of " +
                                               all_unit_names() + ")");
    }
    if (!number || !std::isfinite(*number)) {
        throw quantity_error(option, text, "expected a finite number before the unit, got '" +
                                               std::string(number_text) + "'");
    }
    return {unit->dimension, *number * unit->si_per_unit};
}

double parse_quantity_si(std::string_view text, std::string_view option, Dimension expected) {
    const std::string_view name = dimension_name(expected);
    // "an angle", "an acceleration", "a speed".
    const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
    const std::string_view article = vowel ? "an " : "a ";
    const std::string wanted = "expected " + std::string(article) + std::string(name) + " with its unit (" +
                               unit_names(expected) + "), e.g. " + std::string(example(expected));
    const std::string_view t = trim_spaces(text);
    if (unit_start(t) == t.size()) throw quantity_error(option, text, wanted);
    const Quantity q = parse_quantity(text, option);
    if (q.dimension != expected) throw quantity_error(option, text, wanted);
    return q.value_si;
}

}  // namespace steadyturn::io
