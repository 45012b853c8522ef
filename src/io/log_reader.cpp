#include "io/log_reader.hpp"
#include "io/plain_text.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <limits>
#include <optional>

#include "io/csv_rows.hpp"
#include "io/input_error.hpp"
#include "io/log_plausibility.hpp"
#include "io/number_text.hpp"
#include "io/quoted_text.hpp"
#include "io/quantity.hpp"
#include "io/text_file.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

using solver::LogSamples;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct ChannelInfo {
    std::string_view key;
    Dimension dimension;
    std::string_view default_unit;
    std::string_view generic_column;
    std::string_view aim_column;
    std::vector<double> LogSamples::*samples;
    bool signed_channel;  // may be flipped (--flip)
};

const std::array kChannels{
    ChannelInfo{"time", Dimension::time, "s", "time", "Time", &LogSamples::time_s, false},
    ChannelInfo{"speed", Dimension::speed, "km/h", "speed", "GPS Speed", &LogSamples::speed_mps, false},
    ChannelInfo{"roll", Dimension::angle, "deg", "roll", "Roll", &LogSamples::roll_rad, true},
    ChannelInfo{"steer", Dimension::angle, "deg", "steer", "Steer", &LogSamples::steer_rad, true},
    ChannelInfo{"radius", Dimension::length, "m", "radius", "GPS Radius", &LogSamples::radius_m, false},
    ChannelInfo{"yaw_rate", Dimension::angular_rate, "deg/s", "yaw_rate", "GPS Gyro", &LogSamples::yaw_rate_radps,
                true},
    ChannelInfo{"lat_acc", Dimension::acceleration, "g", "lat_acc", "GPS LatAcc",
                &LogSamples::lateral_acceleration_mps2, true},
    ChannelInfo{"lat", Dimension::angle, "deg", "lat", "GPS Latitude", &LogSamples::latitude_rad, false},
    ChannelInfo{"lon", Dimension::angle, "deg", "lon", "GPS Longitude", &LogSamples::longitude_rad, false},
    ChannelInfo{"x", Dimension::length, "m", "x", "", &LogSamples::x_m, false},
    ChannelInfo{"y", Dimension::length, "m", "y", "", &LogSamples::y_m, false},
};

// Unit suffixes of generic column names: "speed_kmh", "yaw_rate_degps".
struct Suffix {
    std::string_view suffix;
    std::string_view unit;
};
constexpr Suffix kSuffixes[] = {
    {"s", "s"},     {"ms", "ms"},     {"m", "m"},         {"mps", "m/s"},     {"kmh", "km/h"}, {"kph", "km/h"},
    {"mph", "mph"}, {"deg", "deg"},   {"rad", "rad"},     {"degps", "deg/s"}, {"radps", "rad/s"},
    {"g", "g"},     {"mps2", "m/s^2"},
};

// AiM and the KIT data set write 10000 m where the path is straight.
constexpr double kStraightRadius_m = 10000.0;
// A logged speed is that of the rear contact point: never negative (a
// logger's speed is a magnitude), and far below this bound (1800 km/h,
// three times the motorcycle land speed record); beyond it the cell is a
// logging fault, and trimming at it would overflow.
constexpr double kMaxLoggedSpeed_mps = 500.0;
constexpr std::string_view kAimMarkerKey = "Format";
constexpr std::string_view kAimMarkerValue = "aim csv file";  // compared ignoring case

const ChannelInfo* channel_named(std::string_view key) {
    for (const ChannelInfo& c : kChannels) {
        if (c.key == key) return &c;
    }
    return nullptr;
}

std::string channel_keys(bool signed_only = false) {
    std::string out;
    for (const ChannelInfo& c : kChannels) {
        if (!signed_only || c.signed_channel) out += (out.empty() ? "" : ", ") + std::string(c.key);
    }
    return out;
}

std::vector<std::string_view> split_list(std::string_view text) {
    std::vector<std::string_view> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        out.push_back(trim_blanks(text.substr(start, comma - start)));
        start = comma + 1;
    }
    return out;
}

// "key=value,key=value" of --columns and --units.
std::map<std::string, std::string> parse_pairs(std::string_view text, std::string_view option) {
    std::map<std::string, std::string> out;
    if (trim_blanks(text).empty()) return out;
    for (const std::string_view item : split_list(text)) {
        const std::size_t eq = item.find('=');
        const std::string key(trim_blanks(item.substr(0, eq)));
        if (eq == std::string_view::npos || key.empty() || trim_blanks(item.substr(eq + 1)).empty()) {
            throw InputError(std::string(option) + " '" + std::string(text) + "': expected key=value pairs, got '" +
                             std::string(item) + "'");
        }
        if (channel_named(key) == nullptr) {
            throw InputError(std::string(option) + " '" + std::string(text) + "': unknown channel '" + key +
                             "' (expected " + channel_keys() + ")");
        }
        out[key] = std::string(trim_blanks(item.substr(eq + 1)));
    }
    return out;
}

