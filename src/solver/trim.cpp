#include "solver/trim.hpp"

#include <cmath>
#include <functional>
#include <optional>
#include <vector>
#include <stdexcept>

#include "dynamics/relative_equilibrium.hpp"
#include "solver/arc_point.hpp"
#include "solver/turn_sensitivity.hpp"
#include "vehicle/rider_pose.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::State;

std::string_view to_string(NewtonStatus s) {
    switch (s) {
        case NewtonStatus::converged: return "converged";
        case NewtonStatus::max_iterations: return "max_iterations";
        case NewtonStatus::singular_jacobian: return "singular_jacobian";
        case NewtonStatus::line_search_failed: return "line_search_failed";
        case NewtonStatus::non_finite: return "non_finite";
    }
    return "unknown";
}

// The turns an outer Newton meets, each with the implicit derivatives of
// its V and R (solver/turn_sensitivity.hpp), so that no outer Jacobian is
// taken by finite differences over point solves:
//  - cold: each is `point`'s answer at (φ, δ), the principal arc's crossing
//    (MODEL.md §6: the same root as every other command);
//  - warm: each is Newton from the last one's predictor x + dx/da Δa with
//    the inverse Jacobian carried on (no arc, so the root is the one the
//    family of the last turn leads to: its caller proves what it found).
// Remembers the last point that has no steady turn, for the trim's reason.
class TurnFollower {
public:
    struct Turn {
        PointResult point;
        TurnSensitivity sensitivity;
    };

    TurnFollower(const vehicle::Vehicle& v, const PointOptions& options, bool warm)
        : v_(v), warm_(warm) {
        // The iterates' relative-equilibrium check reads nothing the Newton
        // needs; the accepted turn is solved again as every point is.
        trial_options_ = options;
        trial_options_.relative_equilibrium_check = !warm;
    }

    // Continues from a turn solved elsewhere (warm only).
    void start_from(const PointResult& p) { remember(p); }

    // The turn at (φ, δ), or the point that says why there is none; when it
    // is solved, last() is it with its derivatives (empty if they do not
    // exist).
    PointResult solve(double roll_rad, double steer_rad) {
        // Cold, the answer at (φ, δ) is a function of (φ, δ) alone
        // (solve_point is deterministic): one met before is not solved again.
        if (!warm_) {
            for (const ColdAnswer& a : cold_answers_) {
                if (a.roll_rad != roll_rad || a.steer_rad != steer_rad) continue;
                if (a.point.status == PointStatus::solved) remember(a.point);
                return a.point;
            }
        }
        PointResult p;
        if (warm_ && last_) {
            const Eigen::Vector2d step(roll_rad - last_->point.roll_rad, steer_rad - last_->point.steer_rad);
            const State start = last_->point.solution + last_->sensitivity.d_unknowns * step;
            equilibrium::Jacobian inverse = last_->sensitivity.inverse_jacobian;
            p = solve_point(v_, roll_rad, steer_rad, trial_options_, &start, &inverse);
        } else {
            p = solve_point(v_, roll_rad, steer_rad, trial_options_);
        }
        ++solves_;
        if (!warm_) cold_answers_.push_back({roll_rad, steer_rad, p});
        // A failed trial keeps the last turn: the next trial (a shorter
        // step) is predicted from it.
        if (p.status != PointStatus::solved) {
            failed_ = p;
        } else {
            remember(p);
        }
        return p;
    }

    const std::optional<Turn>& last() const { return last_; }
    int solves() const { return solves_; }
    const std::optional<PointResult>& last_failure() const { return failed_; }

private:
    void remember(const PointResult& p) {
        last_.reset();
        const std::optional<TurnSensitivity> s =
            turn_sensitivity(v_, p.roll_rad, p.steer_rad, p.pitch_rad, p.solution);
        if (s) last_ = Turn{p, *s};
    }

