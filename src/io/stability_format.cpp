#include "io/stability_format.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/number_text.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

// Table: fewer digits, for people.
constexpr int kTableDigits = 6;

struct Cell {
    std::string_view name;
    std::string text;
    bool is_text;
};

std::vector<Cell> point_cells(const solver::StabilityPoint& p, int digits) {
    const bool has = p.has_spectrum();
    const solver::PointResult& r = p.point;
    return {
        {"status", p.status, true},
        {"reason", p.reason, true},
        {"control", std::string(dynamics::to_string(p.control)), true},
        {"roll_deg", finite_or_empty(rad_to_deg(r.roll_rad), digits), false},
        {"steer_deg", finite_or_empty(rad_to_deg(r.steer_rad), digits), false},
        {"speed_mps", finite_or_empty(r.speed_mps, digits), false},
        {"speed_kmh", finite_or_empty(r.speed_mps * kKmhPerMps, digits), false},
        {"radius_m", finite_or_empty(r.radius_m, digits), false},
        {"steer_torque_Nm", finite_or_empty(r.steer_torque_Nm, digits), false},
        {"drive_torque_Nm", finite_or_empty(r.drive_torque_Nm, digits), false},
        {"check_relative_equilibrium", finite_or_empty(p.check_relative_equilibrium, digits), false},
        {"stable", has ? std::string(p.spectrum.stable ? "yes" : "no") : "", true},
        {"largest_real_per_s", has ? finite_or_empty(p.spectrum.largest_real, digits) : "", false},
    };
}

std::vector<Cell> mode_cells(const dynamics::Mode& m, int digits) {
    return {
        {"mode", m.name, true},
        {"real_per_s", finite_or_empty(m.eigenvalue.real(), digits), false},
        {"imag_per_s", finite_or_empty(m.eigenvalue.imag(), digits), false},
        {"frequency_Hz", finite_or_empty(m.frequency_Hz, digits), false},
        {"damping_ratio", finite_or_empty(m.damping_ratio, digits), false},
        {"time_to_half_or_double_s", finite_or_empty(m.time_to_half_or_double_s, digits), false},
        {"steer_roll_ratio", finite_or_empty(m.steer_roll_ratio, digits), false},
        {"roll_participation", finite_or_empty(m.roll, digits), false},
        {"steer_participation", finite_or_empty(m.steer, digits), false},
        {"yaw_participation", finite_or_empty(m.yaw, digits), false},
        {"lateral_participation", finite_or_empty(m.lateral, digits), false},
    };
}

std::string json_value(const Cell& c) {
    if (c.is_text) return '"' + c.text + '"';
    return c.text.empty() ? "null" : c.text;
}

void write_json_point(std::ostream& out, const solver::StabilityPoint& p, const std::string& indent) {
    out << indent << "{\n";
    for (const Cell& c : point_cells(p, kDefaultSignificantDigits)) {
        out << indent << "  \"" << c.name << "\": " << json_value(c) << ",\n";
    }
    out << indent << "  \"modes\": [";
    for (std::size_t i = 0; i < p.spectrum.modes.size(); ++i) {
        out << (i == 0 ? "\n" : ",\n") << indent << "    {";
        const std::vector<Cell> cells = mode_cells(p.spectrum.modes[i], kDefaultSignificantDigits);
        for (std::size_t k = 0; k < cells.size(); ++k) {
            out << (k == 0 ? "" : ", ") << '"' << cells[k].name << "\": " << json_value(cells[k]);
        }
        out << "}";
    }
    out << (p.spectrum.modes.empty() ? "]\n" : "\n" + indent + "  ]\n") << indent << "}";
}

