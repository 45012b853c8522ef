#include "io/grid_spec.hpp"
#include "io/plain_text.hpp"

#include <cmath>
#include <string>

#include "io/input_error.hpp"
#include "io/number_text.hpp"
#include "io/quoted_text.hpp"

namespace steadyturn::io {

namespace {

std::vector<std::string_view> split(std::string_view text, char separator) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    while (true) {
        const std::size_t end = text.find(separator, start);
        parts.push_back(trim_blanks(text.substr(start, end == std::string_view::npos ? end : end - start)));
        if (end == std::string_view::npos) return parts;
        start = end + 1;
    }
}

InputError grid_error(std::string_view option, std::string_view text, const std::string& what) {
    return InputError(std::string(option) + " " + in_quotes(text) + ": " + what);
}

// One number of the option; `what` names its part ("start", "step", ...).
double read_number(std::string_view part, std::string_view option, std::string_view text, std::string_view what,
                   const Rule& rule) {
    const std::optional<double> value = parse_number(part);
    if (!value) {
        throw grid_error(option, text, std::string(what) + ": expected a number, got " + in_quotes(part));
    }
    if (!rule.accepts(*value)) throw grid_error(option, text, std::string(what) + ": " + rule.violation(excerpt(part)));
    return *value;
}

void check_count(double count, std::string_view option, std::string_view text) {
    if (count > static_cast<double>(kMaxGridValues)) {
        throw grid_error(option, text, format_number(std::floor(count)) + " values, more than the limit of " +
                                           std::to_string(kMaxGridValues));
    }
}

}  // namespace

std::vector<double> parse_range(std::string_view text, std::string_view option, const Rule& rule) {
    const std::vector<std::string_view> parts = split(text, ':');
    if (parts.size() != 3) throw grid_error(option, text, "expected a range start:end:step");
    const double start = read_number(parts[0], option, text, "start", rule);
    const double end = read_number(parts[1], option, text, "end", rule);
    const double step = read_number(parts[2], option, text, "step", Rule::positive);
    if (end < start) {
        throw grid_error(option, text,
                         "end " + std::string(parts[1]) + " is below start " + std::string(parts[0]));
    }
    const double steps = (end - start) / step;
    check_count(steps + 1.0, option, text);
    const auto intervals = static_cast<std::size_t>(std::floor(steps + kRangeEndTolerance_steps));
    std::vector<double> values;
    values.reserve(intervals + 1);
    for (std::size_t i = 0; i <= intervals; ++i) values.push_back(start + static_cast<double>(i) * step);
    if (std::abs(values.back() - end) <= kRangeEndTolerance_steps * step) values.back() = end;
    return values;
}

std::vector<double> parse_list(std::string_view text, std::string_view option, const Rule& rule) {
    const std::vector<std::string_view> parts = split(text, ',');
    check_count(static_cast<double>(parts.size()), option, text);
    std::vector<double> values;
    values.reserve(parts.size());
    for (std::size_t i = 0; i < parts.size(); ++i) {
        if (parts[i].empty()) {
            throw grid_error(option, text, "value " + std::to_string(i + 1) + " is empty");
        }
        values.push_back(read_number(parts[i], option, text, "value " + std::to_string(i + 1), rule));
    }
    return values;
}

std::vector<double> parse_grid_values(std::string_view text, std::string_view option, const Rule& rule) {
    return text.find(':') != std::string_view::npos ? parse_range(text, option, rule)
                                                    : parse_list(text, option, rule);
}

std::vector<double> parse_quantity_grid(std::string_view text, std::string_view option, Dimension expected) {
    // The unit: everything after the last digit or point.
    const std::size_t last_digit = text.find_last_of("0123456789.");
    const std::string_view unit_name =
        last_digit == std::string_view::npos ? std::string_view{} : trim_blanks(text.substr(last_digit + 1));
    const std::optional<Unit> unit = find_unit(unit_name);
    if (!unit || unit->dimension != expected) {
        throw grid_error(option, text,
                         "expected " + std::string(dimension_name(expected)) + " values with their unit (" +
                             unit_names(expected) + ") after the last, e.g. 20:250:5km/h");
    }
    std::vector<double> values = parse_grid_values(text.substr(0, last_digit + 1), option, Rule::positive);
    for (double& value : values) value *= unit->si_per_unit;
    return values;
}

}  // namespace steadyturn::io