    const vehicle::Vehicle& v_;
    PointOptions trial_options_;
    bool warm_;
    int solves_ = 0;
    std::optional<PointResult> failed_;
    std::optional<Turn> last_;
    struct ColdAnswer {
        double roll_rad, steer_rad;
        PointResult point;
    };
    std::vector<ColdAnswer> cold_answers_;
};

// MODEL.md §10, point-mass limit: tan φ → V²/(g R) for a large radius.
double roll_guess_rad(const vehicle::Vehicle& v, double speed_mps, double radius_m) {
    return std::atan(speed_mps * speed_mps / (v.gravity_mps2 * radius_m));
}

// MODEL.md §10 kinematic closed form, small δ and μ: tan Δ ≈ δ cos ε / cos φ,
// and the kinematic steer of a turn of radius R is Δ ≈ p/R.
double steer_guess_rad(const vehicle::Vehicle& v, double roll_rad, double radius_m) {
    return std::copysign(v.wheelbase_m * std::cos(roll_rad) / (radius_m * std::cos(v.caster_rad)), roll_rad);
}

// The trim problem of one target: its unknowns, its relative errors and
// their derivatives from a turn's implicit ones.
template <int N>
struct Problem {
    using Vector = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;
    Vector start;
    // (φ, δ) of the unknowns x.
    std::function<std::pair<double, double>(const Vector&)> angles;
    // The relative errors of a solved point.
    std::function<Vector(const PointResult&)> errors;
    // ∂errors/∂unknowns from d(V, R)/d(φ, δ).
    std::function<Matrix(const TurnSensitivity&)> jacobian;
};

// Newton on the problem's relative errors (solver/newton.hpp) from a solved
// start; `follower` solves the iterates (cold: each is `point`'s answer) and
// differentiates them. Returns the Newton's summary; x the last accepted
// iterate.
template <int N>
NewtonSummary newton_on_turns(const Problem<N>& problem, TurnFollower& follower, typename Problem<N>::Vector& x,
                              const NewtonOptions& options) {
    using Vector = typename Problem<N>::Vector;
    using Matrix = typename Problem<N>::Matrix;
    auto evaluate = [&](const Vector& xt, Vector& r, Matrix& J) {
        r.setConstant(kNaN);
        J.setConstant(kNaN);
        const auto [roll, steer] = problem.angles(xt);
        const PointResult p = follower.solve(roll, steer);
        if (p.status != PointStatus::solved) return;
        r = problem.errors(p);
        if (follower.last()) J = problem.jacobian(follower.last()->sensitivity);
    };
    return newton_solve<N>(evaluate, x, options);
}

template <int N>
TrimResult solve_trim(const vehicle::Vehicle& v, const TrimTarget& target, const TrimOptions& options,
                      const Problem<N>& problem) {
    using Vector = typename Problem<N>::Vector;
    TrimResult out;
    out.target = target;
    // Every iterate is `point`'s answer (MODEL.md §6: the same root as every
    // other command; a warm start could land on another root).
    TurnFollower follower(v, options.point, false);
    auto solve_at = [&](const Vector& x) {
        const auto [roll, steer] = problem.angles(x);
        return follower.solve(roll, steer);
    };

    // A solved start: the guess, pulled towards upright until it solves. When
    // the guess itself has no steady turn, its reason is the trim's if the
    // trim fails: it says why the target is out of reach (the point-mass
    // roll of the target needs more grip than the tyres have), where the
    // points the outer Newton meets on its way say little.
    Vector x = problem.start;
    std::optional<PointResult> guess_failure;
    bool started = false;
    for (int k = 0; k < options.guess_attempts; ++k, x *= options.guess_shrink) {
        const PointResult p = solve_at(x);
        if (p.status == PointStatus::solved) {
            started = true;
            break;
        }
        if (k == 0) guess_failure = p;
    }

    const NewtonSummary s = started ? newton_on_turns<N>(problem, follower, x, options.newton) : NewtonSummary{};
    out.iterations = s.iterations;

    const PointResult final_point = started ? solve_at(x) : PointResult{};
    out.point_solves = follower.solves();
    if (s.status == NewtonStatus::converged && final_point.status == PointStatus::solved) {
        out.status = TrimStatus::trimmed;
        out.point = final_point;
    } else if (const auto& failed = guess_failure ? guess_failure : follower.last_failure()) {
        out.status = TrimStatus::no_trim;
        out.point = *failed;
        out.reason = failed->status == PointStatus::no_steady_turn ? std::string(to_string(failed->reason))
                                                                    : std::string(to_string(failed->status));
    } else {
        out.status = TrimStatus::not_converged;
        out.point = final_point;
        out.reason = std::string(to_string(s.status));
    }
    if (out.point.status == PointStatus::solved) {
        if (target.speed_mps) out.speed_error_rel = out.point.speed_mps / *target.speed_mps - 1.0;
        if (target.radius_m) out.radius_error_rel = out.point.radius_m / *target.radius_m - 1.0;
    }
    return out;
}

