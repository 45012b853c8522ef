#include "solver/arc_point.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "dynamics/relative_equilibrium.hpp"
#include "solver/point_steps.hpp"
#include "solver/speed_newton.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::Jacobian;
using equilibrium::State;

// A speed point is solved when |V/V* − 1| is below this: the exact solves
// are polished to ‖r‖ < 1e-13, which fixes V to ~1e-13 relative.
constexpr double kSpeedTolerance_rel = 1e-12;
// Regula falsi iterations at most (Illinois: superlinear, ~6 needed).
constexpr int kSpeedIterations = 60;

struct Outcome {
    PointStatus status;
    NoTurnReason reason;
};

Outcome end_outcome(const ArcEnd& end) {
    if (!end.reached) return {PointStatus::not_converged, NoTurnReason::none};
    return {end.status, end.reason};
}

// The exact solve at δ from `start`, in the configuration the arc forms
// with its roll geometry and the pitch guess of the segment's nodes at θ;
// that configuration out (optional) when the point is solved.
PointResult solve_from(const vehicle::Vehicle& v, const PrincipalArc& arc, std::size_t segment, double theta,
                       double steer_rad, const PointOptions& options, const State& start, Jacobian& inverse,
                       SolvedConfiguration* configuration = nullptr) {
    const double t = std::clamp(theta, 0.0, 1.0);
    const double pitch_guess_rad = segment + 1 < arc.size()
                                       ? (1.0 - t) * arc.node(segment).pitch_rad + t * arc.node(segment + 1).pitch_rad
                                       : arc.node(segment).pitch_rad;
    const std::optional<vehicle::Configuration> c = arc.configuration(steer_rad, pitch_guess_rad);
    // No pitch root: solve_point says so.
    if (!c) return solve_point(v, arc.roll_rad(), steer_rad, options, &start, &inverse);
    PointResult p = solve_point_in(v, *c, options, start, &inverse);
    if (configuration != nullptr && p.status == PointStatus::solved) *configuration = c;
    return p;
}

// The exact solve at δ from the arc's interpolant at (segment, θ);
// `inverse` in (NaN: the arc's there) and out.
PointResult solve_at(const vehicle::Vehicle& v, PrincipalArc& arc, std::size_t segment, double theta,
                     double steer_rad, const PointOptions& options, Jacobian& inverse,
                     SolvedConfiguration* configuration = nullptr) {
    const State start = arc.unknowns(arc.between(segment, theta));
    if (!inverse.allFinite()) inverse = arc.inverse_jacobian_between(segment, theta);
    return solve_from(v, arc, segment, theta, steer_rad, options, start, inverse, configuration);
}

// The speed point by Newton on (x, δ) (solver/speed_newton.hpp) inside the
// arc's segment that first reaches V*, from `predicted` or the interpolant
// where the node speeds' linear interpolation crosses V*. Kept only when its
// root is the arc's point at its δ (δ's first crossing lies in this segment
// and the root within predictor_trust of the interpolant there: δ is
// monotone along the arc, so that point is unique) and solving at that δ
// gives an admissible turn of speed V*; empty otherwise. Its chord steps
// use the segment's speed_inverse_between; `inverse` (11 × 11) out, the
// solve at δ's.
std::optional<PointResult> speed_newton_on_segment(const vehicle::Vehicle& v, PrincipalArc& arc,
                                                   std::size_t segment, double speed_mps, const PointOptions& options,
                                                   Jacobian& inverse, const ArcVector* predicted, int& evaluations,
                                                   SolvedConfiguration* configuration) {
    const ArcNode& a = arc.node(segment);
    const ArcNode& b = arc.node(segment + 1);
    const double theta = (speed_mps - a.speed_mps) / (b.speed_mps - a.speed_mps);
    ArcVector start;
    if (predicted != nullptr && predicted->allFinite()) {
        start = *predicted;
    } else {
        start = arc.between(segment, theta);
        start.head<equilibrium::kSize>() = arc.unknowns(start);
    }
    ArcMatrix augmented_inverse = arc.speed_inverse_between(segment, theta, speed_mps);
    const SpeedNewtonResult s =
        solve_speed_newton(v, arc.geometry(), speed_mps, start, a.pitch_rad, options.arc, augmented_inverse);
    evaluations += s.residual_evaluations;
    if (!s.converged) return std::nullopt;
    const double steer = s.z[equilibrium::kSize];
    const State x = s.z.head<equilibrium::kSize>();
    const auto crossing = arc.first_crossing(steer);
    if (!crossing || crossing->first != segment ||
        arc.distance(x, arc.unknowns(arc.between(crossing->first, crossing->second))) >= options.arc.predictor_trust) {
        return std::nullopt;
    }
    // The solve at δ starts at the root with its residual and mostly takes
    // no step; its chord matrix is the speed matrix's leading block.
    Jacobian tried = leading_block_inverse(augmented_inverse);
    if (!tried.allFinite()) tried = arc.inverse_jacobian_between(crossing->first, crossing->second);
    PointResult p = s.configuration ? solve_point_in(v, *s.configuration, options, x, &tried, &s.evaluation)
                                    : solve_point(v, arc.roll_rad(), steer, options, &x, &tried);
    evaluations += p.residual_evaluations;
    p.residual_evaluations = 0;
    if (p.status != PointStatus::solved || !(std::abs(p.speed_mps / speed_mps - 1.0) < kSpeedTolerance_rel)) {
        return std::nullopt;
    }
    inverse = tried;
    if (configuration != nullptr) *configuration = s.configuration;
    return p;
}

}  // namespace

