#include "io/compare_format.hpp"

#include <array>
#include <cmath>
#include <functional>

#include "io/input_error.hpp"
#include "io/number_text.hpp"
#include "io/text_table.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

using solver::SegmentComparison;
struct CompareColumn {
    std::string_view name;
    bool in_table;
    std::function<std::string(const SegmentComparison&, std::size_t index, int digits)> text;
};

// A column of a number, from the comparison.
CompareColumn numeric(std::string_view name, bool in_table, std::function<double(const SegmentComparison&)> value) {
    return {name, in_table,
            [value](const SegmentComparison& c, std::size_t, int digits) { return finite_or_empty(value(c), digits); }};
}

// Of the predicted point, NaN unless trimmed.
double predicted(const SegmentComparison& c, double solver::PointResult::*field) {
    return c.trim.status == solver::TrimStatus::trimmed ? c.trim.point.*field : solver::kNaN;
}

double degrees(double rad) { return rad_to_deg(rad); }

constexpr bool kTable = true;

const std::vector<CompareColumn>& columns() {
    using solver::PointResult;
    static const std::vector<CompareColumn> kColumns{
        {"segment", kTable, [](const SegmentComparison&, std::size_t i, int) { return std::to_string(i + 1); }},
        numeric("start_s", kTable, [](const auto& c) { return c.measured.start_s; }),
        numeric("end_s", kTable, [](const auto& c) { return c.measured.end_s; }),
        numeric("duration_s", !kTable, [](const auto& c) { return c.measured.end_s - c.measured.start_s; }),
        numeric("samples", !kTable,
                [](const auto& c) { return double(c.measured.segment.last - c.measured.segment.first + 1); }),
        numeric("roll_deg", kTable, [](const auto& c) { return degrees(c.measured.roll_rad); }),
        numeric("speed_kmh", kTable, [](const auto& c) { return c.measured.speed_mps * kKmhPerMps; }),
        numeric("steer_meas_deg", kTable, [](const auto& c) { return degrees(c.measured.steer_rad); }),
        numeric("steer_pred_deg", kTable, [](const auto& c) { return degrees(predicted(c, &PointResult::steer_rad)); }),
        numeric("steer_residual_deg", kTable, [](const auto& c) { return degrees(c.steer_residual_rad); }),
        numeric("radius_meas_m", kTable, [](const auto& c) { return std::abs(c.measured.radius_m); }),
        numeric("radius_pred_m", kTable, [](const auto& c) { return predicted(c, &PointResult::radius_m); }),
        numeric("radius_residual_m", kTable, [](const auto& c) { return c.radius_residual_m; }),
        numeric("yaw_rate_meas_degps", !kTable, [](const auto& c) { return degrees(std::abs(c.measured.yaw_rate_radps)); }),
        numeric("yaw_rate_pred_degps", !kTable,
                [](const auto& c) { return degrees(std::abs(predicted(c, &PointResult::yaw_rate_radps))); }),
        numeric("yaw_rate_residual_degps", !kTable, [](const auto& c) { return degrees(c.yaw_rate_residual_radps); }),
        numeric("lat_acc_meas_mps2", kTable, [](const auto& c) { return std::abs(c.measured.lateral_acceleration_mps2); }),
        numeric("lat_acc_pred_mps2", kTable, [](const auto& c) { return std::abs(c.predicted_lateral_acceleration_mps2); }),
        numeric("lat_acc_residual_mps2", kTable, [](const auto& c) { return c.lateral_acceleration_residual_mps2; }),
        numeric("roll_spread_deg", !kTable, [](const auto& c) { return degrees(c.measured.roll_spread_rad); }),
        numeric("steer_spread_deg", !kTable, [](const auto& c) { return degrees(c.measured.steer_spread_rad); }),
        numeric("speed_spread_kmh", !kTable, [](const auto& c) { return c.measured.speed_spread_mps * kKmhPerMps; }),
        {"trim_status", kTable, [](const auto& c, std::size_t, int) { return std::string(solver::to_string(c.trim.status)); }},
        {"trim_reason", kTable, [](const auto& c, std::size_t, int) { return c.trim.reason; }},
        numeric("slip_diff_deg", !kTable,
                [](const auto& c) { return degrees(predicted(c, &PointResult::slip_difference_rad)); }),
        numeric("steer_torque_Nm", !kTable, [](const auto& c) { return predicted(c, &PointResult::steer_torque_Nm); }),
        numeric("mass_centre_roll_pred_deg", !kTable,
                [](const auto& c) { return degrees(predicted(c, &PointResult::mass_centre_roll_rad)); }),
        numeric("rider_lean_in_deg", !kTable,
                [](const auto& c) { return degrees(predicted(c, &PointResult::rider_lean_in_rad)); }),
        numeric("rider_offset_in_m", !kTable, [](const auto& c) { return predicted(c, &PointResult::rider_offset_in_m); }),
    };
    return kColumns;
}

