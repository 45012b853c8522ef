#include "io/trim_format.hpp"

#include <cmath>

#include "io/number_text.hpp"
#include "io/trim_target.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

// As the point's columns (io/point_columns.cpp): 15 significant digits.
constexpr int kSignificantDigits = 15;

std::string number_cell(double x) { return std::isfinite(x) ? format_significant(x, kSignificantDigits) : ""; }

std::string optional_cell(const std::optional<double>& x, double scale) {
    return x ? number_cell(*x * scale) : std::string{};
}

}  // namespace

std::vector<LeadingCell> trim_cells(const solver::TrimResult& t) {
    constexpr bool kText = true;
    return {
        {"trim_status", std::string(solver::to_string(t.status)), kText},
        {"trim_reason", t.reason, kText},
        {"target", target_label(t.target), kText},
        {"target_speed_kmh", optional_cell(t.target.speed_mps, kKmhPerMps)},
        {"target_radius_m", optional_cell(t.target.radius_m, 1.0)},
        {"target_roll_deg", optional_cell(t.target.roll_rad, 1.0 / kRadPerDeg)},
        {"speed_error_rel", number_cell(t.speed_error_rel)},
        {"radius_error_rel", number_cell(t.radius_error_rel)},
        {"trim_iterations", std::to_string(t.iterations)},
        {"point_solves", std::to_string(t.point_solves)},
    };
}

}  // namespace steadyturn::io
