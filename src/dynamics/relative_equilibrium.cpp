#include "dynamics/relative_equilibrium.hpp"

#include "vehicle/rider_pose.hpp"

#include "dynamics/load_solve.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <unsupported/Eigen/AutoDiff>

namespace steadyturn::dynamics {
namespace {

// Newton on κ for S = F_x(λ = 0, γ = 0, N, κ) of straight running; the law
// is monotonic in κ below its peak, which a cruising tyre is far from.
constexpr int kKappaIterations = 50;
constexpr double kKappaTolerance = 1e-15;

double kappa_for(const tyre::Tyre& t, double load_N, double longitudinal_N) {
    if (t.kind == tyre::TyreModelKind::rigid || longitudinal_N == 0.0) return 0.0;
    using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    double kappa = 0.0;
    for (int i = 0; i < kKappaIterations; ++i) {
        const Dual k(kappa, 1, 0);
        const tyre::TyreForces<Dual> f = tyre::tyre_forces<Dual>(t, Dual(0.0), Dual(0.0), Dual(load_N), k);
        const double step = (f.Fx_N.value() - longitudinal_N) / f.Fx_N.derivatives()[0];
        kappa -= step;
        if (std::abs(step) < kKappaTolerance) break;
    }
    return kappa;
}

void put(StateVector& x, const StateLayout& L, Component c, double value) {
    if (L.has(c)) x[L.at(c)] = value;
}

// 2-norm of ẋ made dimensionless (the header's equilibrium_check).
double check_norm(const Model& m, const StateRate& e) {
    const vehicle::Vehicle& v = *m.vehicle;
    const double g = v.gravity_mps2;
    const double p = v.wheelbase_m;
    const StateLayout& L = m.layout;
    double sum = 0.0;
    auto add = [&](Component c, double scale) {
        if (!L.has(c)) return;
        const double term = e.state_rate[L.at(c)] * scale;
        sum += term * term;
    };
    add(kRoll, std::sqrt(p / g));
    add(kSteer, std::sqrt(p / g));
    add(kRollRateState, p / g);
    add(kSteerRateState, p / g);
    add(kYawRateState, p / g);
    add(kForwardState, 1.0 / g);
    add(kSidewaysState, 1.0 / g);
    add(kRearSpinState, v.rear_wheel.tyre.geometry.outer_radius_m / g);
    add(kFrontSpinState, v.front_wheel.tyre.geometry.outer_radius_m / g);
    add(kRearLag, e.relaxation_length_m[0] / e.contact_speed_mps[0]);
    add(kFrontLag, e.relaxation_length_m[1] / e.contact_speed_mps[1]);
    return std::sqrt(sum);
}

}  // namespace

namespace {

RelativeEquilibrium equilibrium_of(const Model& m, const solver::PointResult& p) {
    RelativeEquilibrium eq;
    eq.model = m;
    const StateLayout& L = eq.model.layout;
    eq.state = StateVector::Zero(L.size);
    put(eq.state, L, kRoll, p.roll_rad);
    put(eq.state, L, kSteer, p.steer_rad);
    // MODEL.md §12: (u, v) = Ω ẑ × (P_r − C) along (c_r, n_r) = (x̂, ŷ),
    // P_r at the origin.
    const double omega = p.yaw_rate_radps;
    put(eq.state, L, kForwardState, omega * p.turn_centre_y_m);
    put(eq.state, L, kSidewaysState, -omega * p.turn_centre_x_m);
    put(eq.state, L, kYawRateState, omega);
    put(eq.state, L, kRearSpinState, p.rear.spin_rate_radps);
    put(eq.state, L, kFrontSpinState, p.front.spin_rate_radps);
    put(eq.state, L, kRearLag, p.rear.slip_rad);
    put(eq.state, L, kFrontLag, p.front.slip_rad);
    eq.speed_mps = p.speed_mps;
    // The pitch root starts at the turn's own pitch (the same root).
    eq.model.pitch_guess_rad = p.pitch_rad;
    return eq;
}

}  // namespace

RelativeEquilibrium relative_equilibrium(const vehicle::Vehicle& v, const solver::PointResult& p, Control control) {
    if (p.status != solver::PointStatus::solved) {
        throw std::invalid_argument("relative equilibrium of a point that is not solved");
    }
    return equilibrium_of(make_model(v, control, p.steer_torque_Nm, p.drive_torque_Nm, p.steer_rad, p.rider_inside), p);
}

bool CheckChord::covers(const solver::PointResult& p) const {
    return valid_ && p.roll_rad == roll_rad_ && p.rider_inside == rider_inside_ &&
           std::abs(p.steer_rad - steer_rad_) <= steer_span_rad_ &&
           std::abs(std::log(p.speed_mps) - log_speed_) <= log_speed_span_;
}

void CheckChord::keep(const UnknownsLU& lu, const solver::PointResult& p) {
    lu_ = lu;
    valid_ = true;
    roll_rad_ = p.roll_rad;
    steer_rad_ = p.steer_rad;
    log_speed_ = std::log(p.speed_mps);
    rider_inside_ = p.rider_inside;
    ++fresh_jacobians_;
}

double relative_equilibrium_check(const vehicle::Vehicle& v, const solver::PointResult& p, CheckChord* chord,
                                  const vehicle::Configuration* configuration) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    const RelativeEquilibrium eq = equilibrium_of(
        make_model_unchecked(v, Control::free, p.steer_torque_Nm, p.drive_torque_Nm, p.steer_rad, p.rider_inside), p);
    // The turn's own loads start the load solve: it then needs one step.
    const LoadGuess guess{{p.rear.load_N, p.front.load_N},
                          {p.rear.longitudinal_force_N, p.front.longitudinal_force_N},
                          {p.rear.lateral_force_N, p.front.lateral_force_N}};
    std::optional<vehicle::Configuration> formed;
    if (configuration == nullptr) {
        formed = vehicle::configure(v, p.roll_rad, p.steer_rad, p.pitch_rad);
        if (!formed) return kNaN;
        configuration = &*formed;
    }
    LoadSolve solve;
    solve.kinematics.pose = pose_of(v, *configuration);
    solve.kinematics.partials = partial_velocities(solve.kinematics.pose);
    kinematics_from_pose(eq.model, DynState<double>(eq.state), solve.kinematics);
    if (chord == nullptr || !chord->covers(p) || !solve_loads_on_chord(eq.model, guess, chord->lu(), solve)) {
        if (!solve_loads_from_kinematics(eq.model, &guess, false, solve)) return kNaN;
        if (chord != nullptr) chord->keep(solve.lu, p);
    }
    return check_norm(eq.model, state_rate_of(eq.model, solve));
}

