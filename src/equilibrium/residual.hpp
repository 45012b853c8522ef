#pragma once
// The scaled residual of the steady-turn equilibrium, MODEL.md §6, and its
// exact Jacobian by forward-mode automatic differentiation.

#include "equilibrium/unknowns.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::equilibrium {

using Jacobian = Eigen::Matrix<double, kSize, kSize>;

// Which tyre laws close the system: the vehicle's own, or λ = κ = 0 for both
// tyres (the rigid-tyre first guess of MODEL.md §6).
enum class TyreLaws { vehicle, rigid };

// Residual scales of MODEL.md §6: forces/(m g), moments/(m g p), front spin
// balance/(m g r_f), tyre laws/(m g); rigid laws λ and κ unscaled.
struct ResidualScales {
    double force_N;
    double moment_Nm;
    double front_spin_Nm;
};
ResidualScales residual_scales(const vehicle::Vehicle& v);

State residual(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws = TyreLaws::vehicle);

template <class T>
struct Dynamics;

// The same residual, leaving in `dynamics` the evaluate_dynamics(v, c, x,
// laws == TyreLaws::rigid) it was assembled from.
State residual(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws, Dynamics<double>& dynamics);

// Residual and Jacobian ∂r/∂x at x in one differentiated evaluation.
void linearise(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws, State& r, Jacobian& J);

}  // namespace steadyturn::equilibrium
