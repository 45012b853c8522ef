#include "solver/turn_sensitivity.hpp"

#include <cmath>

#include "equilibrium/dynamics.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::kOmegaSquared;
using equilibrium::kSize;
using equilibrium::State;

// Central-difference steps: O(h²) truncation against O(1e-16/h) round-off.
// The residual's curvature in δ (through the pitch root and the front
// contact) is some tens per radian, so a forward difference of 1e-6 rad was
// 2e-5 off; centrally 1e-5 rad gives ~1e-9 either way. R in the slips: a
// ratio of cross products of unit vectors turned by λ, curved like 1/λ at
// the small slips of gentle turns; 1e-6 rad centrally, ~1e-9 again.
constexpr double kAngleStep_rad = 1e-5;
constexpr double kSlipStep_rad = 1e-6;

// R, the road distance from the turn centre to the rear contact (MODEL.md
// §4); NaN without a turn centre.
double radius_of(const vehicle::Configuration& c, const equilibrium::Dynamics<double>& d) {
    if (!d.has_turn_centre) return std::nan("");
    return (c.rear.contact_m - d.turn_centre_m).head<2>().norm();
}

}  // namespace

std::optional<TurnSensitivity> turn_sensitivity(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                                                double pitch_rad, const State& x) {
    const std::optional<vehicle::Configuration> c = vehicle::configure(v, roll_rad, steer_rad, pitch_rad);
    if (!c || !(x[kOmegaSquared] > 0.0)) return std::nullopt;
    State r;
    equilibrium::Jacobian J;
    equilibrium::linearise(v, *c, x, equilibrium::TyreLaws::vehicle, r, J);
    const Eigen::PartialPivLU<equilibrium::Jacobian> lu(J);
    if (!(std::abs(lu.determinant()) > 0.0)) return std::nullopt;
    const double rate = std::sqrt(x[kOmegaSquared]);
    const double radius = radius_of(*c, equilibrium::evaluate_dynamics(v, *c, x, false));

    TurnSensitivity out;
    out.inverse_jacobian = lu.inverse();
    out.speed_mps = rate * radius;
    out.radius_m = radius;
    // ∂R/∂x: only the slips move the turn centre; ∂V/∂x = |Ω| ∂R/∂x, and
    // ∂V/∂Ω² = R / (2|Ω|).
    Eigen::Matrix<double, 1, kSize> dR_dx = Eigen::Matrix<double, 1, kSize>::Zero();
    for (const equilibrium::WheelUnknowns& u : equilibrium::kWheelUnknowns) {
        State plus = x, minus = x;
        plus[u.slip] += kSlipStep_rad;
        minus[u.slip] -= kSlipStep_rad;
        dR_dx[u.slip] = (radius_of(*c, equilibrium::evaluate_dynamics(v, *c, plus, false)) -
                         radius_of(*c, equilibrium::evaluate_dynamics(v, *c, minus, false))) /
                        (2.0 * kSlipStep_rad);
    }
    Eigen::Matrix<double, 1, kSize> dV_dx = rate * dR_dx;
    dV_dx[kOmegaSquared] = radius / (2.0 * rate);

    // ∂r/∂a and ∂R/∂a at fixed x, through the shifted configurations.
    Eigen::Matrix<double, kSize, 2> dr_da;
    Eigen::Vector2d dR_da;
    for (int k = 0; k < 2; ++k) {
        const Eigen::Vector2d h = kAngleStep_rad * Eigen::Vector2d::Unit(k);
        State r_side[2];
        double R_side[2];
        for (int side = 0; side < 2; ++side) {
            const double sign = side == 0 ? 1.0 : -1.0;
            const std::optional<vehicle::Configuration> ck =
                vehicle::configure(v, roll_rad + sign * h[0], steer_rad + sign * h[1], c->pitch_rad);
            if (!ck) return std::nullopt;
            equilibrium::Dynamics<double> d;
            r_side[side] = equilibrium::residual(v, *ck, x, equilibrium::TyreLaws::vehicle, d);
            R_side[side] = radius_of(*ck, d);
        }
        dr_da.col(k) = (r_side[0] - r_side[1]) / (2.0 * kAngleStep_rad);
        dR_da[k] = (R_side[0] - R_side[1]) / (2.0 * kAngleStep_rad);
    }
    out.d_unknowns = -out.inverse_jacobian * dr_da;
    out.d_speed_radius.row(0) = rate * dR_da.transpose() + dV_dx * out.d_unknowns;
    out.d_speed_radius.row(1) = dR_da.transpose() + dR_dx * out.d_unknowns;
    if (!out.d_speed_radius.allFinite() || !out.inverse_jacobian.allFinite()) return std::nullopt;
    return out;
}

}  // namespace steadyturn::solver