bool is_aim_marker(const std::vector<std::string>& cells) {
    return cells.size() >= 2 && cells[0] == kAimMarkerKey && lowercase(cells[1]).find(kAimMarkerValue) != std::string::npos;
}

std::string column_list(const std::vector<std::string>& header) {
    std::string out;
    for (const std::string& h : header) out += (out.empty() ? "" : ", ") + h;
    return out;
}

// The index of `name` in the header: exact, else the one match ignoring case.
std::optional<std::size_t> find_column(const std::vector<std::string>& header, std::string_view name) {
    for (std::size_t k = 0; k < header.size(); ++k) {
        if (header[k] == name) return k;
    }
    std::optional<std::size_t> found;
    for (std::size_t k = 0; k < header.size(); ++k) {
        if (lowercase(header[k]) == lowercase(name)) {
            if (found) return std::nullopt;  // ambiguous
            found = k;
        }
    }
    return found;
}

struct Found {
    std::size_t column;
    std::optional<std::string_view> suffix_unit;
};

// A generic column: the key itself, or key_<unit suffix> ("speed_kmh").
std::optional<Found> find_generic(const std::vector<std::string>& header, std::string_view key) {
    if (const auto k = find_column(header, key)) return Found{*k, std::nullopt};
    for (const Suffix& s : kSuffixes) {
        const std::string name = std::string(key) + "_" + std::string(s.suffix);
        if (const auto k = find_column(header, name)) return Found{*k, s.unit};
    }
    return std::nullopt;
}

std::string column_label(const std::vector<std::string>& header, std::size_t k) {
    return "column " + in_quotes(header[k]) + " (" + std::to_string(k + 1) + ")";
}

// A units row: no cell is a number, and every non-empty cell names a unit
// or is blank (AiM writes " " for unit-less channels and "C", "rpm" for
// others); at least one names a unit this program knows.
bool is_units_row(const std::vector<std::string>& cells, char separator) {
    bool any_known = false;
    for (const std::string& c : cells) {
        const std::string_view t = trim_blanks(c);
        if (t.empty()) continue;
        const std::optional<double> x = cell_number(t, separator);
        if (x && !std::isnan(*x)) return false;
        any_known = any_known || find_unit(t).has_value();
    }
    return any_known;
}

struct UsedChannel {
    const ChannelInfo* info;
    std::size_t column;  // npos: time from --rate
    Unit unit;
    ChannelRead report;
    std::vector<std::size_t> lines;
};

Unit channel_unit(const ChannelInfo& c, const LogOptions& options, const std::vector<std::string>* units_row,
                  std::size_t column, std::optional<std::string_view> suffix_unit,
                  const std::vector<std::string>& header, const std::string& file, std::size_t units_line) {
    const auto given = options.units.find(std::string(c.key));
    if (given != options.units.end()) return *find_unit(given->second);  // checked when parsed
    if (units_row != nullptr && column < units_row->size() && !trim_blanks((*units_row)[column]).empty()) {
        const std::string written(trim_blanks((*units_row)[column]));
        const std::optional<Unit> u = find_unit(written);
        if (!u || u->dimension != c.dimension) {
            throw InputError(file_line(file, units_line) + column_label(header, column) + ": unit '" + written +
                             "' is not a " + std::string(dimension_name(c.dimension)) + " unit (" +
                             unit_names(c.dimension) + "): give --units " + std::string(c.key) + "=UNIT");
        }
        return *u;
    }
    if (suffix_unit) return *find_unit(*suffix_unit);
    return *find_unit(c.default_unit);
}

}  // namespace

