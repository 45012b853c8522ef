#pragma once
// The loads of one state in double (MODEL.md §12 "Loads"): the kinematics,
// then Newton on the 15 equations of motion for the speed rates and the
// loads, and the factorised Jacobian there, which the exact A's
// implicit-function step reuses (dynamics/state_derivative.hpp).

#include "dynamics/equations_of_motion.hpp"
#include "dynamics/state.hpp"
#include "dynamics/unknowns_lu.hpp"

namespace steadyturn::dynamics {

struct LoadGuess;

struct LoadSolve {
    Kinematics<double> kinematics;
    Unknowns<double> z;
    // A singular Jacobian shows as a non-finite step.
    UnknownsLU lu;
    int iterations = 0;
};

// Fills `solve` in place (it is large: the partial velocities); false when
// the configuration has no pitch root or the solve fails. `guess`
// (optional) starts the Newton; `jacobian_at_solution`: factorise the
// Jacobian afresh at the solution (for the implicit step; the chord
// Jacobian of the iteration otherwise).
bool solve_loads(const Model& m, const StateVector& x, const LoadGuess* guess, bool jacobian_at_solution,
                 LoadSolve& solve);

// The same from solve.kinematics, already set (A's routes: the values of
// their own differentiated kinematics, the pose at its polished pitch).
bool solve_loads_from_kinematics(const Model& m, const LoadGuess* guess, bool jacobian_at_solution,
                                 LoadSolve& solve);

}  // namespace steadyturn::dynamics
