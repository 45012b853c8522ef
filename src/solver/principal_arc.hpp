#pragma once
// The principal arc of MODEL.md §6 "Which root": at a fixed roll φ the steady
// turns (x, δ) form a curve; the principal arc is that curve traced by
// arclength from its small-slip, low-speed end towards higher speed, up to
// its first inadmissible root (MODEL.md §6 status) or its first turning point
// in δ. Along it δ is monotone: it falls (in the roll's sense) as the speed
// rises.
//
// Tracing: a seed on the small-slip branch (Newton from the rigid-tyre guess
// at the first of a few moderate steers whose root is admissible), then
// pseudo-arclength continuation (Keller) in y = (x / scale, δ), both ways
// from the seed and only as far as asked:
//   predictor  y⁺ = y_k + h t_k            (t_k the unit tangent at node k)
//   corrector  r(x, δ) = 0,  t_k·(y − y⁺) = 0   (chord Newton on
//              A_k = [∂r/∂x·S, ∂r/∂δ; t_kᵀ], S the scales), started
//              from the cubic Hermite through nodes k − 1 and k
//              extrapolated to y⁺'s hyperplane (O(h⁴) from the node instead
//              of O(h²): 1e-6–1e-5 of residual instead of 1e-4–1e-3)
//   tangent    A t = e₁₂ at the new node, normalised (t·t_k > 0 by
//              construction, so the sense is kept through folds)
// with ∂r/∂x exact (AutoDiff) and ∂r/∂δ by a forward difference (δ enters
// through the configuration's pitch root). A corrector that does not
// contract, or lands farther than h from its predictor, halves the step:
// the arc cannot jump to another branch (the large-slip "drift" roots lie
// 0.3 rad of rear slip away). Between nodes the arc is the cubic Hermite
// interpolant of y (O(h⁴)), the start of the exact solve at a requested δ.
//
// A node that is not admissible, or whose tangent turned in δ, ends the arc
// on that side; the reason is kept (docs/model-choices.md). When no seed is
// admissible the arc is empty, and both its ends carry the evidence of
// MODEL.md §6's bound at the first seed steer (solver/point_steps.hpp:
// saturation_bound, then reach_bound), or not_converged without one.

#include <array>
#include <cstddef>
#include <numbers>
#include <optional>
#include <vector>

#include "equilibrium/residual.hpp"
#include "solver/point_result.hpp"
#include "solver/quasi_newton.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

inline constexpr int kArcSize = equilibrium::kSize + 1;
using ArcVector = Eigen::Matrix<double, kArcSize, 1>;
using ArcMatrix = Eigen::Matrix<double, kArcSize, kArcSize>;