// The turn of speed V* at roll φ: the principal arc's first crossing of V*
// (solver/arc_point.hpp).
PointResult speed_point(const vehicle::Vehicle& v, double roll_rad, double speed_mps, const TrimOptions& options) {
    PrincipalArc arc(v, roll_rad, options.point.arc);
    PointResult p = solve_speed_on_arc(v, arc, speed_mps, options.point);
    p.residual_evaluations += arc.seed_evaluations();
    return p;
}

TrimResult finish(const TrimTarget& target, TrimStatus status, const PointResult& p, int iterations, int solves) {
    TrimResult out;
    out.target = target;
    out.status = status;
    out.point = p;
    out.iterations = iterations;
    out.point_solves = solves;
    if (status == TrimStatus::no_trim) {
        out.reason = p.status == PointStatus::no_steady_turn ? std::string(to_string(p.reason))
                                                              : std::string(to_string(p.status));
    } else if (status == TrimStatus::not_converged) {
        out.reason = "max_iterations";
    }
    if (p.status == PointStatus::solved) {
        if (target.speed_mps) out.speed_error_rel = p.speed_mps / *target.speed_mps - 1.0;
        if (target.radius_m) out.radius_error_rel = p.radius_m / *target.radius_m - 1.0;
    }
    return out;
}

// The turns of speed V* on the principal arc of φ, in arc order (MODEL.md §6:
// each is the arc's first crossing of its own δ, since δ is monotone along
// the arc, so `point` gives it back). The first is the arc's first crossing
// of V* (solve_speed_on_arc, every command's speed point); past a speed
// maximum the arc may come back down through V*: every further bracket of
// V* by the node speeds is closed by Illinois regula falsi on δ, each trial
// the arc's turn at δ (solve_steer_on_arc), to |V/V* − 1| < 1e-12.
struct RollTurns {
    double roll_rad = kNaN;
    PointResult first;               // the first crossing, or why there is none
    std::vector<PointResult> turns;  // the solved ones, first crossing first
};

// Illinois regula falsi on a bracket [a, b] with f(a), f(b) of opposite
// signs: the secant root, and the end whose sign f takes moves there; an
// end kept twice in a row has its f halved (superlinear, never stalls).
struct Illinois {
    double a, f_a, b, f_b;
    int kept = 0;  // −1: a kept last time, +1: b
    double next() const { return (a * f_b - b * f_a) / (f_b - f_a); }
    void update(double x, double f) {
        if ((f > 0.0) == (f_a > 0.0)) {
            a = x;
            f_a = f;
            if (kept == +1) f_b *= 0.5;
            kept = +1;
        } else {
            b = x;
            f_b = f;
            if (kept == -1) f_a *= 0.5;
            kept = -1;
        }
    }
};

