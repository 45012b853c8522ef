#include "io/trim_format.hpp"

#include <cmath>

#include "io/number_text.hpp"
#include "io/trim_target.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

std::string optional_cell(const std::optional<double>& x, double scale, int digits) {
    return x ? finite_or_empty(*x * scale, digits) : std::string{};
}

}  // namespace

std::vector<LeadingCell> trim_cells(const solver::TrimResult& t, int digits) {
    constexpr bool kText = true;
    return {
        {"trim_status", std::string(solver::to_string(t.status)), kText},
        {"trim_reason", t.reason, kText},
        {"target", target_label(t.target), kText},
        {"target_speed_kmh", optional_cell(t.target.speed_mps, kKmhPerMps, digits)},
        {"target_radius_m", optional_cell(t.target.radius_m, 1.0, digits)},
        {"target_roll_deg", optional_cell(t.target.roll_rad, 1.0 / kRadPerDeg, digits)},
        {"speed_error_rel", finite_or_empty(t.speed_error_rel, digits)},
        {"radius_error_rel", finite_or_empty(t.radius_error_rel, digits)},
        {"trim_iterations", std::to_string(t.iterations)},
        {"point_solves", std::to_string(t.point_solves)},
    };
}

}  // namespace steadyturn::io
