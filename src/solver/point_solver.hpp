#pragma once
// One steady turn: for a roll φ and steer δ, the equilibrium of MODEL.md §6
// solved by Newton's method with the exact Jacobian (or the seed's fixed-point
// scheme), started from the rigid-tyre linear solve (or from a neighbour's
// solution), classified with the status of MODEL.md §6, and checked by
// MODEL.md §9.

#include "equilibrium/residual.hpp"
#include "solver/fixed_point.hpp"
#include "solver/quasi_newton.hpp"
#include "solver/point_result.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

// How the equilibrium is solved from its start: Newton's method with the
// exact Jacobian (default), or the seed's fixed-point alternation
// (solver/fixed_point.hpp). Both stop at the same scaled residual norm.
enum class SolveMethod { newton, fixed_point };

struct PointOptions {
    SolveMethod method = SolveMethod::newton;
    QuasiNewtonOptions newton;  // also solves the rigid-tyre first guess, for both methods
    FixedPointOptions fixed_point;
    // MODEL.md §6: at zero steer the rigid guess has no turn centre; borrow
    // the solution at this small steer (same sense as the roll) instead.
    double borrowed_steer_rad = 0.5 * 3.14159265358979323846 / 180.0;
    // A cold start that finds no turn is retried by continuation in steer from
    // the borrowed steer, in steps of at most this size: countersteered turns
    // held by camber force (δ of the other sense than φ) are out of the rigid
    // guess's reach but next to solved ones (docs/model-choices.md).
    bool steer_continuation = true;
    double continuation_step_rad = 0.5 * 3.14159265358979323846 / 180.0;
    int max_continuation_steps = 40;
};

// `warm_start` (optional): the unknowns of an already solved neighbour.
// `inverse_jacobian` (optional, in and out; Newton only): in, with a warm
// start, the inverse of the residual's Jacobian near it as a previous call
// left it, or NaN for none; Newton then begins with chord steps on it
// (solver/quasi_newton.hpp) and linearises only when they stop contracting.
// Out, the inverse of the Jacobian the solve ended with, or NaN unless the
// point is solved, so a failed point passes nothing on. The root is the same
// either way.
PointResult solve_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                        const PointOptions& options = {}, const equilibrium::State* warm_start = nullptr,
                        equilibrium::Jacobian* inverse_jacobian = nullptr);

}  // namespace steadyturn::solver
