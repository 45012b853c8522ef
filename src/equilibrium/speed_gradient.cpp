#include "equilibrium/speed_gradient.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "equilibrium/turn_centre.hpp"

namespace steadyturn::equilibrium {
namespace {

// V and its derivatives in (Ω², λ_r, λ_f).
using SpeedDual = Eigen::AutoDiffScalar<Eigen::Vector3d>;

}  // namespace

std::optional<double> rear_speed(const vehicle::Configuration& c, const State& x) {
    const TurnCentre<double> centre = turn_centre(c, x[kSlipRear], x[kSlipFront]);
    if (!centre.exists) return std::nullopt;
    return rear_contact_speed(c, x[kOmegaSquared], centre);
}

std::optional<double> rear_speed(const vehicle::Configuration& c, const State& x, const Dynamics<double>& d) {
    if (!d.has_turn_centre) return std::nullopt;
    TurnCentre<double> centre;
    centre.exists = true;
    centre.centre_m = d.turn_centre_m;
    return rear_contact_speed(c, x[kOmegaSquared], centre);
}

std::optional<SpeedGradient> speed_gradient(const vehicle::Configuration& c, const vehicle::Configuration& shifted,
                                            double steer_difference_rad, const State& x) {
    const SpeedDual omega_squared(x[kOmegaSquared], 3, 0);
    const SpeedDual slip_rear(x[kSlipRear], 3, 1);
    const SpeedDual slip_front(x[kSlipFront], 3, 2);
    const TurnCentre<SpeedDual> centre = turn_centre(c, slip_rear, slip_front);
    const std::optional<double> speed_shifted = rear_speed(shifted, x);
    if (!centre.exists || !speed_shifted) return std::nullopt;
    const SpeedDual speed = rear_contact_speed(c, omega_squared, centre);
    SpeedGradient out;
    out.speed_mps = speed.value();
    out.gradient.setZero();
    out.gradient[kOmegaSquared] = speed.derivatives()[0];
    out.gradient[kSlipRear] = speed.derivatives()[1];
    out.gradient[kSlipFront] = speed.derivatives()[2];
    out.gradient[kSize] = (*speed_shifted - speed.value()) / steer_difference_rad;
    return out;
}

}  // namespace steadyturn::equilibrium
