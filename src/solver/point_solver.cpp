#include "solver/point_solver.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "dynamics/relative_equilibrium.hpp"
#include "equilibrium/checks.hpp"
#include "equilibrium/dynamics.hpp"
#include "equilibrium/residual.hpp"
#include "solver/arc_point.hpp"
#include "solver/point_steps.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::Jacobian;
using equilibrium::State;
using equilibrium::TyreLaws;

// The outcome of either method, in the terms the point reports.
struct MethodSummary {
    bool converged = false;
    int iterations = 0;
    int residual_evaluations = 0;
    double residual_norm = kNaN;
};

// Solves the equilibrium from x with the chosen method; `inverse` as in
// run_newton (the fixed-point scheme does not use it and leaves NaN).
MethodSummary run_method(const vehicle::Vehicle& v, const vehicle::Configuration& c, State& x,
                         const PointOptions& options, Jacobian& inverse, LastEvaluation& last,
                         const LastEvaluation* start) {
    switch (options.method) {
        case SolveMethod::fixed_point: {
            const FixedPointSummary s = fixed_point_solve(v, c, x, options.fixed_point);
            inverse.setConstant(kNaN);
            return {s.status == FixedPointStatus::converged, s.iterations, s.residual_evaluations, s.residual_norm};
        }
        case SolveMethod::newton: break;
    }
    const NewtonSummary s = run_newton(v, c, x, TyreLaws::vehicle, options.newton, inverse, &last, start);
    return {s.status == NewtonStatus::converged, s.iterations, s.residual_evaluations, s.residual_norm};
}

void fill_geometry(const vehicle::Configuration& c, PointResult& out) {
    out.pitch_rad = c.pitch_rad;
    out.kinematic_steer_rad = c.kinematic_steer_rad;
    out.mass_centre_roll_rad = c.mass_centre_roll_rad;
    out.rider_lean_in_rad = c.rider_pose.lean_in_rad;
    out.rider_offset_in_m = c.rider_pose.offset_in_m;
    out.rider_inside = c.rider_inside;
    out.rear.camber_rad = c.rear.camber_rad;
    out.front.camber_rad = c.front.camber_rad;
}

void fill_wheel(const equilibrium::WheelDynamics<double>& w, const vehicle::WheelPose& p,
                double speed_scale, WheelReport& out) {
    out.slip_rad = w.slip_rad;
    out.load_N = w.load_N;
    out.lateral_force_N = w.lateral_N;
    out.longitudinal_force_N = w.longitudinal_N;
    out.kappa = w.kappa;
    out.aligning_moment_Nm = w.aligning_Nm;
    out.lateral_force_over_load = w.lateral_N / w.load_N;
    out.spin_rate_radps = speed_scale * w.spin_unit;
    out.rolling_radius_m = p.rolling_radius_m;
}

// Fills every reported number of a converged state (MODEL.md §8), the steer
// and drive torques (§6) and the checks (§9).
void fill_solution(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
                   const equilibrium::Dynamics<double>& d, PointResult& out) {
    using namespace equilibrium;
    const double rate = std::sqrt(x[kOmegaSquared]);  // |Ω|
    out.yaw_rate_radps = d.yaw_sign * rate;
    out.turn_centre_x_m = d.turn_centre_m.x();
    out.turn_centre_y_m = d.turn_centre_m.y();
    out.radius_m = (c.rear.contact_m - d.turn_centre_m).head<2>().norm();
    out.speed_mps = rate * out.radius_m;

    double mass = 0.0;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const auto& b : d.bodies) {
        mass += b.mass_kg;
        centre += b.mass_kg * b.centre_m;
    }
    centre /= mass;
    out.mass_centre_radius_m = (centre - d.turn_centre_m).head<2>().norm();
    out.mass_centre_speed_mps = rate * out.mass_centre_radius_m;
    out.lateral_acceleration_g =
        d.yaw_sign * x[kOmegaSquared] * out.mass_centre_radius_m / v.gravity_mps2;

    fill_wheel(d.wheels[kRear], c.rear, rate, out.rear);
    fill_wheel(d.wheels[kFront], c.front, rate, out.front);
    out.slip_difference_rad = out.rear.slip_rad - out.front.slip_rad;

    // MODEL.md §6: τ from the front assembly about the steering axis, and the
    // drive torque from the rear wheel's spin balance.
    out.steer_torque_Nm =
        -c.steer_axis.dot(moment_imbalance(d, kFrontAssembly, c.steer_axis_point_m));
    out.drive_torque_Nm =
        moment_imbalance(d, std::array<int, 1>{kRearWheel}, c.rear.centre_m).dot(c.rear.spin_axis);
    out.drive_power_W = -out.drive_torque_Nm * out.rear.spin_rate_radps;

    const ReportedState reported{
        Eigen::Vector3d(out.turn_centre_x_m, out.turn_centre_y_m, 0.0),
        out.yaw_rate_radps,
        {out.rear.load_N, out.rear.lateral_force_N, out.rear.longitudinal_force_N,
         out.rear.aligning_moment_Nm, out.rear.spin_rate_radps},
        {out.front.load_N, out.front.lateral_force_N, out.front.longitudinal_force_N,
         out.front.aligning_moment_Nm, out.front.spin_rate_radps},
        out.steer_torque_Nm,
        out.drive_torque_Nm};
    const CheckResult checks = independent_checks(v, c, reported);
    out.check_force_rel = checks.force_rel;
    out.check_moment_rel = checks.moment_rel;
    out.check_power_rel = checks.power_rel;
    out.check_steer_torque_Nm = checks.steer_torque_Nm;
}

