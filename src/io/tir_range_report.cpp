#include "io/tir_range_report.hpp"

#include <optional>

#include "io/input_error.hpp"
#include "io/tir_loader.hpp"
#include "tyre/mf6_ranges.hpp"

namespace steadyturn::io {

namespace {

struct WheelCase {
    const tyre::Tyre& tyre;
    const solver::WheelReport& report;
};

std::optional<tyre::TirRangeViolation> violation(const WheelCase& w) {
    return tyre::tir_range_violation(w.tyre, w.report.slip_rad, w.report.camber_rad, w.report.load_N,
                                     w.report.kappa);
}

// Every input outside, not only the first, for the per-input counts.
void count_inputs(const WheelCase& w, std::array<std::size_t, 4>& counts) {
    if (w.tyre.kind != tyre::TyreModelKind::tir) return;
    const tyre::MF6Ranges& r = w.tyre.mf6.ranges;
    const std::array<std::array<double, 3>, 4> checks{{{w.report.load_N, r.FZMIN, r.FZMAX},
                                                       {w.report.kappa, r.KPUMIN, r.KPUMAX},
                                                       {w.report.slip_rad, r.ALPMIN, r.ALPMAX},
                                                       {w.report.camber_rad, r.CAMMIN, r.CAMMAX}}};
    for (std::size_t i = 0; i < checks.size(); ++i) {
        if (checks[i][0] < checks[i][1] || checks[i][0] > checks[i][2]) ++counts[i];
    }
}

std::string wheel_counts(const char* wheel, const std::array<std::size_t, 4>& counts) {
    constexpr std::array<const char*, 4> names{"load", "kappa", "slip angle", "camber"};
    std::string out;
    for (std::size_t i = 0; i < counts.size(); ++i) {
        if (counts[i] == 0) continue;
        out += (out.empty() ? std::string(wheel) + ": " : std::string(", ")) + names[i] + " " +
               std::to_string(counts[i]);
    }
    return out;
}

}  // namespace

TirRangeUse count_tir_range_use(const vehicle::Vehicle& v, std::span<const solver::PointResult> points) {
    TirRangeUse use;
    use.has_tir = v.rear_wheel.tyre.kind == tyre::TyreModelKind::tir ||
                  v.front_wheel.tyre.kind == tyre::TyreModelKind::tir;
    for (const solver::PointResult& p : points) {
        if (p.status != solver::PointStatus::solved) continue;
        ++use.solved;
        const WheelCase rear{v.rear_wheel.tyre, p.rear};
        const WheelCase front{v.front_wheel.tyre, p.front};
        if (violation(rear) || violation(front)) ++use.outside;
        count_inputs(rear, use.rear);
        count_inputs(front, use.front);
    }
    return use;
}

TirRangeUse& operator+=(TirRangeUse& total, const TirRangeUse& part) {
    total.has_tir = total.has_tir || part.has_tir;
    total.solved += part.solved;
    total.outside += part.outside;
    for (std::size_t i = 0; i < total.rear.size(); ++i) {
        total.rear[i] += part.rear[i];
        total.front[i] += part.front[i];
    }
    return total;
}

std::string tir_range_line(const TirRangeUse& use) {
    if (!use.has_tir) return "";
    std::string detail = wheel_counts("rear", use.rear);
    const std::string front = wheel_counts("front", use.front);
    if (!front.empty()) detail += (detail.empty() ? "" : "; ") + front;
    return "# tir_ranges: " + std::to_string(use.outside) + " of " + std::to_string(use.solved) +
           " solved points use a .tir tyre outside its validity ranges" + (detail.empty() ? "" : " (" + detail + ")");
}

void check_tir_ranges(const LoadedVehicle& loaded, const solver::PointResult& p) {
    if (p.status != solver::PointStatus::solved) return;
    const vehicle::Vehicle& v = loaded.vehicle;
    const std::array<std::pair<WheelCase, const std::string*>, 2> wheels{
        {{{v.rear_wheel.tyre, p.rear}, &loaded.rear_tyre_file},
         {{v.front_wheel.tyre, p.front}, &loaded.front_tyre_file}}};
    for (const auto& [w, file] : wheels) {
        if (w.tyre.kind != tyre::TyreModelKind::tir || w.tyre.mf6.range_mode != tyre::TirRangeMode::error) continue;
        if (const auto out = violation(w)) {
            throw InputError(*file + ": the steady turn needs " + describe_range_violation(*out) +
                             " (validity: error; clamp or extrapolate evaluate it)");
        }
    }
}

}  // namespace steadyturn::io
