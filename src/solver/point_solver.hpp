#pragma once
// One steady turn: for a roll φ and steer δ, the equilibrium of MODEL.md §6
// on its principal arc (MODEL.md §6 "Which root", solver/principal_arc.hpp):
// the arc is traced from its low-speed end to its first crossing of δ, and
// the turn there solved exactly by Newton's method with the exact Jacobian
// (or the seed's fixed-point scheme) from the arc's interpolant, classified
// with the status of MODEL.md §6, and checked by MODEL.md §9.

#include "equilibrium/residual.hpp"
#include "solver/fixed_point.hpp"
#include "solver/principal_arc.hpp"
#include "solver/quasi_newton.hpp"
#include "solver/point_result.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct LastEvaluation;  // solver/point_steps.hpp

// How the equilibrium is solved from its start: Newton's method with the
// exact Jacobian (default), or the seed's fixed-point alternation
// (solver/fixed_point.hpp). Both stop at the same scaled residual norm.
enum class SolveMethod { newton, fixed_point };

struct PointOptions {
    SolveMethod method = SolveMethod::newton;
    QuasiNewtonOptions newton;  // also solves the rigid-tyre first guess, for both methods
    FixedPointOptions fixed_point;
    // How the principal arc is traced (the arc always uses Newton; `method`
    // solves the requested point from the arc's interpolant).
    ArcOptions arc;
    // Whether a solved point gets check_relative_equilibrium (MODEL.md §12);
    // off only for the trial solves of a search whose accepted point then
    // gets it (solver/arc_point.cpp: a speed point's regula falsi).
    bool relative_equilibrium_check = true;
    // Speed points (roll × speed maps, trim): first by Newton on (x, δ) with
    // the speed equation (solver/speed_newton.hpp), the regula falsi of
    // solves at fixed δ only where that root is not kept; false: the regula
    // falsi alone (the reference route the tests compare it with).
    bool speed_newton = true;
};

// Without `warm_start`: the principal arc's first crossing of `steer_rad`
// (MODEL.md §6), the same root every command reports. For rigid tyres on
// both wheels, or φ = 0, the rigid-tyre start is exact or the only one and
// the point is solved from it directly.
//
// `warm_start` (optional): the unknowns of a nearby root on the arc (a
// continuation's own start); Newton then finds the root nearest to it, with
// no arc. `inverse_jacobian` (optional, in and out; Newton only): in, with a
// warm start, the inverse of the residual's Jacobian near it as a previous
// call left it, or NaN for none; Newton then begins with chord steps on it
// (solver/quasi_newton.hpp) and linearises only when they stop contracting.
// Out, the inverse of the Jacobian the solve ended with, or NaN unless the
// point is solved, so a failed point passes nothing on. The root is the same
// either way.
PointResult solve_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                        const PointOptions& options = {}, const equilibrium::State* warm_start = nullptr,
                        equilibrium::Jacobian* inverse_jacobian = nullptr);

// solve_point from `warm_start` at a configuration of (φ, δ) = (c.roll_rad,
// c.steer_rad) already formed: the one a speed Newton's root was evaluated
// at (solver/arc_point.cpp), whose pitch root may differ from configure()'s
// own in the last bits (it starts from another guess), so the root agrees
// with solve_point's to round-off, not bit for bit. `evaluated` (optional):
// the residual that root was accepted with, in c at warm_start, which
// Newton's first evaluation then takes (solver/point_steps.hpp run_newton),
// so nothing is evaluated twice.
PointResult solve_point_in(const vehicle::Vehicle& v, const vehicle::Configuration& c, const PointOptions& options,
                           const equilibrium::State& warm_start, equilibrium::Jacobian* inverse_jacobian,
                           const LastEvaluation* evaluated = nullptr);

// Whether solve_point answers (φ, δ) from the principal arc: φ ≠ 0 and at
// least one tyre slips.
bool on_principal_arc(const vehicle::Vehicle& v, double roll_rad, double steer_rad);

// A converged root x at (φ, δ) described as a point, whatever its MODEL.md §6
// classification (`point --all`, solver/root_listing.hpp): status solved if
// it is admissible, else no_steady_turn with its reason, and in either case
// every number MODEL.md §8 defines for it (speeds and spins need Ω² > 0),
// since for an inadmissible root they are the evidence. The
// relative-equilibrium check only for an admissible one.
PointResult root_point(const vehicle::Vehicle& v, const vehicle::Configuration& c, double roll_rad,
                       double steer_rad, const equilibrium::State& x);

// A point without a turn: its inputs, status and reason and, where the
// configuration exists, its geometry (MODEL.md §6: μ, Δ and cambers).
PointResult unsolved_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad, PointStatus status,
                           NoTurnReason reason);

}  // namespace steadyturn::solver