LogOptions parse_log_options(std::string_view format, std::string_view columns, std::string_view units,
                             double rate_hz, std::string_view flip) {
    LogOptions out;
    if (format == "auto") {
        out.format = LogFormat::automatic;
    } else if (format == "aim") {
        out.format = LogFormat::aim;
    } else if (format == "generic") {
        out.format = LogFormat::generic;
    } else {
        throw InputError("--format: expected aim, generic or auto, got '" + std::string(format) + "'");
    }
    out.columns = parse_pairs(columns, "--columns");
    out.units = parse_pairs(units, "--units");
    for (const auto& [key, unit_name] : out.units) {
        const ChannelInfo& c = *channel_named(key);
        const std::optional<Unit> u = find_unit(unit_name);
        if (!u || u->dimension != c.dimension) {
            throw InputError("--units " + key + "=" + unit_name + ": expected a " +
                             std::string(dimension_name(c.dimension)) + " unit (" + unit_names(c.dimension) + ")");
        }
    }
    if (!(rate_hz >= 0.0) || !std::isfinite(rate_hz)) {
        throw InputError("--rate: expected a sample rate in Hz > 0, got " + format_number(rate_hz));
    }
    out.rate_hz = rate_hz;
    if (!trim_blanks(flip).empty()) {
        for (const std::string_view key : split_list(flip)) {
            const ChannelInfo* c = channel_named(key);
            if (c == nullptr || !c->signed_channel) {
                throw InputError("--flip '" + std::string(flip) + "': '" + std::string(key) +
                                 "' is not a signed channel (expected " + channel_keys(true) + ")");
            }
            out.flip.emplace_back(key);
        }
    }
    return out;
}