PointResult solve_from_start(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                             const PointOptions& options, const equilibrium::State* warm_start,
                             equilibrium::Jacobian* inverse_jacobian,
                             const vehicle::Configuration* configuration = nullptr,
                             const LastEvaluation* evaluated = nullptr);

}  // namespace

PointResult solve_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                        const PointOptions& options, const equilibrium::State* warm_start,
                        equilibrium::Jacobian* inverse_jacobian) {
    const bool warm = warm_start != nullptr && warm_start->allFinite();
    if (warm || !on_principal_arc(v, roll_rad, steer_rad)) {
        return solve_from_start(v, roll_rad, steer_rad, options, warm_start, inverse_jacobian);
    }
    // MODEL.md §6 "Which root": the principal arc's first crossing of δ.
    PrincipalArc arc(v, roll_rad, options.arc);
    PointResult p = solve_steer_on_arc(v, arc, steer_rad, options, inverse_jacobian);
    p.residual_evaluations += arc.seed_evaluations();
    return p;
}

PointResult solve_point_in(const vehicle::Vehicle& v, const vehicle::Configuration& c, const PointOptions& options,
                           const equilibrium::State& warm_start, equilibrium::Jacobian* inverse_jacobian,
                           const LastEvaluation* evaluated) {
    return solve_from_start(v, c.roll_rad, c.steer_rad, options, &warm_start, inverse_jacobian, &c, evaluated);
}

PointResult unsolved_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad, PointStatus status,
                           NoTurnReason reason) {
    PointResult out;
    out.roll_rad = roll_rad;
    out.steer_rad = steer_rad;
    out.status = status;
    out.reason = status == PointStatus::no_steady_turn ? reason : NoTurnReason::none;
    if (std::isfinite(steer_rad)) {
        if (const auto c = vehicle::configure(v, roll_rad, steer_rad)) fill_geometry(*c, out);
    }
    return out;
}

PointResult root_point(const vehicle::Vehicle& v, const vehicle::Configuration& c, double roll_rad,
                       double steer_rad, const equilibrium::State& x) {
    PointResult out;
    out.roll_rad = roll_rad;
    out.steer_rad = steer_rad;
    fill_geometry(c, out);
    const equilibrium::Dynamics<double> d = equilibrium::evaluate_dynamics(v, c, x, false);
    out.reason = classify(v, c, x, d);
    out.status = out.reason == NoTurnReason::none ? PointStatus::solved : PointStatus::no_steady_turn;
    out.solution = x;
    out.residual_norm = equilibrium::residual(v, c, x).norm();
    fill_solution(v, c, x, d, out);
    if (out.status == PointStatus::solved) out.check_relative_equilibrium = dynamics::relative_equilibrium_check(v, out);
    return out;
}

bool on_principal_arc(const vehicle::Vehicle& v, double roll_rad, double steer_rad) {
    return roll_rad != 0.0 && std::isfinite(roll_rad) && std::isfinite(steer_rad) && !all_rigid(v);
}

