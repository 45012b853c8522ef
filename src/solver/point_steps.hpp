#pragma once
// The steps every solve of one (φ, δ) is made of, shared by the point solver
// and the principal arc (solver/principal_arc.hpp): Newton on the residual of
// MODEL.md §6, the rigid-tyre first guess, the admissibility of a root
// (MODEL.md §6 status) and the tyre-reach bound.

#include <cstring>
#include <optional>

#include "equilibrium/dynamics.hpp"
#include "equilibrium/residual.hpp"
#include "solver/point_result.hpp"
#include "solver/quasi_newton.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

bool all_rigid(const vehicle::Vehicle& v);

// The last residual evaluated without the Jacobian, the dynamics it was
// assembled from and the state it was evaluated at, so a caller can reuse
// them at the returned x when that is the same x bit for bit.
struct LastEvaluation {
    bool valid = false;
    equilibrium::State x;
    equilibrium::State residual;
    equilibrium::Dynamics<double> dynamics;
    bool matches(const equilibrium::State& at) const {
        return valid && std::memcmp(x.data(), at.data(), sizeof(double) * equilibrium::kSize) == 0;
    }
};

// The residual at x in c with `laws`, recorded in `last` with the dynamics
// it was assembled from; returns last.residual.
const equilibrium::State& evaluate_recorded(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                                            const equilibrium::State& x, equilibrium::TyreLaws laws,
                                            LastEvaluation& last);

// Newton on the residual of MODEL.md §6, computing the Jacobian (about seven
// residuals' worth) only where a step needs it (solver/quasi_newton.hpp);
// `inverse` in and out as quasi_newton_solve's `inverse_jacobian`.
// `start` (optional): the residual at the start x already evaluated in c
// with the vehicle's laws (a speed Newton's root, solver/arc_point.cpp):
// the first evaluation takes it instead of evaluating again (the same
// numbers: the residual is deterministic).
NewtonSummary run_newton(const vehicle::Vehicle& v, const vehicle::Configuration& c, equilibrium::State& x,
                         equilibrium::TyreLaws laws, const QuasiNewtonOptions& options,
                         equilibrium::Jacobian& inverse, LastEvaluation* last = nullptr,
                         const LastEvaluation* start = nullptr);

// The rigid-tyre solve of MODEL.md §6: with λ = κ = 0 the system is linear in
// the rest, so Newton from zero lands on it in one step. Empty without a turn
// centre (rigid tyres at δ = 0).
std::optional<equilibrium::State> rigid_solve(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                                              const QuasiNewtonOptions& options, int& evaluations);

// MODEL.md §6 no-steady-turn conditions at a root x whose dynamics are d, in
// the order of docs/model-choices.md; `none` when x is an admissible turn.
NoTurnReason classify(const vehicle::Vehicle& v, const vehicle::Configuration& c, const equilibrium::State& x,
                      const equilibrium::Dynamics<double>& d);

// MODEL.md §6 "the required force is beyond the tyre's reach", a bound that
// needs no root: the tyre whose lateral force in the rigid-tyre solve
// `rigid` exceeds the largest |F_y| it can give at that load and the
// configuration's camber (pure slip, the most any combined slip gives), or
// `none`.
NoTurnReason reach_bound(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                         const equilibrium::State& rigid);

// Grip margin of one wheel (kRear or kFront of equilibrium/dynamics.hpp) at
// a given slip angle: the equilibrium (MODEL.md §6) solved with that wheel's
// lateral tyre law replaced by λ = slip_rad, from `x` (in, and out: the
// solution, for a sweep's next slip); the margin is the tyre's F_y at that
// slip, load and κ minus the F the equilibrium needs, in the sense of the
// need. Empty when that equilibrium is not found or lifts the wheel.
std::optional<double> grip_margin_N(const vehicle::Vehicle& v, const vehicle::Configuration& c, int wheel,
                                    double slip_rad, equilibrium::State& x, const QuasiNewtonOptions& options,
                                    int& evaluations);

// MODEL.md §6 "the force needed exceeds its peak", a bound with every other
// equation satisfied: the wheel whose grip margin is negative at every slip
// of a sweep over [0°, 30°] by 0.5° in the sense needed (it may stop early
// where that equilibrium is not found, but at least 5° past its best
// sample) and at the maximum that a golden-section search finds near the
// best sample (the margin is smooth with one peak, near the tyre's); `none`
// when no wheel is shown short of grip. Started from the rigid-tyre solve
// `rigid`.
NoTurnReason saturation_bound(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                              const equilibrium::State& rigid, const QuasiNewtonOptions& options, int& evaluations);

}  // namespace steadyturn::solver
