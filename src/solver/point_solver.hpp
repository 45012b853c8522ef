#pragma once
// One steady turn: for a roll φ and steer δ, the equilibrium of MODEL.md §6
// solved by Newton's method with the exact Jacobian, started from the
// rigid-tyre linear solve (or from a neighbour's solution), classified with
// the status of MODEL.md §6, and checked by MODEL.md §9.

#include "solver/newton.hpp"
#include "solver/point_result.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct PointOptions {
    NewtonOptions newton;
    // MODEL.md §6: at zero steer the rigid guess has no turn centre; borrow
    // the solution at this small steer (same sense as the roll) instead.
    double borrowed_steer_rad = 0.5 * 3.14159265358979323846 / 180.0;
};

// `warm_start` (optional): the unknowns of an already solved neighbour.
PointResult solve_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                        const PointOptions& options = {}, const equilibrium::State* warm_start = nullptr);

}  // namespace steadyturn::solver