PointResult solve_steer_on_arc(const vehicle::Vehicle& v, PrincipalArc& arc, double steer_rad,
                               const PointOptions& options, Jacobian* inverse_jacobian, const State* predicted,
                               SolvedConfiguration* configuration) {
    if (configuration != nullptr) configuration->reset();
    int evaluations = arc.cover_steer(steer_rad);
    if (inverse_jacobian != nullptr) inverse_jacobian->setConstant(kNaN);  // until solved
    const auto crossing = arc.first_crossing(steer_rad);
    if (!crossing) {
        const bool above =
            !arc.empty() && std::copysign(1.0, arc.roll_rad()) * (steer_rad - arc.node(0).steer_rad) > 0.0;
        const Outcome why = end_outcome(above ? arc.low_speed_end() : arc.high_speed_end());
        PointResult p = unsolved_point(v, arc.roll_rad(), steer_rad, why.status, why.reason);
        p.residual_evaluations += evaluations;
        return p;
    }
    Jacobian inverse = arc.inverse_jacobian_between(crossing->first, crossing->second);
    if (predicted != nullptr && predicted->allFinite()) {
        const State on_arc = arc.unknowns(arc.between(crossing->first, crossing->second));
        Jacobian tried = inverse;
        PointResult p = solve_from(v, arc, crossing->first, crossing->second, steer_rad, options, *predicted, tried,
                                   configuration);
        evaluations += p.residual_evaluations;
        if (p.status == PointStatus::solved && arc.distance(p.solution, on_arc) < options.arc.predictor_trust) {
            if (inverse_jacobian != nullptr) *inverse_jacobian = tried;
            p.residual_evaluations = evaluations;
            return p;
        }
        if (configuration != nullptr) configuration->reset();
    }
    PointResult p = solve_at(v, arc, crossing->first, crossing->second, steer_rad, options, inverse, configuration);
    if (inverse_jacobian != nullptr) *inverse_jacobian = inverse;
    p.residual_evaluations += evaluations;
    return p;
}