struct ArcOptions {
    // Stopping test of the seed and of the corrector: MODEL.md §6's 1e-10.
    QuasiNewtonOptions newton;
    // Seeds, in the roll's sense, tried in order: moderate steers, where the
    // rigid-tyre guess is a slow turn at small slip and Newton from it lands
    // on the small-slip branch (at 0.02° it lands on a lifted-wheel root at
    // 390 km/h; at 10° and high roll the front tyre is saturated).
    static constexpr double kDegree = std::numbers::pi / 180.0;
    std::array<double, 8> seed_steer_rad{2.0 * kDegree, 3.0 * kDegree, 1.5 * kDegree, 4.0 * kDegree,
                                         1.0 * kDegree, 6.0 * kDegree, 0.5 * kDegree, 8.0 * kDegree};
    // Steps in the scaled coordinates (unit: 1 rad of δ or slip, m g of force,
    // g/p of Ω²). The arc from 8° to −3° of steer is about 1 long; 0.05 keeps
    // the Hermite interpolant within ~1e-6 of it, so the exact solve at a
    // requested δ needs two or three residuals.
    double first_step = 0.01;
    double max_step = 0.05;
    double min_step = 1e-7;
    // The walking-pace end (the speed's minimum along the family) and a
    // turning point in δ are approached by halving the step after a node
    // that passed them, until the step is this short: the end is then known
    // to 1e-5 of arclength (~6e-4° of steer) instead of to the step in use
    // (up to 0.05), so that every turn before the minimum is on the arc and
    // none after it, and a fold's reason (the tyre nearer its peak) is read
    // at the fold: at −49° on the default bike the two tyres' slope ratios
    // cross 1e-3 of arclength past it (docs/model-choices.md).
    double end_resolution = 1e-5;
    // How the corrector iterates and the step grows, on each side of the
    // seed. The step grows by `step_growth` after a corrector that converged
    // in at most `growth_iterations` chord steps without re-linearising;
    // a chord step that shrinks ‖r‖ less than `contraction` times makes the
    // corrector re-linearise (below); `broyden`: each chord step updates the
    // chord matrix's inverse by Broyden's formula.
    //  - Towards higher speed (the arc order): Broyden, 0.5, 5, from the
    //    Hermite start. The steps grow to where the Hermite interpolant's
    //    error at mid-segment is 1e-5–1.3e-4 of the scaled unknowns on the
    //    default bike at 5–57°, 8 times below predictor_trust, in 17–23
    //    nodes from the seed to 250 km/h. (With the tangent's start and
    //    0.3, 4: 5e-6–5e-5 in 25–32 nodes, and 6 % more instructions on the
    //    200 × 200 roll × speed map; plain chord steps, 0.1 and 3: 1e-6–1e-4,
    //    with one and a half times the residual evaluations.) On this side
    //    the step also grows after a corrector that did not re-linearise and
    //    landed within `growth_predictor_error` × h of its predictor: above
    //    100 km/h at low roll a corrector from the tangent's start took five
    //    chord steps from a predictor only 2e-6 off (h = 0.011), and the
    //    steps stayed there without the rule.
    //  - Towards lower speed: plain chord steps, 0.1, from the Hermite start
    //    (from the tangent's, and growth after 3 iterations, for the first
    //    node past the seed); the step follows the start's error
    //    (low_side_error_target and _limit above). The iteration rule with
    //    the Hermite start let the steps grow to where the interpolant erred
    //    by 1.2e-3 at 20–30° near walking pace, above predictor_trust. On
    //    this side the arc's walking-pace end and a tyre's saturation can lie
    //    within 0.02° of steer (−50° roll: the speed minimum at 17.87 km/h,
    //    δ = −23.95°, the front tyre saturated at −23.97°); which one the
    //    trace meets first is decided at its nodes, with the walking-pace end
    //    located to end_resolution.
    struct CorrectorControl {
        bool broyden;
        double contraction;
        int growth_iterations;
    };
    CorrectorControl towards_high_speed{true, 0.5, 5};
    CorrectorControl towards_low_speed{false, 0.1, 3};
    double growth_predictor_error = 1e-3;
    // Towards lower speed (below) the step follows the Hermite start's
    // error: the new segment's mid-segment error is estimated from it; a
    // node whose estimate is above the limit is taken again with half the
    // step, and the step grows when the estimate after growing would stay
    // below the target. Measured against exact solves at mid-segment on the
    // default bike at 5–57°, down to walking pace: ≤ 6.9e-6 (the estimate
    // is low by up to 7 times near the walking-pace end, at 20–75° of
    // steer), in 23–74 low-side nodes where the iteration rule below took
    // 33–157 and erred by up to 2.8e-4.
    double low_side_error_target = 1e-7;
    double low_side_error_limit = 1e-6;
    double step_growth = 1.5;
    double step_shrink = 0.5;  // after a failed corrector
    // A corrector converges in this many chord iterations, or it
    // re-linearises (below) or the step is halved.
    int corrector_iterations = 8;
    // When a chord step contracts less, the corrector linearises where it is
    // (∂r/∂x and ∂r/∂δ afresh: a Newton step) up to this many times, which
    // lets the step stay long where the arc bends (near straight running the
    // drive force grows like 1/curvature of the path).
    int corrector_refreshes = 2;
    int max_nodes = 2000;
    // ∂r/∂δ by forward difference: O(ε) truncation, O(1e-16/ε) round-off;
    // only the tangent uses it (the nodes solve r = 0 exactly).
    double steer_difference_rad = 1e-6;
    // The upward trace stops here (in the roll's sense): the steer of a
    // walking-pace turn, far beyond any handling map.
    double max_steer_rad = 80.0 * kDegree;
    // A root found from a start other than the arc's interpolant is the
    // arc's crossing when it lies this close to the interpolant (scaled):
    // the interpolant is within ~1e-6 of the arc, other roots of the same
    // (φ, δ) at least 0.1 away (the drift roots: 0.3 rad of rear slip).
    double predictor_trust = 1e-3;
    // false: the trace goes on through the arc's ends (inadmissible nodes,
    // turning points in δ, the walking-pace end), which are still recorded
    // where first met; only the node limit, the step floor and the steer
    // limit stop it. For listing the other roots of a (φ, δ)
    // (solver/root_listing.hpp), never for the reported turn.
    bool stop_at_ends = true;
    // cover_speed: trace the low-speed side only until a node is slower than
    // the speed asked for (or that side ends), not to its end. With
    // stop_at_ends the speed falls strictly along that side away from the
    // seed (a node as fast as the one before ends it), so the nodes left
    // untraced are all slower and cannot hold the first crossing: the speed
    // point is the same bit for bit, only its residual count changes. For
    // the trim's scan (solver/trim.cpp) and roll × speed maps
    // (solver/map_solver.cpp).
    bool speed_low_side_as_needed = false;
};