// Summary figures to 6 significant digits: residuals of noisy logs, not round-off.
constexpr int kSummaryDigits = 6;

std::string brief(double x) { return std::isfinite(x) ? format_significant(x, kSummaryDigits) : std::string("-"); }

void write_statistics(std::ostream& out, std::string_view name, const solver::ResidualStatistics& s, double scale) {
    if (s.count == 0) return;
    out << "# " << name << ": mean " << brief(s.mean * scale) << ", rms " << brief(s.rms * scale) << ", sd "
        << brief(s.sd * scale) << ", max_abs " << brief(s.max_abs * scale) << " (" << s.count << " segments)\n";
}

void write_sign(std::ostream& out, std::string_view key, std::size_t opposite, std::size_t signed_count) {
    if (opposite == 0) return;
    out << "# " << key << ": sign opposite to the roll's in " << opposite << " of " << signed_count
        << " segments (MODEL.md §1: right turns positive); if the logger counts the other way, give --flip " << key
        << "\n";
}

}  // namespace

CompareFormat parse_compare_format(std::string_view text) {
    if (text == "csv") return CompareFormat::csv;
    if (text == "table") return CompareFormat::table;
    throw InputError("--output-format: expected csv or table, got '" + std::string(text) + "'");
}

void write_compare_summary(std::ostream& out, const solver::CompareSummary& s) {
    out << "# segments: " << s.segments << " (trimmed " << s.trimmed << ")\n";
    write_statistics(out, "steer_residual_deg", s.steer_rad, 1.0 / kRadPerDeg);
    write_statistics(out, "radius_residual_m", s.radius_m, 1.0);
    write_statistics(out, "yaw_rate_residual_degps", s.yaw_rate_radps, 1.0 / kRadPerDeg);
    write_statistics(out, "lat_acc_residual_mps2", s.lateral_acceleration_mps2, 1.0);
    write_sign(out, "yaw_rate", s.yaw_rate_sign_opposite, s.yaw_rate_signed);
    write_sign(out, "lat_acc", s.lateral_acceleration_sign_opposite, s.lateral_acceleration_signed);
}

void write_rider_pose(std::ostream& out, const vehicle::Vehicle& v) {
    if (!v.rider) {
        out << "# rider: no rider block (merged into the rear frame, not posed)\n";
        return;
    }
    out << "# rider: lean_in_deg " << brief(rad_to_deg(v.rider->pose.lean_in_rad)) << ", offset_in_m "
        << brief(v.rider->pose.offset_in_m) << ", towards the inside of each segment's turn (MODEL.md §11)\n";
}

void write_log_description(std::ostream& out, const LogDescription& log) {
    out << "# log: " << log.read->samples.size() << " samples, "
        << (log.read->format == LogFormat::aim ? "AiM CSV" : "generic CSV")
        << (log.read->separator == ';' ? " with ';' and decimal commas" : "") << "\n";
    for (const ChannelRead& c : log.read->channels) {
        out << "# channel " << c.key << ": column '" << c.column << "', " << c.unit;
        if (c.flipped) out << ", flipped";
        if (c.dropped > 0) out << ", " << c.dropped << " empty or NaN cells dropped";
        if (c.straight > 0) out << ", " << c.straight << " straight (radius >= 10000 m)";
        out << "\n";
    }
    for (const std::string& key : *log.derived) {
        out << "# channel " << key << ": derived from the ground track, window " << brief(log.smooth_s)
            << " s (docs/compare.md)\n";
    }
    if (log.lean->circular) {
        out << "# roll: equals atan(lat_acc/g) to " << brief(rad_to_deg(log.lean->rms_rad)) << " deg rms over "
            << log.lean->samples
            << " samples: a lean computed from the lateral acceleration, not measured; comparing the model with "
               "it is circular\n";
    }
}

void write_comparison(std::ostream& out, const std::vector<SegmentComparison>& comparisons, CompareFormat format,
                      int digits) {
    write_compare_summary(out, solver::summarise(comparisons));
    TextTable table;
    for (const CompareColumn& c : columns()) {
        if (format == CompareFormat::csv || c.in_table) table.header.emplace_back(c.name);
    }
    for (std::size_t i = 0; i < comparisons.size(); ++i) {
        std::vector<std::string> row;
        for (const CompareColumn& c : columns()) {
            if (format == CompareFormat::csv) row.push_back(c.text(comparisons[i], i, digits));
            if (format == CompareFormat::table && c.in_table) {
                row.push_back(readable_cell(c.text(comparisons[i], i, kDefaultSignificantDigits)));
            }
        }
        table.rows.push_back(std::move(row));
    }
    if (format == CompareFormat::table) {
        write_text_table(out, table);
        return;
    }
    auto csv_line = [&out](const std::vector<std::string>& row) {
        for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << row[k];
        out << '\n';
    };
    csv_line(table.header);
    for (const auto& row : table.rows) csv_line(row);
}

}  // namespace steadyturn::io
