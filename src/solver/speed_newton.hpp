#pragma once
// The turn of a given rear-contact speed V* at roll φ near a start on the
// principal arc (roll × speed maps, trim's speed points): Newton on the
// arc's augmented system (solver/principal_arc.hpp) with the speed in the
// place of the arclength condition,
//   F(x, δ) = [ r(x; δ) ; V(x, δ)/V* − 1 ] = 0
// (r the scaled residual of MODEL.md §6, V = |Ω| R of §4), with Jacobian
//   [ ∂r/∂x   ∂r/∂δ ]
//   [ ∂V/∂x   ∂V/∂δ ] / V* in the last row:
// ∂r/∂x and ∂V/∂x exact (V depends on x through Ω², λ_r and λ_f only), the
// δ column by a forward difference through the pitch root, as the arc's
// tangent. One solve of 12 unknowns instead of a search of solves at fixed
// δ; quasi_newton_solve's chord steps and stopping test (‖F‖ < 1e-10, then
// polish to 1e-13, so |V/V* − 1| < 1e-13). Whether its root is the arc's
// first crossing of V* is for the caller to check (solver/arc_point.cpp).

#include <optional>

#include "solver/point_steps.hpp"
#include "solver/principal_arc.hpp"
#include "solver/quasi_newton.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct SpeedNewtonResult {
    bool converged = false;
    ArcVector z = ArcVector::Constant(kNaN);  // (x, δ)
    int residual_evaluations = 0;            // a linearisation counts two (it holds the δ difference)
    // The configuration at the root's δ its last residual was evaluated
    // with (when converged): the solve at that δ starts there
    // (solve_point_in), with no second pitch root.
    std::optional<vehicle::Configuration> configuration;
    // The residual of r (the first kSize rows of F) at the root in that
    // configuration, when that was the last evaluation (for solve_point_in).
    LastEvaluation evaluation;
};

// `start` (x, δ) near the turn; `pitch_guess_rad` the pitch near it (warm
// pitch roots); `inverse` in and out as quasi_newton_solve's: the inverse of
// the augmented Jacobian near the start, or NaN to linearise there.
SpeedNewtonResult solve_speed_newton(const vehicle::Vehicle& v, const vehicle::RollGeometry& roll, double speed_mps,
                                     const ArcVector& start, double pitch_guess_rad, const ArcOptions& options,
                                     ArcMatrix& inverse);

}  // namespace steadyturn::solver
