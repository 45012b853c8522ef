#pragma once
// The roots found at one (φ, δ), for `steadyturn point --all` (MODEL.md §6
// "Which root", docs/model-choices.md): the answer every command reports (the
// principal arc's first crossing of δ, solve_point's result bit for bit) and
// the other roots the search meets, each with why it is not the answer.
//
// The search:
//  1. the principal arc of φ traced on past its ends (turning points in δ,
//     inadmissible nodes, the walking-pace end; ArcOptions::stop_at_ends
//     false), up to the trace's limits; every crossing of δ along it, solved
//     exactly by Newton from the Hermite interpolant there;
//  2. Newton from the rigid-tyre guess (MODEL.md §6), the start the arc
//     replaced;
//  3. Newton from large-slip starts (RootSearchOptions): the answer's loads
//     and forces (or the rigid guess's) with a large rear slip, a spinning
//     rear wheel and a tight turn, where the "drift" roots lie.
// A root with a slip angle outside (−90°, 90°) is an alias of the tyre laws'
// periodicity in λ, not a turn: it is left out.
// Roots closer than RootSearchOptions::same_root (scaled as the arc's
// coordinates) are one; each is kept with the first way that found it. The
// list is the roots found, not a proof that there are no others.

#include <array>
#include <numbers>
#include <string_view>
#include <vector>

#include "solver/point_result.hpp"
#include "solver/point_solver.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

// How a root was found.
enum class RootOrigin {
    principal_arc,     // the answer: the arc's first crossing of δ
    arc_past_end,      // a crossing of δ on the arc traced on past its high-speed end
    arc_before_start,  // a crossing on the arc traced back past its low-speed end
    rigid_guess,       // Newton from the rigid-tyre guess
    large_slip_guess,  // Newton from a large rear slip
};

std::string_view to_string(RootOrigin o);

// Why a root is not the answer.
enum class NotAnswer {
    none,                  // it is the answer
    inadmissible,          // MODEL.md §6: the root's own reason (point.reason)
    later_crossing,        // admissible, on the arc past its end (beyond a turning point or an inadmissible root)
    before_arc_start,      // admissible, on the arc past its walking-pace end
    off_principal_arc,     // admissible, not met along the traced arc
};

std::string_view to_string(NotAnswer n);

struct FoundRoot {
    // The root as a point (solver/point_solver.hpp root_point): status solved
    // when admissible, else no_steady_turn with its MODEL.md §6 reason; the
    // numbers in both cases. For the answer: solve_point's own result.
    PointResult point;
    double omega_squared_per_s2 = kNaN;
    RootOrigin found_by = RootOrigin::principal_arc;
    NotAnswer why_not = NotAnswer::none;
    // The reason as printed: "" for the answer, the §6 reason for an
    // inadmissible root, else to_string(why_not).
    std::string_view why_not_text() const;
};

struct RootSearchOptions {
    PointOptions point;
    // The arc past its ends: at most this many nodes (the arc of a handling
    // map has 20–100; past a turning point the family runs on into large
    // slip and V² < 0).
    int max_arc_nodes = 600;
    // Large-slip starts, every combination: rear slip in the turn's sense,
    // the rear wheel spinning (κ_r), and Ω² of a turn of lateral
    // acceleration g tan|φ| (MODEL.md §10's point-mass relation) on a radius
    // of so many wheelbases. The drift roots of issue 8 (32° of rear slip
    // at 45.75°/2° on 2.5 m; 67° and κ_r = 3.9 at 20°/0.02° on 2.2 m) are
    // reached from all of these; from a start at the answer's own Ω² and κ_r
    // Newton mostly lands on aliases (below).
    std::array<double, 2> large_rear_slip_rad{30.0 * std::numbers::pi / 180.0, 60.0 * std::numbers::pi / 180.0};
    std::array<double, 2> large_rear_kappa{0.3, 0.6};
    std::array<double, 2> large_slip_radius_wheelbases{1.0, 4.0};
    // Two roots closer than this in the arc's scaled coordinates are one
    // (each is polished to ‖r‖ < 1e-13, so one root found twice differs by
    // ~1e-12; distinct roots of issue 8 lie ≥ 0.1 apart).
    double same_root = 1e-6;
};

struct RootListing {
    PointResult answer;            // solve_point(v, φ, δ), bit for bit
    std::vector<FoundRoot> roots;  // the answer first when solved, then in the order found
    int residual_evaluations = 0;  // of the whole search, the answer's included
};

RootListing list_roots(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                       const RootSearchOptions& options = {});

}  // namespace steadyturn::solver