// The speed tolerance of the further crossings: that of the speed point
// (solver/arc_point.cpp), which the exact solves' polish allows.
constexpr double kSpeedTolerance_rel = 1e-12;
constexpr int kCrossingIterations = 60;

std::optional<PointResult> speed_crossing_on_steer(const vehicle::Vehicle& v, PrincipalArc& arc, std::size_t i,
                                                   double speed_mps, const TrimOptions& options, int& solves) {
    Illinois bracket{arc.node(i).steer_rad, arc.node(i).speed_mps - speed_mps, arc.node(i + 1).steer_rad,
                     arc.node(i + 1).speed_mps - speed_mps};
    for (int k = 0; k < kCrossingIterations; ++k) {
        const double steer = bracket.next();
        const PointResult p = solve_steer_on_arc(v, arc, steer, options.point);
        ++solves;
        if (p.status != PointStatus::solved) return std::nullopt;
        const double f = p.speed_mps - speed_mps;
        if (std::abs(f) < kSpeedTolerance_rel * speed_mps) return p;
        bracket.update(steer, f);
    }
    return std::nullopt;
}

RollTurns turns_at_speed(const vehicle::Vehicle& v, double roll_rad, double speed_mps, const TrimOptions& options,
                         int& solves) {
    RollTurns out;
    out.roll_rad = roll_rad;
    PrincipalArc arc(v, roll_rad, options.point.arc);
    out.first = solve_speed_on_arc(v, arc, speed_mps, options.point);
    out.first.residual_evaluations += arc.seed_evaluations();
    ++solves;
    if (out.first.status != PointStatus::solved) return out;
    out.turns.push_back(out.first);
    // A speed maximum, past which the arc comes back down through V*, lies
    // at negative steer on every arc traced (−1.7° to −2.7° at 50–54.5° on
    // the 160/70 pair, about −3° at 56° and −10° at 20° on the default bike,
    // docs/model-choices.md): where the first crossing is not countersteered
    // the rest of the arc is not searched (at low roll it is the costly,
    // near-straight stretch). Otherwise the rest of the arc down to the
    // lowest steer a trim looks at.
    const double sense = std::copysign(1.0, roll_rad);
    if (sense * out.first.steer_rad > 0.0) return out;
    arc.cover_steer(sense * options.lowest_steer_rad);
    std::size_t i = 0;
    while (i + 1 < arc.size() && arc.node(i + 1).speed_mps < speed_mps) ++i;  // the first crossing's segment
    for (++i; i + 1 < arc.size(); ++i) {
        const bool above = arc.node(i).speed_mps >= speed_mps, next_above = arc.node(i + 1).speed_mps >= speed_mps;
        if (above == next_above) continue;
        if (const auto p = speed_crossing_on_steer(v, arc, i, speed_mps, options, solves)) out.turns.push_back(*p);
    }
    return out;
}

double radius_error(const PointResult& p, double radius_m) { return p.radius_m / radius_m - 1.0; }

// Illinois regula falsi in φ on the radius error of the j-th turn at V*
// between two rolls where it has opposite signs; empty when that turn
// disappears at a trial roll.
std::optional<PointResult> close_bracket(const vehicle::Vehicle& v, double sense, double speed, double radius,
                                         std::size_t j, double lo, double e_lo, double hi, double e_hi,
                                         const PointResult& at_hi, const TrimOptions& options, int& solves,
                                         int& iterations) {
    PointResult p = at_hi;
    double e = e_hi;
    Illinois bracket{lo, e_lo, hi, e_hi};
    for (; iterations < options.newton.max_iterations && std::abs(e) >= options.newton.residual_tolerance;
         ++iterations) {
        const double roll = bracket.next();
        const RollTurns t = turns_at_speed(v, sense * roll, speed, options, solves);
        if (t.turns.size() <= j) return std::nullopt;
        p = t.turns[j];
        e = radius_error(p, radius);
        bracket.update(roll, e);
    }
    if (std::abs(e) >= options.newton.residual_tolerance) return std::nullopt;
    return p;
}

