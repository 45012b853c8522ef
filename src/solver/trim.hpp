#pragma once
// Trim: the roll φ and steer δ of a steady turn given by two of speed V,
// radius R and roll φ, always a turn of the principal arc (MODEL.md §6
// "Which root"), so that `point` at the trim's (φ, δ) gives it back:
//
//   speed + radius:  the smallest |φ| whose first crossing of V* along its
//                    arc (a roll × speed map's point) has radius R*: a scan
//                    in φ, the bracket closed by Newton on (φ, δ) and
//                    proven on the arc of the φ found (else regula falsi on
//                    (R − R*)/R*)
//   speed + roll:    the first crossing of V* on the arc of φ*
//   radius + roll:   δ ↦ (R − R*)/R* by the damped Newton of
//                    solver/newton.hpp over solve_point calls (φ = φ*
//                    fixed), its Jacobian the implicit derivative of each
//                    point (solver/turn_sensitivity.hpp)
//
// Converged means the relative errors are below 1e-10 (speed: 1e-12, the
// speed point's own tolerance).
// A target the vehicle cannot reach (beyond the tyres' grip, or a roll too
// small for the speed) is a result, not an error: status no_trim with the
// reason of the point that failed, or not_converged.

#include <numbers>
#include <optional>
#include <string>

#include "solver/newton.hpp"
#include "solver/point_result.hpp"
#include "solver/point_solver.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

// Exactly two of the three are given. Speed and radius are magnitudes; the
// sense of the turn is the sign of the roll when given, else `left`.
struct TrimTarget {
    std::optional<double> speed_mps;
    std::optional<double> radius_m;
    std::optional<double> roll_rad;
    bool left = false;  // speed + radius only: a left-hand turn (φ, δ < 0)
};

enum class TrimStatus { trimmed, no_trim, not_converged };

std::string_view to_string(TrimStatus s);

struct TrimOptions {
    PointOptions point;
    // Outer Newton on the relative errors of V and R: 1e-10 is the trim
    // tolerance; one polish step takes it to the point solver's round-off.
    // Each trial step costs a point solve, so a step is halved at most 12
    // times (to 1/4096): a target that needs more is out of reach.
    NewtonOptions newton{.residual_tolerance = 1e-10, .max_iterations = 30, .polish_steps = 1, .max_backtracks = 12};
    // When the first guess has no steady turn (e.g. a thick-tyre roll beyond
    // the guess), it is pulled towards upright by this factor at most this
    // many times, looking for a solved start.
    double guess_shrink = 0.8;
    int guess_attempts = 6;
    // Speed + radius: the scan in roll starts at this fraction of the
    // point-mass roll atan(V²/(g R)) (where R ≈ 2 R*) and climbs by this
    // step, below which R(φ) changes sign at most once on every bike tried,
    // up to this roll.
    double roll_scan_start = 0.5;
    double roll_scan_step_rad = 2.0 * std::numbers::pi / 180.0;
    double max_roll_rad = 89.0 * std::numbers::pi / 180.0;
    // Speed + radius: turns past an arc's speed maximum (further crossings
    // of V*) are looked for down to this steer (in the roll's sense).
    double lowest_steer_rad = -10.0 * std::numbers::pi / 180.0;
};

struct TrimResult {
    TrimStatus status = TrimStatus::not_converged;
    // Why there is no trim: for no_trim the reason of the point met that has
    // no steady turn (MODEL.md §6, e.g. "tyre_saturated_rear"; that of the
    // first guess when it failed, else the last), for not_converged the
    // outer Newton's stop ("max_iterations"). Empty when trimmed.
    std::string reason;
    TrimTarget target;
    PointResult point;  // at the trimmed (φ, δ); for no_trim the failed point of `reason`
    double speed_error_rel = kNaN;   // (V − V*)/V* of `point`, when V* is a target
    double radius_error_rel = kNaN;  // (R − R*)/R*
    int iterations = 0;              // outer Newton (or regula falsi) iterations
    int point_solves = 0;            // solves of a point: the arcs' speed points and the Newton's iterates
};

// Throws std::invalid_argument unless exactly two of the target's values are
// given, speed and radius > 0 and roll ≠ 0 and finite.
TrimResult trim(const vehicle::Vehicle& v, const TrimTarget& target, const TrimOptions& options = {});

}  // namespace steadyturn::solver
