#pragma once
// The rear contact speed V = |Ω| R of MODEL.md §4 at (x, δ) and its gradient
// in (x, δ): exact in x (V depends on x through Ω², λ_r and λ_f only), a
// forward difference in δ, which enters through the configuration's pitch
// root. The last row of the speed points' Newton matrix
// (solver/speed_newton.hpp), formed at its linearisations and at the
// principal arc's nodes (solver/principal_arc.hpp).

#include <Eigen/Dense>
#include <optional>

#include "equilibrium/dynamics.hpp"
#include "equilibrium/unknowns.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::equilibrium {

struct SpeedGradient {
    double speed_mps;
    // ∂V/∂x_k (k < kSize) and ∂V/∂δ (index kSize), in m/s per unit of each.
    Eigen::Matrix<double, kSize + 1, 1> gradient;
};

// V at state x and δ = c.steer_rad, empty where there is no turn centre.
std::optional<double> rear_speed(const vehicle::Configuration& c, const State& x);
// The same from `d`, the dynamics at (c, x) (equilibrium/dynamics.hpp),
// which hold that turn centre already: bit for bit the same V.
std::optional<double> rear_speed(const vehicle::Configuration& c, const State& x, const Dynamics<double>& d);

// `shifted`: the configuration at δ + steer_difference_rad, same roll.
std::optional<SpeedGradient> speed_gradient(const vehicle::Configuration& c, const vehicle::Configuration& shifted,
                                            double steer_difference_rad, const State& x);

}  // namespace steadyturn::equilibrium