Problem<2> speed_radius_problem(double speed_mps, double radius_m) {
    Problem<2> p;
    p.angles = [](const Eigen::Vector2d& x) { return std::pair{x[0], x[1]}; };
    p.errors = [=](const PointResult& q) {
        return Eigen::Vector2d(q.speed_mps / speed_mps - 1.0, q.radius_m / radius_m - 1.0);
    };
    p.jacobian = [=](const TurnSensitivity& d) {
        return Eigen::Matrix2d(Eigen::Vector2d(1.0 / speed_mps, 1.0 / radius_m).asDiagonal() * d.d_speed_radius);
    };
    return p;
}

// The bracket closed by Newton on (φ, δ) for (V*, R*) from the scan's turn
// at `hi`, each iterate solved warm from the last with its implicit
// derivatives (a few residuals each, where a regula falsi trial in φ traces
// a whole arc). Newton follows the family of roots through that turn; what
// it lands on is the trim only when it is what the regula falsi would have
// accepted, which is then checked as such: φ* inside the bracket, and the
// j-th turn at V* of the principal arc of φ* (traced from its seed) meeting
// R* to the trim tolerance. That turn is returned; empty otherwise, and the
// regula falsi closes the bracket.
std::optional<PointResult> close_bracket_by_newton(const vehicle::Vehicle& v, double sense, double speed,
                                                   double radius, std::size_t j, double lo, double hi,
                                                   const PointResult& at_hi,
                                                   const TrimOptions& options, int& solves, int& iterations) {
    TurnFollower follower(v, options.point, true);
    follower.start_from(at_hi);
    if (!follower.last()) return std::nullopt;
    const Problem<2> problem = speed_radius_problem(speed, radius);
    Eigen::Vector2d x(at_hi.roll_rad, at_hi.steer_rad);
    const NewtonSummary s = newton_on_turns<2>(problem, follower, x, options.newton);
    solves += follower.solves();
    iterations += s.iterations;
    const double roll = sense * x[0];  // in the bracket: on the target's side of upright, too
    if (s.status != NewtonStatus::converged || roll < lo || roll > hi) return std::nullopt;
    const RollTurns t = turns_at_speed(v, x[0], speed, options, solves);
    if (t.turns.size() <= j || !(std::abs(radius_error(t.turns[j], radius)) < options.newton.residual_tolerance)) {
        return std::nullopt;
    }
    return t.turns[j];
}