struct ArcNode {
    equilibrium::State x = equilibrium::State::Constant(kNaN);
    double steer_rad = kNaN;
    double speed_mps = kNaN;
    double pitch_rad = 0.0;
    ArcVector y;        // scaled (x, δ)
    ArcVector tangent;  // unit, in arc order (towards higher speed)
    // (∂r/∂x)⁻¹ at the node once formed (NaN until then): PrincipalArc::inverse_jacobian.
    equilibrium::Jacobian inverse_jacobian = equilibrium::Jacobian::Constant(kNaN);
    ArcMatrix augmented_inverse;             // A⁻¹ with the node's own tangent, for the corrector
    // ∂V/∂(x, δ) at the node (equilibrium/speed_gradient.hpp), NaN without
    // a turn centre, and the inverse of the speed points' Newton matrix
    // there for V* = 1 m/s (PrincipalArc::speed_inverse).
    ArcVector speed_gradient = ArcVector::Constant(kNaN);
    ArcMatrix unit_speed_inverse = ArcMatrix::Constant(kNaN);
    NoTurnReason reason = NoTurnReason::none;  // not none: the node is inadmissible and ends the arc
};

// One end of the arc: not reached yet, or reached with what ends it: an
// inadmissible node (no_steady_turn and its reason), a turning point in δ
// (`fold`, reason as docs/model-choices.md says), or a trace that could not
// go on (not_converged: the step fell below ArcOptions::min_step, the node
// limit, or the steer limit).
struct ArcEnd {
    bool reached = false;
    PointStatus status = PointStatus::no_steady_turn;
    NoTurnReason reason = NoTurnReason::none;
    bool fold = false;
};

// The inverse of the leading kSize × kSize block J of a matrix B from B⁻¹ =
// [P, q; rᵀ, s]: J⁻¹ = P − q rᵀ / s (block inversion); NaN where s = 0.
equilibrium::Jacobian leading_block_inverse(const ArcMatrix& inverse);

class PrincipalArc {
public:
    PrincipalArc(const vehicle::Vehicle& v, double roll_rad, const ArcOptions& options = {});

    double roll_rad() const { return roll_rad_; }
    // What the arc's configurations share (vehicle/configuration.hpp), and
    // the configuration at δ of this roll with the pitch root nearest the guess.
    const vehicle::RollGeometry& geometry() const { return geometry_; }
    std::optional<vehicle::Configuration> configuration(double steer_rad, double pitch_guess_rad) const;
    // No seed solved: the arc is empty at this roll.
    bool empty() const { return down_.empty(); }

    // Traces (if not done) until the arc has passed `steer_rad` or ended;
    // returns the residual evaluations this took (Jacobians count as one).
    int cover_steer(double steer_rad);
    // Traces the whole low-speed side (with speed_low_side_as_needed: until
    // a node is slower than `speed_mps`), then the high-speed side until a
    // node is faster than `speed_mps` or the arc ends.
    int cover_speed(double speed_mps);
    // Traces both ways until the trace stops (with stop_at_ends false: past
    // the ends, up to the limits of ArcOptions).
    int cover_all();
    // Arc-order index of the seed: nodes before it were traced towards the
    // low-speed end.
    std::size_t seed_index() const { return up_.size(); }

