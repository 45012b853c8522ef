#include "solver/root_listing.hpp"

#include <cmath>
#include <numbers>
#include <optional>

#include "solver/point_steps.hpp"
#include "solver/principal_arc.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::Jacobian;
using equilibrium::State;

// Each arc segment is sampled at this many θ for sign changes of δ − δ*:
// past a turning point a segment may cross δ* twice, and the steps there are
// short (0.01–0.05 in the scaled coordinates), so a double crossing inside
// an eighth of one is below what the trace resolves anyway.
constexpr int kSegmentSamples = 8;
// Bisections of a bracketing θ interval: 2⁻⁴⁰ of a segment, so the exact
// solve at δ* starts on the arc's interpolant (within its ~1e-6 of the arc).
constexpr int kBisections = 40;

class Collector {
public:
    Collector(const vehicle::Vehicle& v, double roll_rad, double steer_rad, const RootSearchOptions& options,
              RootListing& out)
        : v_(v), roll_(roll_rad), steer_(steer_rad), options_(options), out_(out), arc_(v, roll_rad, arc_options()) {
        c_ = vehicle::configure(v, roll_rad, steer_rad);
    }

    bool has_configuration() const { return c_.has_value(); }
    const vehicle::Configuration& configuration() const { return *c_; }
    PrincipalArc& arc() { return arc_; }

    // Newton at exactly (φ, δ) from `start`; the root, if it converges and is
    // new, joins the list.
    void solve_from(const State& start, Jacobian inverse, RootOrigin origin) {
        State x = start;
        const NewtonSummary s = run_newton(v_, *c_, x, equilibrium::TyreLaws::vehicle, options_.point.newton, inverse);
        out_.residual_evaluations += s.residual_evaluations;
        if (s.status != NewtonStatus::converged) return;
        // Slip angles beyond ±90° are aliases of the tyre laws' periodicity.
        constexpr double kRightAngle = std::numbers::pi / 2.0;
        if (!(std::abs(x[equilibrium::kSlipRear]) < kRightAngle && std::abs(x[equilibrium::kSlipFront]) < kRightAngle)) {
            return;
        }
        add(x, origin);
    }

    void add_answer() {
        FoundRoot r;
        r.point = out_.answer;
        r.omega_squared_per_s2 = out_.answer.solution[equilibrium::kOmegaSquared];
        r.found_by = RootOrigin::principal_arc;
        out_.roots.push_back(r);
    }

private:
    ArcOptions arc_options() const {
        ArcOptions a = options_.point.arc;
        a.stop_at_ends = false;
        a.max_nodes = options_.max_arc_nodes;
        return a;
    }

    void add(const State& x, RootOrigin origin) {
        for (const FoundRoot& r : out_.roots) {
            if (arc_.distance(r.point.solution, x) < options_.same_root) return;
        }
        FoundRoot r;
        r.point = root_point(v_, *c_, roll_, steer_, x);
        r.omega_squared_per_s2 = x[equilibrium::kOmegaSquared];
        r.found_by = origin;
        if (r.point.status != PointStatus::solved) {
            r.why_not = NotAnswer::inadmissible;
        } else if (origin == RootOrigin::arc_past_end) {
            r.why_not = NotAnswer::later_crossing;
        } else if (origin == RootOrigin::arc_before_start) {
            r.why_not = NotAnswer::before_arc_start;
        } else {
            r.why_not = NotAnswer::off_principal_arc;
        }
        out_.roots.push_back(r);
    }

    const vehicle::Vehicle& v_;
    double roll_, steer_;
    const RootSearchOptions& options_;
    RootListing& out_;
    PrincipalArc arc_;
    std::optional<vehicle::Configuration> c_;
};

// Every crossing of δ* along the traced arc, in arc order: (segment, θ).
std::vector<std::pair<std::size_t, double>> crossings(const PrincipalArc& arc, double steer_rad) {
    std::vector<std::pair<std::size_t, double>> out;
    constexpr int kSteer = equilibrium::kSize;
    auto f = [&](std::size_t i, double theta) { return arc.between(i, theta)[kSteer] - steer_rad; };
    for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
        double previous = f(i, 0.0);
        if (previous == 0.0) out.emplace_back(i, 0.0);
        for (int k = 1; k <= kSegmentSamples; ++k) {
            const double theta = static_cast<double>(k) / kSegmentSamples;
            const double here = f(i, theta);
            if (here != 0.0 && previous != 0.0 && (here > 0.0) != (previous > 0.0)) {
                double lo = theta - 1.0 / kSegmentSamples, hi = theta;
                const bool rising = here > 0.0;
                for (int b = 0; b < kBisections; ++b) {
                    const double mid = 0.5 * (lo + hi);
                    ((f(i, mid) > 0.0) == rising ? hi : lo) = mid;
                }
                out.emplace_back(i, hi);
            }
            previous = here;
        }
    }
    return out;
}

}  // namespace