void write_csv(std::ostream& out, std::span<const solver::StabilityPoint> points) {
    solver::StabilityPoint empty;
    const dynamics::Mode no_mode;
    bool first = true;
    for (const Cell& c : point_cells(empty, kDefaultSignificantDigits)) {
        out << (first ? "" : ",") << c.name;
        first = false;
    }
    for (const Cell& c : mode_cells(no_mode, kDefaultSignificantDigits)) out << ',' << c.name;
    out << '\n';
    for (const solver::StabilityPoint& p : points) {
        const std::vector<Cell> leading = point_cells(p, kDefaultSignificantDigits);
        auto row = [&](const std::vector<Cell>& modes) {
            bool f = true;
            for (const Cell& c : leading) {
                out << (f ? "" : ",") << c.text;
                f = false;
            }
            for (const Cell& c : modes) out << ',' << c.text;
            out << '\n';
        };
        if (p.spectrum.modes.empty()) {
            std::vector<Cell> blank = mode_cells(no_mode, kDefaultSignificantDigits);
            for (Cell& c : blank) c.text.clear();
            row(blank);
        }
        for (const dynamics::Mode& m : p.spectrum.modes) row(mode_cells(m, kDefaultSignificantDigits));
    }
}

void write_table(std::ostream& out, std::span<const solver::StabilityPoint> points) {
    constexpr int kNameWidth = 28;
    constexpr int kColumnWidth = 12;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const solver::StabilityPoint& p = points[i];
        if (i > 0) out << '\n';
        for (const Cell& c : point_cells(p, kTableDigits)) {
            if (c.text.empty()) continue;
            out << std::left << std::setw(kNameWidth) << c.name << ' ' << c.text << '\n';
        }
        if (p.spectrum.modes.empty()) continue;
        const dynamics::Mode no_mode;
        const std::array<std::string_view, 11> heads{"mode", "Re s 1/s", "Im s 1/s", "f Hz", "zeta", "t1/2|x2 s",
                                                     "q=|d/phi|", "roll", "steer", "yaw", "lateral"};
        for (std::string_view h : heads) out << std::left << std::setw(kColumnWidth) << h;
        out << '\n';
        for (const dynamics::Mode& m : p.spectrum.modes) {
            for (const Cell& c : mode_cells(m, kTableDigits)) out << std::left << std::setw(kColumnWidth) << c.text;
            out << '\n';
        }
    }
}

constexpr std::array<std::string_view, 7> kSummaryColumns{
    "weave_frequency_Hz", "weave_damping_ratio", "wobble_frequency_Hz", "wobble_damping_ratio",
    "capsize_rate_per_s", "largest_real_per_s", "stable"};

}  // namespace

dynamics::Control parse_control(std::string_view text) {
    if (text == "free") return dynamics::Control::free;
    if (text == "fixed") return dynamics::Control::fixed;
    throw InputError("--control: expected free or fixed, got '" + std::string(text) + "'");
}

void write_stability(std::ostream& out, std::span<const solver::StabilityPoint> points, PointFormat format,
                     bool locus) {
    switch (format) {
        case PointFormat::table: write_table(out, points); break;
        case PointFormat::csv: write_csv(out, points); break;
        case PointFormat::json:
            if (!locus && points.size() == 1) {
                write_json_point(out, points[0], "");
                out << '\n';
                break;
            }
            out << "[\n";
            for (std::size_t i = 0; i < points.size(); ++i) {
                write_json_point(out, points[i], "  ");
                out << (i + 1 == points.size() ? "\n" : ",\n");
            }
            out << "]\n";
            break;
    }
}

std::span<const std::string_view> stability_summary_columns() { return kSummaryColumns; }

std::vector<std::string> stability_summary_cells(const dynamics::Spectrum& s) {
    if (s.modes.empty()) return std::vector<std::string>(kSummaryColumns.size());
    const dynamics::ModeSummary m = dynamics::summarise(s);
    const auto cell = [](double x) { return finite_or_empty(x, kDefaultSignificantDigits); };
    return {cell(m.weave_frequency_Hz),  cell(m.weave_damping_ratio), cell(m.wobble_frequency_Hz),
            cell(m.wobble_damping_ratio), cell(m.capsize_rate_per_s),  cell(m.largest_real_per_s),
            m.stable ? "yes" : "no"};
}

}  // namespace steadyturn::io
