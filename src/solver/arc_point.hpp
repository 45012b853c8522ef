#pragma once
// The reported turn of MODEL.md §6 "Which root", read off a traced principal
// arc (solver/principal_arc.hpp) and solved exactly there:
//
//  - at a steer δ: the arc's first crossing of δ; Newton at exactly δ from
//    the arc's Hermite interpolant at the crossing;
//  - at a speed V (roll × speed maps, trim): the first crossing of V along
//    the arc, by regula falsi (Illinois) on the arc's parameter inside the
//    segment that first reaches V, each trial an exact solve at its δ, to
//    |V/V* − 1| < 1e-12.
//
// Where the arc does not cross, the point reports what ends the arc on that
// side (ArcEnd), or, when the arc is empty (no admissible seed), the tyre-
// reach bound of MODEL.md §6 at the rigid-tyre solve. The arc is extended as
// far as the request needs (a reuse for the next request skips only
// tracing that is done); the tracing's effort is added to the point's
// residual_evaluations.

#include "solver/point_result.hpp"
#include "solver/point_solver.hpp"
#include "solver/principal_arc.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

// Newton's chord steps use the arc's ∂r/∂x where δ crosses it
// (PrincipalArc::inverse_jacobian_between). `inverse_jacobian` (optional,
// out): the inverse of the Jacobian the solve ended with, NaN unless the
// point is solved (solve_point's). `predicted` (optional): a closer start than the arc's interpolant (a map
// row's polynomial through its last points); its root is kept only if it
// lies within ArcOptions::predictor_trust of the interpolant (scaled), i.e.
// it is the arc's crossing, else the point is solved from the interpolant.
//
// `configuration` (optional, out): the configuration the point was solved
// in, where the solve had one to hand (empty otherwise), for its
// relative-equilibrium check (MODEL.md §12 shares §3's configuration).
using SolvedConfiguration = std::optional<vehicle::Configuration>;
PointResult solve_steer_on_arc(const vehicle::Vehicle& v, PrincipalArc& arc, double steer_rad,
                               const PointOptions& options, equilibrium::Jacobian* inverse_jacobian = nullptr,
                               const equilibrium::State* predicted = nullptr,
                               SolvedConfiguration* configuration = nullptr);

// A speed point is first solved by Newton on (x, δ) with the speed equation
// (solver/speed_newton.hpp) from `predicted` (optional: (x, δ) of a map
// row's polynomial through its last points) or else from the interpolant
// at the crossing of the node speeds' linear interpolation; its root is kept
// when it is the arc's point at its δ (within ArcOptions::predictor_trust of
// the interpolant at δ's first crossing, in the segment that first reaches
// V*) and solved there, else the regula falsi decides.
PointResult solve_speed_on_arc(const vehicle::Vehicle& v, PrincipalArc& arc, double speed_mps,
                               const PointOptions& options, equilibrium::Jacobian* inverse_jacobian = nullptr,
                               const ArcVector* predicted = nullptr, SolvedConfiguration* configuration = nullptr);

}  // namespace steadyturn::solver