std::string_view to_string(RootOrigin o) {
    switch (o) {
        case RootOrigin::principal_arc: return "principal_arc";
        case RootOrigin::arc_past_end: return "arc_past_end";
        case RootOrigin::arc_before_start: return "arc_before_start";
        case RootOrigin::rigid_guess: return "rigid_guess";
        case RootOrigin::large_slip_guess: return "large_slip_guess";
    }
    return "unknown";
}

std::string_view to_string(NotAnswer n) {
    switch (n) {
        case NotAnswer::none: return "";
        case NotAnswer::inadmissible: return "inadmissible";
        case NotAnswer::later_crossing: return "later_crossing";
        case NotAnswer::before_arc_start: return "before_arc_start";
        case NotAnswer::off_principal_arc: return "off_principal_arc";
    }
    return "unknown";
}

std::string_view FoundRoot::why_not_text() const {
    return why_not == NotAnswer::inadmissible ? to_string(point.reason) : to_string(why_not);
}

RootListing list_roots(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                       const RootSearchOptions& options) {
    RootListing out;
    out.answer = solve_point(v, roll_rad, steer_rad, options.point);
    out.residual_evaluations = out.answer.residual_evaluations;
    if (!on_principal_arc(v, roll_rad, steer_rad)) {
        // Rigid tyres or zero roll: answered from the rigid guess, the only
        // start there is (docs/model-choices.md).
        if (out.answer.status == PointStatus::solved) {
            FoundRoot r;
            r.point = out.answer;
            r.omega_squared_per_s2 = out.answer.solution[equilibrium::kOmegaSquared];
            r.found_by = RootOrigin::rigid_guess;
            out.roots.push_back(r);
        }
        return out;
    }
    Collector collect(v, roll_rad, steer_rad, options, out);
    if (!collect.has_configuration()) return out;
    if (out.answer.status == PointStatus::solved) collect.add_answer();

    // 1. The arc past its ends.
    PrincipalArc& arc = collect.arc();
    out.residual_evaluations += arc.seed_evaluations() + arc.cover_all();
    for (const auto& [segment, theta] : crossings(arc, steer_rad)) {
        const State start = arc.unknowns(arc.between(segment, theta));
        const std::size_t nearest = theta > 0.5 ? segment + 1 : segment;
        collect.solve_from(start, arc.inverse_jacobian(nearest),
                           segment < arc.seed_index() ? RootOrigin::arc_before_start : RootOrigin::arc_past_end);
    }

    // 2. The rigid-tyre guess.
    const std::optional<State> rigid = rigid_solve(v, collect.configuration(), options.point.newton,
                                                   out.residual_evaluations);
    if (rigid) collect.solve_from(*rigid, Jacobian::Constant(kNaN), RootOrigin::rigid_guess);

    // 3. Large rear slip, in the sense of the answer's (or the roll's).
    const bool solved = out.answer.status == PointStatus::solved;
    if (solved || rigid) {
        const State base = solved ? out.answer.solution : *rigid;
        const double sense = solved && base[equilibrium::kSlipRear] != 0.0
                                 ? std::copysign(1.0, base[equilibrium::kSlipRear])
                                 : std::copysign(1.0, roll_rad);
        const double lateral_acceleration = v.gravity_mps2 * std::tan(std::abs(roll_rad));
        for (const double slip : options.large_rear_slip_rad) {
            for (const double kappa : options.large_rear_kappa) {
                for (const double wheelbases : options.large_slip_radius_wheelbases) {
                    State start = base;
                    start[equilibrium::kSlipRear] = sense * slip;
                    start[equilibrium::kKappaRear] = kappa;
                    start[equilibrium::kOmegaSquared] = lateral_acceleration / (wheelbases * v.wheelbase_m);
                    collect.solve_from(start, Jacobian::Constant(kNaN), RootOrigin::large_slip_guess);
                }
            }
        }
    }
    return out;
}

}  // namespace steadyturn::solver
