#include "io/point_columns.hpp"

#include <array>
#include <cmath>

#include "io/number_text.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

using solver::PointResult;

constexpr auto T = ColumnKind::text;
constexpr auto G = ColumnKind::geometric;
constexpr auto S = ColumnKind::solved;
constexpr auto C = ColumnKind::counter;

double nan_value(const PointResult&) { return solver::kNaN; }

const std::array kPointColumns{
    Column{"status", "solved | no_steady_turn | not_converged", T, nan_value},
    Column{"reason", "why there is no steady turn (MODEL.md §6)", T, nan_value},
    Column{"roll_deg", "roll angle φ, positive leaning right", G, [](const PointResult& p) { return rad_to_deg(p.roll_rad); }},
    Column{"steer_deg", "steer angle δ about the steering axis", G, [](const PointResult& p) { return rad_to_deg(p.steer_rad); }},
    Column{"speed_mps", "speed of the rear contact point", S, [](const PointResult& p) { return p.speed_mps; }},
    Column{"speed_kmh", "speed of the rear contact point", S, [](const PointResult& p) { return p.speed_mps * kKmhPerMps; }},
    Column{"radius_m", "turn radius at the rear contact point", S, [](const PointResult& p) { return p.radius_m; }},
    Column{"yaw_rate_radps", "yaw rate Ω, positive turning right", S, [](const PointResult& p) { return p.yaw_rate_radps; }},
    Column{"lat_acc_g", "lateral acceleration of the total mass centre, in g, positive to the right", S, [](const PointResult& p) { return p.lateral_acceleration_g; }},
    Column{"mass_centre_speed_mps", "speed of the total mass centre", S, [](const PointResult& p) { return p.mass_centre_speed_mps; }},
    Column{"mass_centre_radius_m", "turn radius of the total mass centre", S, [](const PointResult& p) { return p.mass_centre_radius_m; }},
    Column{"pitch_deg", "pitch μ of the rear frame, nose-up positive", G, [](const PointResult& p) { return rad_to_deg(p.pitch_rad); }},
    Column{"kinematic_steer_deg", "kinematic steer Δ on the road plane", G, [](const PointResult& p) { return rad_to_deg(p.kinematic_steer_rad); }},
    Column{"mass_centre_roll_deg", "roll of the total mass centre from the contact line, MODEL.md §11", G, [](const PointResult& p) { return rad_to_deg(p.mass_centre_roll_rad); }},
    Column{"rider_lean_in_deg", "rider's lean towards the inside used, MODEL.md §11", G, [](const PointResult& p) { return rad_to_deg(p.rider_lean_in_rad); }},
    Column{"rider_offset_in_m", "rider's offset towards the inside used", G, [](const PointResult& p) { return p.rider_offset_in_m; }},
    Column{"rider_inside", "inside of the turn for the pose: 1 right, -1 left, 0 none", G, [](const PointResult& p) { return p.rider_inside; }},
    Column{"camber_rear_deg", "rear camber γ_r (= roll)", G, [](const PointResult& p) { return rad_to_deg(p.rear.camber_rad); }},
    Column{"camber_front_deg", "front camber γ_f", G, [](const PointResult& p) { return rad_to_deg(p.front.camber_rad); }},
    Column{"slip_rear_deg", "rear slip angle λ_r", S, [](const PointResult& p) { return rad_to_deg(p.rear.slip_rad); }},
    Column{"slip_front_deg", "front slip angle λ_f", S, [](const PointResult& p) { return rad_to_deg(p.front.slip_rad); }},
    Column{"slip_diff_deg", "λ_r − λ_f: in a right turn < 0 understeer, > 0 oversteer", S, [](const PointResult& p) { return rad_to_deg(p.slip_difference_rad); }},
    Column{"load_rear_N", "rear tyre load N_r", S, [](const PointResult& p) { return p.rear.load_N; }},
    Column{"load_front_N", "front tyre load N_f", S, [](const PointResult& p) { return p.front.load_N; }},
    Column{"lat_force_rear_N", "rear lateral force F_r", S, [](const PointResult& p) { return p.rear.lateral_force_N; }},
    Column{"lat_force_front_N", "front lateral force F_f", S, [](const PointResult& p) { return p.front.lateral_force_N; }},
    Column{"long_force_rear_N", "rear longitudinal force S_r, driving positive", S, [](const PointResult& p) { return p.rear.longitudinal_force_N; }},
    Column{"long_force_front_N", "front longitudinal force S_f", S, [](const PointResult& p) { return p.front.longitudinal_force_N; }},
    Column{"kappa_rear", "rear longitudinal slip κ_r", S, [](const PointResult& p) { return p.rear.kappa; }},
    Column{"kappa_front", "front longitudinal slip κ_f", S, [](const PointResult& p) { return p.front.kappa; }},
    Column{"Mz_rear_Nm", "rear tyre moment about the road normal (+z down)", S, [](const PointResult& p) { return p.rear.aligning_moment_Nm; }},
    Column{"Mz_front_Nm", "front tyre moment about the road normal", S, [](const PointResult& p) { return p.front.aligning_moment_Nm; }},
    Column{"F_over_N_rear", "rear lateral force over load", S, [](const PointResult& p) { return p.rear.lateral_force_over_load; }},
    Column{"F_over_N_front", "front lateral force over load", S, [](const PointResult& p) { return p.front.lateral_force_over_load; }},
    Column{"spin_rear_radps", "rear wheel spin about its axis (negative rolling forwards)", S, [](const PointResult& p) { return p.rear.spin_rate_radps; }},
    Column{"spin_front_radps", "front wheel spin about its axis", S, [](const PointResult& p) { return p.front.spin_rate_radps; }},
    Column{"steer_torque_Nm", "rider's torque on the handlebar about the steering axis", S, [](const PointResult& p) { return p.steer_torque_Nm; }},
    Column{"drive_torque_Nm", "drive torque on the rear wheel, propulsive positive", S, [](const PointResult& p) { return p.drive_torque_Nm; }},
    Column{"drive_power_W", "drive power, positive when the engine delivers", S, [](const PointResult& p) { return p.drive_power_W; }},
    Column{"turn_centre_x_m", "turn centre C, x", S, [](const PointResult& p) { return p.turn_centre_x_m; }},
    Column{"turn_centre_y_m", "turn centre C, y (right positive)", S, [](const PointResult& p) { return p.turn_centre_y_m; }},
    Column{"residual_norm", "scaled residual 2-norm (MODEL.md §6)", S, [](const PointResult& p) { return p.residual_norm; }},
    Column{"check_force_rel", "force balance / (m g), MODEL.md §9", S, [](const PointResult& p) { return p.check_force_rel; }},
    Column{"check_moment_rel", "moment balance about the mass centre / (m g p), MODEL.md §9", S, [](const PointResult& p) { return p.check_moment_rel; }},
    Column{"check_power_rel", "power balance / Σ|terms|, MODEL.md §9", S, [](const PointResult& p) { return p.check_power_rel; }},
    Column{"check_steer_torque_Nm", "τ front assembly − τ rear assembly, MODEL.md §9", S, [](const PointResult& p) { return p.check_steer_torque_Nm; }},
    Column{"check_relative_equilibrium", "dynamic equations at the turn's relative equilibrium, ‖ẋ‖ dimensionless, MODEL.md §12", S, [](const PointResult& p) { return p.check_relative_equilibrium; }},
    Column{"iterations", "solver iterations: Newton steps, or fixed-point passes", C, [](const PointResult& p) { return double(p.iterations); }},
    Column{"residual_evaluations", "residual evaluations, with or without Jacobian", C, [](const PointResult& p) { return double(p.residual_evaluations); }},
};

}  // namespace

std::span<const Column> point_columns() { return kPointColumns; }

void append_cell(std::string& out, const Column& column, const solver::PointResult& p, int digits) {
    switch (column.kind) {
        case ColumnKind::text:
            out += column.name == "status" ? solver::to_string(p.status) : solver::to_string(p.reason);
            return;
        case ColumnKind::solved:
            if (p.status != solver::PointStatus::solved) return;
            break;
        case ColumnKind::geometric:
        case ColumnKind::counter:
            break;
    }
    const double x = column.value(p);
    if (std::isfinite(x)) append_significant(out, x, digits);
}

std::string cell(const Column& column, const solver::PointResult& p, int digits) {
    std::string out;
    append_cell(out, column, p, digits);
    return out;
}

}  // namespace steadyturn::io