// Speed + radius: the smallest |φ| with a turn of `point` of speed V* and
// radius R* (docs/model-choices.md). The scan climbs in φ from half the
// point-mass roll (where R ≈ 2 R*) by options.roll_scan_step_rad; at each
// roll it takes every turn of V* on the principal arc (turns_at_speed: the
// first crossing, and past a speed maximum the turns where the arc comes
// back down through V*), and between two rolls every sign change of
// R/R* − 1 of the same turn (the j-th at both) is a bracket. In the first
// step that holds one, each bracket is closed by regula falsi, and the
// smallest roll wins. A roll met on the way that has no turn at V* ends it
// with that roll's reason (the arc's end there, or the bound that empties
// it), as rolls below the first solved one whose arc never reaches V* are
// passed over. Roots closer than one scan step on one turn, or where a
// pair of turns appears between two rolls, are not resolved.
TrimResult trim_speed_radius(const vehicle::Vehicle& v, const TrimTarget& target, const TrimOptions& given) {
    // The scan's turns skip the relative-equilibrium check (MODEL.md §12),
    // which decides nothing here; the trim gets it (the same function of the
    // same solution, as the speed point's regula falsi does).
    TrimOptions options = given;
    options.point.relative_equilibrium_check = false;
    const double speed = *target.speed_mps, radius = *target.radius_m;
    const double sense = target.left ? -1.0 : 1.0;
    int solves = 0, iterations = 0;
    auto errors = [&](const RollTurns& t) {
        std::vector<double> e;
        for (const PointResult& p : t.turns) e.push_back(radius_error(p, radius));
        return e;
    };
    double lo = options.roll_scan_start * roll_guess_rad(v, speed, radius);
    RollTurns t_lo = turns_at_speed(v, sense * lo, speed, options, solves);
    // Below the smallest root: R(φ_lo) > R* on the first crossing; halve
    // towards upright if not.
    for (int k = 0; k < options.guess_attempts && !t_lo.turns.empty() && radius_error(t_lo.first, radius) <= 0.0;
         ++k) {
        lo *= 0.5;
        t_lo = turns_at_speed(v, sense * lo, speed, options, solves);
    }
    bool have_lo = !t_lo.turns.empty();
    if (!have_lo && t_lo.first.reason != NoTurnReason::speed_above_arc_maximum) {
        return finish(target, TrimStatus::no_trim, t_lo.first, iterations, solves);
    }
    if (have_lo && radius_error(t_lo.first, radius) <= 0.0) {
        return finish(target, TrimStatus::not_converged, t_lo.first, iterations, solves);
    }
    std::vector<double> e_lo = errors(t_lo);
    double hi = lo;
    while (true) {
        hi += options.roll_scan_step_rad;
        if (hi >= options.max_roll_rad) return finish(target, TrimStatus::no_trim, t_lo.first, iterations, solves);
        const RollTurns t_hi = turns_at_speed(v, sense * hi, speed, options, solves);
        if (t_hi.turns.empty()) {
            if (!have_lo && t_hi.first.reason == NoTurnReason::speed_above_arc_maximum) continue;
            return finish(target, TrimStatus::no_trim, t_hi.first, iterations, solves);
        }
        const std::vector<double> e_hi = errors(t_hi);
        if (!have_lo) {
            // The first roll that reaches V*: at or below R* already, no bracket.
            if (e_hi.front() <= 0.0) return finish(target, TrimStatus::not_converged, t_hi.first, iterations, solves);
        } else {
            std::optional<PointResult> best;
            for (std::size_t j = 0; j < std::min(e_lo.size(), e_hi.size()); ++j) {
                if ((e_lo[j] > 0.0) == (e_hi[j] > 0.0)) continue;
                std::optional<PointResult> p = close_bracket_by_newton(v, sense, speed, radius, j, lo, hi,
                                                                       t_hi.turns[j], options, solves, iterations);
                if (!p) {
                    p = close_bracket(v, sense, speed, radius, j, lo, e_lo[j], hi, e_hi[j], t_hi.turns[j], options,
                                      solves, iterations);
                }
                if (p && (!best || std::abs(p->roll_rad) < std::abs(best->roll_rad))) best = p;
            }
            if (best) {
                if (given.point.relative_equilibrium_check) {
                    best->check_relative_equilibrium = dynamics::relative_equilibrium_check(v, *best);
                }
                return finish(target, TrimStatus::trimmed, *best, iterations, solves);
            }
            if (e_hi.front() <= 0.0) return finish(target, TrimStatus::not_converged, t_hi.first, iterations, solves);
        }
        lo = hi;
        e_lo = e_hi;
        t_lo = t_hi;
        have_lo = true;
    }
}

void check_target(const TrimTarget& t) {
    const int given = int(t.speed_mps.has_value()) + int(t.radius_m.has_value()) + int(t.roll_rad.has_value());
    if (given != 2) throw std::invalid_argument("trim: give exactly two of speed, radius and roll");
    if (t.speed_mps && !(std::isfinite(*t.speed_mps) && *t.speed_mps > 0.0)) {
        throw std::invalid_argument("trim: speed must be > 0");
    }
    if (t.radius_m && !(std::isfinite(*t.radius_m) && *t.radius_m > 0.0)) {
        throw std::invalid_argument("trim: radius must be > 0");
    }
    if (t.roll_rad && !(std::isfinite(*t.roll_rad) && *t.roll_rad != 0.0)) {
        throw std::invalid_argument("trim: roll must be finite and non-zero");
    }
}

}  // namespace