LogRead read_log(const std::string& path, const LogOptions& options) {
    const std::string content = read_text_file(path);
    const CsvLines lines = split_lines(content);
    std::size_t k = 0;  // current line index
    auto blank = [&](std::size_t i, char separator) { return blank_line(lines.text[i], separator); };
    while (k < lines.text.size() && blank(k, ',')) ++k;
    if (k == lines.text.size()) {
        throw InputError(file_line(path, 1) + "empty file (expected a header row of column names)");
    }
    LogRead out;
    const bool aim_marker = is_aim_marker(split_row(lines.text[k], ',', path, k + 1));
    if (options.format == LogFormat::aim && !aim_marker) {
        throw InputError(file_line(path, k + 1) +
                         "not an AiM CSV export (expected \"Format\",\"AiM CSV File\" on the first line)");
    }
    out.format = options.format == LogFormat::automatic ? (aim_marker ? LogFormat::aim : LogFormat::generic)
                                                        : options.format;
    if (out.format == LogFormat::aim) {
        // Metadata rows up to a blank line (RS3: a line of commas).
        while (k < lines.text.size() && !blank(k, ',')) ++k;
        while (k < lines.text.size() && blank(k, ',')) ++k;
        if (k == lines.text.size()) {
            throw InputError(file_line(path, lines.text.size()) +
                             "AiM CSV: no header row after the metadata and its blank line");
        }
    } else {
        // Comment lines ('#') may precede the header.
        while (k < lines.text.size() && (blank(k, ',') || lines.text[k].front() == '#')) ++k;
        if (k == lines.text.size()) {
            throw InputError(file_line(path, 1) + "empty file (expected a header row of column names)");
        }
    }
    const char sep = detect_separator(lines.text[k]);
    out.separator = sep;
    const std::size_t header_line = k + 1;
    std::vector<std::string> header = split_row(lines.text[k++], sep, path, header_line);
    while (!header.empty() && trim_blanks(header.back()).empty()) header.pop_back();  // RS3's padding
    while (k < lines.text.size() && blank(k, sep)) ++k;
    std::optional<std::vector<std::string>> units_row;
    const std::size_t units_line = k + 1;
    if (k < lines.text.size()) {
        std::vector<std::string> cells = split_row(lines.text[k], sep, path, units_line);
        if (is_units_row(cells, sep)) {
            units_row = std::move(cells);
            ++k;
        }
    }

    std::vector<UsedChannel> used;
    for (const ChannelInfo& c : kChannels) {
        const auto named = options.columns.find(std::string(c.key));
        const bool explicit_name = named != options.columns.end();
        std::optional<Found> found;
        std::string name;
        if (explicit_name) {
            name = named->second;
            if (const auto col = find_column(header, name)) found = Found{*col, std::nullopt};
        } else if (out.format == LogFormat::aim && !c.aim_column.empty()) {
            name = std::string(c.aim_column);
            if (const auto col = find_column(header, name)) found = Found{*col, std::nullopt};
        } else if (out.format != LogFormat::aim) {
            name = std::string(c.generic_column);
            found = find_generic(header, c.generic_column);
        }
        const bool from_rate = c.key == "time" && options.rate_hz > 0.0;
        if (from_rate && found) {
            throw InputError(file_line(path, header_line) + "--rate " + format_number(options.rate_hz) +
                             ", but the log has a time " + column_label(header, found->column) +
                             ": give one or the other");
        }
        if (from_rate) {
            used.push_back({&c, std::string::npos, *find_unit("s"), {std::string(c.key), "(--rate)", "s"}, {}});
            continue;
        }
        const bool required = c.key == "time" ||
                              std::find(options.required.begin(), options.required.end(), c.key) != options.required.end();
        if (!found) {
            if (!required && !explicit_name) continue;
            std::string hint = "name it with --columns " + std::string(c.key) + "=NAME";
            if (c.key == "time") hint += ", or give the sample rate with --rate HZ";
            throw InputError(file_line(path, header_line) + "no column '" + name + "' for " + std::string(c.key) +
                             " (columns: " + column_list(header) + "); " + hint);
        }
        const Unit unit = channel_unit(c, options, units_row ? &*units_row : nullptr, found->column,
                                       found->suffix_unit, header, path, units_line);
        ChannelRead report{std::string(c.key), header[found->column], std::string(unit.name)};
        report.flipped = std::find(options.flip.begin(), options.flip.end(), c.key) != options.flip.end();
        used.push_back({&c, found->column, unit, report, {}});
    }
    for (const std::string& key : options.flip) {
        bool read = false;
        for (const UsedChannel& u : used) read = read || u.info->key == key;
        if (!read) throw InputError("--flip " + key + ": " + path + " has no " + key + " channel");
    }

    std::size_t rows = 0;
    for (; k < lines.text.size(); ++k) {
        if (blank(k, sep)) continue;
        const std::size_t line = k + 1;
        std::vector<std::string> cells = split_row(lines.text[k], sep, path, line);
        // Cells beyond the header must be empty (RS3 pads every row).
        while (cells.size() > header.size() && trim_blanks(cells.back()).empty()) cells.pop_back();
        if (cells.size() != header.size()) {
            throw InputError(file_line(path, line) + "expected " + std::to_string(header.size()) +
                             " cells as the header has, got " + std::to_string(cells.size()));
        }
        for (UsedChannel& u : used) {
            std::vector<double>& samples = out.samples.*(u.info->samples);
            u.lines.push_back(line);
            if (u.column == std::string::npos) {
                samples.push_back(static_cast<double>(rows) / options.rate_hz);
                continue;
            }
            // Empty and NaN cells are dropped below; an infinity is no reading.
            const std::optional<double> x = cell_number(cells[u.column], sep);
            if (!x || std::isinf(*x)) {
                throw InputError(file_line(path, line) + column_label(header, u.column) + ": expected a number, got " +
                                 in_quotes(cells[u.column]));
            }
            double value = *x * u.unit.si_per_unit;
            if (std::isnan(value)) {
                ++u.report.dropped;
            } else if (u.info->samples == &LogSamples::radius_m && std::abs(*x) * u.unit.si_per_unit >= kStraightRadius_m) {
                ++u.report.straight;
                value = kNaN;
            } else if (u.report.flipped) {
                value = -value;
            }
            if (u.info->samples == &LogSamples::time_s) {
                if (std::isnan(value)) {
                    throw InputError(file_line(path, line) + column_label(header, u.column) +
                                     ": expected a time, got an empty cell");
                }
                if (!samples.empty() && value < samples.back()) {
                    throw InputError(file_line(path, line) + column_label(header, u.column) + ": time " +
                                     cells[u.column] + " goes backwards (the row before is at " +
                                     format_number(samples.back() / u.unit.si_per_unit) + ")");
                }
            }
            if (u.info->samples == &LogSamples::speed_mps && !std::isnan(value) &&
                !(value >= 0.0 && value <= kMaxLoggedSpeed_mps)) {
                throw InputError(file_line(path, line) + column_label(header, u.column) + ": speed " +
                                 in_quotes(cells[u.column]) + " is outside [0, " + format_number(kMaxLoggedSpeed_mps) +
                                 "] m/s (" + format_number(kMaxLoggedSpeed_mps * kKmhPerMps) + " km/h)");
            }
            samples.push_back(value);
        }
        ++rows;
    }
    if (rows == 0) {
        throw InputError(file_line(path, header_line) + "no data rows after the header");
    }
    for (UsedChannel& u : used) {
        if (u.column != std::string::npos) {
            check_plausible(path, column_label(header, u.column),
                            {u.info->key, u.info->dimension, u.unit.name, u.unit.si_per_unit,
                             &(out.samples.*(u.info->samples)), &u.lines});
        }
        out.channels.push_back(u.report);
    }
    const bool has_x = !out.samples.x_m.empty(), has_y = !out.samples.y_m.empty();
    const bool has_lat = !out.samples.latitude_rad.empty(), has_lon = !out.samples.longitude_rad.empty();
    if (has_x != has_y || has_lat != has_lon) {
        throw InputError(file_line(path, header_line) + "a ground track needs both " +
                         std::string(has_x != has_y ? "x and y" : "lat and lon") + " (columns: " +
                         column_list(header) + ")");
    }
    return out;
}

}  // namespace steadyturn::io