namespace {

PointResult solve_from_start(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                             const PointOptions& options, const equilibrium::State* warm_start,
                             equilibrium::Jacobian* inverse_jacobian, const vehicle::Configuration* configuration,
                             const LastEvaluation* evaluated) {
    using namespace equilibrium;
    PointResult out;
    out.roll_rad = roll_rad;
    out.steer_rad = steer_rad;
    // The inverse Jacobian in and out of Newton: the caller's with a warm
    // start, when finite, else NaN.
    const bool warm = warm_start != nullptr && warm_start->allFinite();
    Jacobian inverse;
    if (warm && inverse_jacobian != nullptr && inverse_jacobian->allFinite()) {
        inverse = *inverse_jacobian;
    } else {
        inverse.setConstant(kNaN);
    }
    // Nothing is passed on from a point that is not solved.
    if (inverse_jacobian != nullptr) inverse_jacobian->setConstant(kNaN);
    auto no_turn = [&](NoTurnReason why) {
        out.status = PointStatus::no_steady_turn;
        out.reason = why;
        return out;
    };
    if (roll_rad == 0.0 && steer_rad == 0.0) return no_turn(NoTurnReason::straight_running);
    // The configuration: the caller's (solve_point_in, used in place), else formed here.
    std::optional<vehicle::Configuration> formed;
    if (configuration == nullptr) {
        formed = vehicle::configure(v, roll_rad, steer_rad);
        if (!formed) return no_turn(NoTurnReason::no_pitch_root);
        configuration = &*formed;
    }
    const vehicle::Configuration& c = *configuration;
    fill_geometry(c, out);

    // Starting point: a neighbour's solution (or the principal arc's
    // interpolant), else the rigid-tyre solve, which is exact for rigid
    // tyres and has no turn centre at δ = 0 (MODEL.md §3).
    std::optional<State> rigid;
    State x;
    if (warm) {
        x = *warm_start;
    } else {
        rigid = rigid_solve(v, c, options.newton, out.residual_evaluations);
        if (!rigid) return no_turn(NoTurnReason::no_turn_centre);
        x = *rigid;
    }

    LastEvaluation last;
    const MethodSummary s = run_method(v, c, x, options, inverse, last, evaluated);
    out.iterations = s.iterations;
    out.residual_evaluations += s.residual_evaluations;
    out.residual_norm = s.residual_norm;
    if (!s.converged) {
        // Why no equilibrium was found: a tyre is asked for more lateral
        // force than it can give (a bound), or the rigid guess already needs
        // Ω² ≤ 0.
        if (!rigid) rigid = rigid_solve(v, c, options.newton, out.residual_evaluations);
        if (rigid) {
            const NoTurnReason bound = reach_bound(v, c, *rigid);
            if (bound != NoTurnReason::none) return no_turn(bound);
            if (!((*rigid)[kOmegaSquared] > 0.0)) return no_turn(NoTurnReason::omega_squared_nonpositive);
        }
        out.status = PointStatus::not_converged;
        return out;
    }
    // The dynamics at x: those of the solver's last residual evaluation when
    // it was at this x bit for bit (evaluate_dynamics is deterministic, and
    // the residual with the vehicle's laws evaluates it with rigid_laws =
    // false), else evaluated afresh.
    if (!last.matches(x)) {
        last.dynamics = evaluate_dynamics(v, c, x, false);
        last.valid = false;
    }
    const Dynamics<double>& d = last.dynamics;
    const NoTurnReason why = classify(v, c, x, d);
    if (why != NoTurnReason::none) return no_turn(why);

    out.status = PointStatus::solved;
    out.solution = x;
    fill_solution(v, c, x, d, out);
    if (options.relative_equilibrium_check) {
        out.check_relative_equilibrium = dynamics::relative_equilibrium_check(v, out);
    }
    if (inverse_jacobian != nullptr) *inverse_jacobian = inverse;
    return out;
}

}  // namespace

std::string_view to_string(PointStatus s) {
    switch (s) {
        case PointStatus::solved: return "solved";
        case PointStatus::no_steady_turn: return "no_steady_turn";
        case PointStatus::not_converged: return "not_converged";
    }
    return "unknown";
}

std::string_view to_string(NoTurnReason r) {
    switch (r) {
        case NoTurnReason::none: return "";
        case NoTurnReason::omega_squared_nonpositive: return "omega_squared_nonpositive";
        case NoTurnReason::wheel_lift_rear: return "wheel_lift_rear";
        case NoTurnReason::wheel_lift_front: return "wheel_lift_front";
        case NoTurnReason::front_wheel_moving_backwards: return "front_wheel_moving_backwards";
        case NoTurnReason::tyre_saturated_rear: return "tyre_saturated_rear";
        case NoTurnReason::tyre_saturated_front: return "tyre_saturated_front";
        case NoTurnReason::no_turn_centre: return "no_turn_centre";
        case NoTurnReason::straight_running: return "straight_running";
        case NoTurnReason::no_pitch_root: return "no_pitch_root";
        case NoTurnReason::speed_above_arc_maximum: return "speed_above_arc_maximum";
        case NoTurnReason::speed_below_arc_minimum: return "speed_below_arc_minimum";
        case NoTurnReason::beyond_arc_start: return "beyond_arc_start";
    }
    return "unknown";
}

}  // namespace steadyturn::solver