std::string_view to_string(TrimStatus s) {
    switch (s) {
        case TrimStatus::trimmed: return "trimmed";
        case TrimStatus::no_trim: return "no_trim";
        case TrimStatus::not_converged: return "not_converged";
    }
    return "unknown";
}

TrimResult trim(const vehicle::Vehicle& any_side, const TrimTarget& target, const TrimOptions& given) {
    check_target(target);
    // The speed points of the trim need the low-speed side of an arc only
    // down to its first node slower than V* (the same point, bit for bit).
    TrimOptions options = given;
    options.point.arc.speed_low_side_as_needed = true;
    // MODEL.md §11: the rider's pose takes the side of the target turn for
    // the whole trim, so iterates crossing φ = 0 do not flip it.
    const double turn_sense = target.roll_rad ? *target.roll_rad : (target.left ? -1.0 : 1.0);
    const vehicle::Vehicle v = vehicle::with_inside_fixed(any_side, turn_sense);
    if (target.speed_mps && target.radius_m) {
        const TrimResult scanned = trim_speed_radius(v, target, options);
        if (scanned.status == TrimStatus::trimmed) return scanned;
        // Past the speed maximum of its arc a turn is not the first crossing
        // of its speed, so the scan cannot meet it; Newton on (φ, δ) over
        // `point` answers, from the point-mass guess, can. Its result, if
        // trimmed, is a (φ, δ) whose arc crossing has V* and R*; otherwise
        // the scan's reason stands.
        const double speed = *target.speed_mps;
        const double radius = *target.radius_m;
        const double roll = (target.left ? -1.0 : 1.0) * roll_guess_rad(v, speed, radius);
        Problem<2> p = speed_radius_problem(speed, radius);
        p.start = {roll, steer_guess_rad(v, roll, radius)};
        TrimResult newton = solve_trim<2>(v, target, options, p);
        if (newton.status == TrimStatus::trimmed) {
            newton.point_solves += scanned.point_solves;
            return newton;
        }
        return scanned;
    }
    if (target.speed_mps) {
        // Speed + roll: the speed point of that roll itself.
        const PointResult p = speed_point(v, *target.roll_rad, *target.speed_mps, options);
        return finish(target, p.status == PointStatus::solved ? TrimStatus::trimmed : TrimStatus::no_trim, p, 0, 1);
    }
    const double roll = *target.roll_rad;
    Problem<1> p;
    p.angles = [roll](const Eigen::Matrix<double, 1, 1>& x) { return std::pair{roll, x[0]}; };
    if (target.speed_mps) {
        const double speed = *target.speed_mps;
        // Point-mass limit again, solved for the radius.
        const double radius = speed * speed / (v.gravity_mps2 * std::tan(std::abs(roll)));
        p.start[0] = steer_guess_rad(v, roll, radius);
        p.errors = [=](const PointResult& q) { return Eigen::Matrix<double, 1, 1>(q.speed_mps / speed - 1.0); };
        p.jacobian = [=](const TurnSensitivity& d) { return Eigen::Matrix<double, 1, 1>(d.d_speed_radius(0, 1) / speed); };
    } else {
        const double radius = *target.radius_m;
        p.start[0] = steer_guess_rad(v, roll, radius);
        p.errors = [=](const PointResult& q) { return Eigen::Matrix<double, 1, 1>(q.radius_m / radius - 1.0); };
        p.jacobian = [=](const TurnSensitivity& d) { return Eigen::Matrix<double, 1, 1>(d.d_speed_radius(1, 1) / radius); };
    }
    return solve_trim<1>(v, target, options, p);
}

}  // namespace steadyturn::solver
