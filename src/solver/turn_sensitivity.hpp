#pragma once
// How a solved turn's speed V and radius R move with its roll φ and steer δ,
// by implicit differentiation of the equilibrium (MODEL.md §6, r(x; φ, δ) = 0)
// instead of re-solving it at nearby angles: along the family of roots
//
//   dx/da      = −(∂r/∂x)⁻¹ ∂r/∂a,                     a = (φ, δ)
//   d(V, R)/da = ∂(V, R)/∂a + ∂(V, R)/∂x · dx/da,       V = |Ω| R (MODEL.md §4)
//
// with ∂r/∂x exact at x (one differentiated residual, so that an outer
// Newton on V and R converges quadratically), ∂r/∂a by a
// central difference of the residual through the configuration's pitch root,
// and ∂(V, R)/∂x by the closed form in Ω² and central differences in the
// slip angles (R depends on x only through
// them: the turn centre is where the normals to the contact velocities meet).
// dx/da is the predictor of the next warm start, and (∂r/∂x)⁻¹ the inverse
// Jacobian its chord steps start with.

#include <optional>

#include "equilibrium/residual.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct TurnSensitivity {
    double speed_mps;
    double radius_m;
    Eigen::Matrix2d d_speed_radius;  // rows V, R; columns φ, δ (m/s per rad, m per rad)
    Eigen::Matrix<double, equilibrium::kSize, 2> d_unknowns;  // dx/d(φ, δ)
    equilibrium::Jacobian inverse_jacobian;                   // (∂r/∂x)⁻¹ at x
};

// At the root x of (φ, δ) with pitch μ. Empty where Ω² ≤ 0, ∂r/∂x is
// singular, or a shifted configuration or the turn centre does not exist.
std::optional<TurnSensitivity> turn_sensitivity(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                                                double pitch_rad, const equilibrium::State& x);

}  // namespace steadyturn::solver