    // The nodes in arc order: index 0 at the low-speed end.
    std::size_t size() const { return up_.size() + down_.size(); }
    const ArcNode& node(std::size_t i) const {
        return i < up_.size() ? up_[up_.size() - 1 - i] : down_[i - up_.size()];
    }
    // (∂r/∂x)⁻¹ at node i, for the exact solves' chord steps: formed when
    // first asked for (a map row asks at one or two of its arc's nodes),
    // from the node's A⁻¹ by block inversion (A's leading block is ∂r/∂x·S)
    // instead of inverting ∂r/∂x: 0.3 k instructions instead of 24 k.
    const equilibrium::Jacobian& inverse_jacobian(std::size_t i);
    // Between nodes i and i + 1 at θ (clamped to [0, 1]): their
    // inverse_jacobian weighted 1 − θ and θ (node i's alone at the last
    // node), for the chord steps of an exact solve there. On the 200 × 200
    // roll × steer map, against the inverse carried along the row from its
    // first solve, it saves 3.4 % of the instructions.
    equilibrium::Jacobian inverse_jacobian_between(std::size_t i, double theta);
    // The inverse of the speed points' Newton matrix at node i
    // (solver/speed_newton.hpp: [∂r/∂x, ∂r/∂δ; ∂V/∂(x, δ) / V*] in the
    // unscaled (x, δ)) for the speed `speed_mps` asked for, from the node's
    // A⁻¹ by Sherman and Morrison (the two matrices differ in their last
    // row and the scaling of the columns): exact at the node without a
    // linearisation or a factorisation. NaN where the node has no speed
    // gradient or the update is singular. Formed for V* = 1 m/s with the
    // node; V* scales the matrix's last row by 1/V*, so its inverse's last
    // column by V*.
    ArcMatrix speed_inverse(std::size_t i, double speed_mps) const;
    // Between nodes i and i + 1 at θ (clamped to [0, 1]): the two nodes'
    // speed_inverse weighted 1 − θ and θ, which errs by O(h²) in the
    // segment's length h where either node's alone errs by O(h). On the
    // 200 × 200 roll × speed map its chord steps take the speed Newton
    // from its start to its root in 2.4 residuals a point, the nearer
    // node's in 3.0 and a matrix carried from the row's last linearisation
    // in 3.3 (with 0.12 linearisations a point).
    ArcMatrix speed_inverse_between(std::size_t i, double theta, double speed_mps) const;
    const ArcEnd& low_speed_end() const { return low_end_; }
    const ArcEnd& high_speed_end() const { return high_end_; }

    // The arc between node i and i + 1 at θ ∈ [0, 1] (cubic Hermite in arclength).
    ArcVector between(std::size_t i, double theta) const;
    // Its δ component alone, bit for bit; `length` is ‖y_{i+1} − y_i‖.
    double steer_between(std::size_t i, double theta, double length) const;
    equilibrium::State unknowns(const ArcVector& y) const;
    // ‖(a − b) / scale‖: the distance of two states in the arc's coordinates.
    double distance(const equilibrium::State& a, const equilibrium::State& b) const {
        return (a - b).cwiseQuotient(scale_).norm();
    }

    // The first crossing of `steer_rad` along the arc as traced: segment and
    // θ; empty when the traced arc does not cross it.
    std::optional<std::pair<std::size_t, double>> first_crossing(double steer_rad) const;

    // Effort of the seed search (residual evaluations).
    int seed_evaluations() const { return seed_evaluations_; }

private:
    bool seed();
    ArcEnd empty_end();
    // One continuation step from the end of the traced arc; `direction` +1
    // along the arc order, −1 against it. False once that end is reached.
    bool step(int direction, int& evaluations);
    bool finish_node(ArcNode& n, const ArcVector& previous_tangent, int& evaluations);
    // A = [∂r/∂x·S, ∂r/∂δ; 0] at (x, δ), the last row left for the caller.
    // `speed_out` (optional): the speed gradient at (x, δ), NaN without a
    // turn centre.
    std::optional<ArcMatrix> augmented(const equilibrium::State& x, double steer_rad, double pitch_rad,
                                       int& evaluations, ArcVector* speed_out = nullptr) const;
    NoTurnReason fold_reason(const ArcNode& n) const;
    ArcMatrix unit_speed_inverse(const ArcNode& n) const;
    double sense_steer(double steer_rad) const { return sense_ * steer_rad; }

    const vehicle::Vehicle& v_;
    double roll_rad_;
    vehicle::RollGeometry geometry_;
    double sense_;  // +1 right-hand turn (φ > 0), −1 left
    ArcOptions options_;
    equilibrium::State scale_;
    ArcVector y_scale_;  // (scale_, 1): z = (x, δ) is y_scale_ ∘ y
    std::vector<ArcNode> up_;    // traced against the arc order from the seed, in tracing order
    std::vector<ArcNode> down_;  // the seed, then along the arc order
    double step_up_, step_down_;
    ArcEnd low_end_, high_end_;
    // stop_at_ends false: the trace itself stopped on that side.
    bool stopped_low_ = false, stopped_high_ = false;
    int seed_evaluations_ = 0;
};

}  // namespace steadyturn::solver
