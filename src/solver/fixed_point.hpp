#pragma once
// The seed's own solution scheme (seed 001 "Equation solving"), next to
// Newton's method (solver/quasi_newton.hpp) as `--method fixed-point`:
//
//   1. at fixed slips λ_r, λ_f, κ_r, κ_f the balance equations of MODEL.md §6
//      (1)–(3) are linear in y = (Ω², N_r, N_f, F_r, F_f, S_r, S_f): solve
//      them for y (one 7 × 7 linear solve);
//   2. invert each tyre law for its slips at the new N, F, S, one variable at
//      a time (1-D Newton): λ from F = F_tyre(λ, γ, N, κ), then κ from
//      S = S_tyre(λ, γ, N, κ) (MODEL.md §6 (4)); rigid tyres keep λ = κ = 0;
//   3. repeat until the scaled residual norm of MODEL.md §6 is below the same
//      tolerance as Newton's (1e-10).
//
// Started from the rigid-tyre solve (slips zero, MODEL.md §6) this is the
// seed's alternation. The only non-linearity left in step 1 is the tyre's
// M_z(N) (the seed's model has no M_z); the step linearises it about the
// current N, which leaves the fixed point unchanged and needs no separate
// "lagged" residual: the 7 × 7 system is the balance rows and y columns of
// the residual's own Jacobian (equilibrium/residual.hpp).
//
// It converges linearly, each pass shrinking the residual by ~1e-2 on the
// default bike (the balance depends only weakly on the slips): 6–9 passes
// from the rigid start, about 2 from a map's predictor. A pass costs a
// linearisation and four 1-D inversions, several Newton residuals' worth.

#include <limits>

#include "equilibrium/residual.hpp"
#include "equilibrium/unknowns.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct FixedPointOptions {
    // MODEL.md §6: solved means ‖r‖₂ < 1e-10 for the scaled residual.
    double residual_tolerance = 1e-10;
    // Passes of steps 1–2: 6–9 are typical from the rigid start. Ten decades
    // in 60 passes is a contraction of 0.68 a pass; slower is a stall (near
    // a fold or saturation), and each pass is a linearisation.
    int max_iterations = 60;
    // Each 1-D inversion stops when |F − F_tyre| (or |S − S_tyre|) is below
    // this fraction of the outer tolerance times m g, so the inversions never
    // decide when the outer test passes.
    double inversion_tolerance_fraction = 1e-3;
    int max_inversion_steps = 50;
};

enum class FixedPointStatus {
    converged,
    max_iterations,
    singular_balance,  // the 7 × 7 balance system has no unique solution
    inversion_failed,  // a tyre law cannot give the force (saturated or no root)
    non_finite,
};

struct FixedPointSummary {
    FixedPointStatus status = FixedPointStatus::non_finite;
    int iterations = 0;            // passes of steps 1–2
    int residual_evaluations = 0;  // residual-and-Jacobian evaluations
    double residual_norm = std::numeric_limits<double>::quiet_NaN();
};

// Iterates from x (the rigid solve, or a neighbour's solution); on return x
// is the last iterate.
FixedPointSummary fixed_point_solve(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                                    equilibrium::State& x, const FixedPointOptions& options);

}  // namespace steadyturn::solver