RelativeEquilibrium straight_running(const vehicle::Vehicle& vehicle, double speed_mps, Control control) {
    // The rider unposed (MODEL.md §11: no pose in straight running), one
    // rigid rear body with the frame, for the in-plane balance below.
    const vehicle::Vehicle merged = vehicle::with_rider_merged(vehicle, 0.0);
    const vehicle::Vehicle& v = merged;
    const bool slipping = !is_rigid(v.rear_wheel.tyre) || !is_rigid(v.front_wheel.tyre);
    if (!(speed_mps >= 0.0) || (slipping && speed_mps == 0.0)) {
        throw std::invalid_argument("straight running needs a speed > 0 (>= 0 on rigid tyres)");
    }
    // In-plane balance, upright (μ = 0: the nominal configuration), z down.
    const double g = v.gravity_mps2;
    const double p = v.wheelbase_m;
    const double q = 0.5 * v.aero.air_density_kgpm3 * speed_mps * speed_mps;
    const double drag = q * v.aero.drag_area_m2;
    const double lift = q * v.aero.lift_area_m2;
    const double rr = v.rear_wheel.tyre.geometry.outer_radius_m;   // ρ upright = r
    const double rf = v.front_wheel.tyre.geometry.outer_radius_m;
    const double fr = v.rear_wheel.rolling_resistance;
    const double ff = v.front_wheel.rolling_resistance;
    double gravity_moment = 0.0;  // Σ m g x of the mass centres
    gravity_moment += v.rear_frame.mass_kg * v.rear_frame.centre_m.x();
    gravity_moment += v.front_frame.mass_kg * v.front_frame.centre_m.x();
    gravity_moment += v.front_wheel.mass_kg * p;
    gravity_moment *= g;
    const double support = v.total_mass_kg() * g - lift;  // N_r + N_f
    // Pitch moments about the rear contact (y): −Σ m g x − z_c D + x_c L
    // + p N_f + f_r N_r r_r + f_f N_f r_f = 0, with N_r = support − N_f.
    const Eigen::Vector3d& cp = v.aero.centre_of_pressure_m;
    const double load_front =
        (gravity_moment + cp.z() * drag - cp.x() * lift - fr * rr * support) / (p - fr * rr + ff * rf);
    const double load_rear = support - load_front;
    // Wheel spin balances: the front rolls freely (ρ S_f + f_f N_f ρ = 0),
    // the rear takes T_d = ρ (S_r + f_r N_r); Σ S = D.
    const double longitudinal_front = -ff * load_front;
    const double longitudinal_rear = drag - longitudinal_front;
    const double drive_torque = rr * (longitudinal_rear + fr * load_rear);

    RelativeEquilibrium eq;
    eq.model = make_model(vehicle, control, 0.0, drive_torque, 0.0);  // holds its own merged copy
    const StateLayout& L = eq.model.layout;
    eq.state = StateVector::Zero(L.size);
    put(eq.state, L, kForwardState, speed_mps);
    // MODEL.md §4: ω_s = −(κ |v·c| + v·c)/ρ.
    const double kr = kappa_for(v.rear_wheel.tyre, load_rear, longitudinal_rear);
    const double kf = kappa_for(v.front_wheel.tyre, load_front, longitudinal_front);
    put(eq.state, L, kRearSpinState, -(kr + 1.0) * speed_mps / rr);
    put(eq.state, L, kFrontSpinState, -(kf + 1.0) * speed_mps / rf);
    eq.speed_mps = speed_mps;
    return eq;
}

double equilibrium_check(const Model& m, const StateVector& x, const LoadGuess* guess) {
    const std::optional<StateRate> e = state_rate(m, x, guess);
    if (!e) return std::numeric_limits<double>::quiet_NaN();
    return check_norm(m, *e);
}

}  // namespace steadyturn::dynamics
