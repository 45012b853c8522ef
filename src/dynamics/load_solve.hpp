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
struct StateRate;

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

// solve.kinematics alone: false when the configuration has no pitch root.
bool solve_kinematics(const Model& m, const StateVector& x, LoadSolve& solve);

// The same from solve.kinematics, already set (A's routes: the values of
// their own differentiated kinematics, the pose at its polished pitch).
bool solve_loads_from_kinematics(const Model& m, const LoadGuess* guess, bool jacobian_at_solution,
                                 LoadSolve& solve);

// The same from solve.kinematics with `chord`, the factorised Jacobian of a
// nearby state, as Newton's matrix throughout (chord steps from `guess`,
// the same stopping test): no Jacobian is formed. Converges to the same
// loads as a fresh Jacobian wherever the chord contracts (ρ(I − C⁻¹J) < 1);
// false when a load step fails to shrink to half the one before it, or is
// not finite (the caller then solves with a fresh Jacobian).
bool solve_loads_on_chord(const Model& m, const LoadGuess& guess, const UnknownsLU& chord, LoadSolve& solve);

// ẋ with what scales its lag rows, from a solve of the loads.
StateRate state_rate_of(const Model& m, const LoadSolve& solve);

}  // namespace steadyturn::dynamics