PointResult solve_speed_on_arc(const vehicle::Vehicle& v, PrincipalArc& arc, double speed_mps,
                               const PointOptions& options, Jacobian* inverse_jacobian, const ArcVector* predicted,
                               SolvedConfiguration* configuration) {
    if (configuration != nullptr) configuration->reset();
    int evaluations = arc.cover_speed(speed_mps);
    if (inverse_jacobian != nullptr) inverse_jacobian->setConstant(kNaN);  // until solved
    auto unsolved = [&](Outcome why) {
        PointResult p = unsolved_point(v, arc.roll_rad(), kNaN, why.status, why.reason);
        p.residual_evaluations += evaluations;
        return p;
    };
    if (arc.empty()) return unsolved(end_outcome(arc.high_speed_end()));
    // Below the arc's slowest node: what ends it at the low-speed end (at
    // its walking-pace end, where the speed has its minimum, that is
    // speed_below_arc_minimum).
    if (arc.node(0).speed_mps > speed_mps) {
        Outcome why = end_outcome(arc.low_speed_end());
        if (why.reason == NoTurnReason::beyond_arc_start) why.reason = NoTurnReason::speed_below_arc_minimum;
        return unsolved(why);
    }
    std::size_t segment = arc.size();
    for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
        if (arc.node(i + 1).speed_mps >= speed_mps) {
            segment = i;
            break;
        }
    }
    Jacobian inverse = Jacobian::Constant(kNaN);  // the arc's where each solve starts
    auto finish = [&](PointResult p) {
        if (inverse_jacobian != nullptr && p.status == PointStatus::solved) *inverse_jacobian = inverse;
        p.residual_evaluations += evaluations;
        return p;
    };
    if (segment == arc.size()) {
        if (arc.node(0).speed_mps == speed_mps) {
            return finish(solve_at(v, arc, 0, 0.0, arc.node(0).steer_rad, options, inverse));
        }
        // Never as fast: past a speed maximum inside the arc, or up to the
        // arc's end.
        double fastest = 0.0;
        for (std::size_t i = 0; i < arc.size(); ++i) fastest = std::max(fastest, arc.node(i).speed_mps);
        if (arc.high_speed_end().reached && arc.node(arc.size() - 1).speed_mps < fastest) {
            return unsolved({PointStatus::no_steady_turn, NoTurnReason::speed_above_arc_maximum});
        }
        return unsolved(end_outcome(arc.high_speed_end()));
    }
    if (options.speed_newton) {
        if (const std::optional<PointResult> p =
                speed_newton_on_segment(v, arc, segment, speed_mps, options, inverse, predicted, evaluations,
                                        configuration)) {
            return finish(*p);
        }
    }
    // Illinois regula falsi on θ: f(θ) = V(θ) − V*, f(0) < 0 ≤ f(1). The
    // trials skip the relative-equilibrium check; the accepted point gets
    // it (the same function of the same solution).
    PointOptions trial_options = options;
    trial_options.relative_equilibrium_check = false;
    auto accept = [&](PointResult p) {
        if (options.relative_equilibrium_check) p.check_relative_equilibrium = dynamics::relative_equilibrium_check(v, p);
        return finish(p);
    };
    double lo = 0.0, hi = 1.0;
    double f_lo = arc.node(segment).speed_mps - speed_mps;
    double f_hi = arc.node(segment + 1).speed_mps - speed_mps;
    int side = 0;
    PointResult best = unsolved_point(v, arc.roll_rad(), kNaN, PointStatus::not_converged, NoTurnReason::none);
    for (int k = 0; k < kSpeedIterations; ++k) {
        const double theta = std::clamp((lo * f_hi - hi * f_lo) / (f_hi - f_lo), lo, hi);
        const double steer = arc.between(segment, theta)[equilibrium::kSize];
        PointResult p = solve_at(v, arc, segment, theta, steer, trial_options, inverse);
        evaluations += p.residual_evaluations;
        p.residual_evaluations = 0;
        if (p.status != PointStatus::solved) {
            // Past the arc's end inside its last segment.
            best = p;
            hi = theta;
            f_hi = std::abs(f_hi);
            inverse.setConstant(kNaN);
            if (hi - lo < 1e-15) break;
            continue;
        }
        const double f = p.speed_mps - speed_mps;
        if (std::abs(f) < kSpeedTolerance_rel * speed_mps) return accept(p);
        if (f < 0.0) {
            lo = theta;
            f_lo = f;
            if (side == -1) f_hi *= 0.5;
            side = -1;
        } else {
            hi = theta;
            f_hi = f;
            if (side == +1) f_lo *= 0.5;
            side = +1;
        }
        best = p;
        if (hi - lo < 1e-15) break;
    }
    if (best.status == PointStatus::solved) {
        best = unsolved_point(v, arc.roll_rad(), kNaN, PointStatus::not_converged, NoTurnReason::none);
    }
    return finish(best);
}

}  // namespace steadyturn::solver
