#include "dynamics/state_derivative.hpp"

#include "vehicle/rider_pose.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <unsupported/Eigen/AutoDiff>

#include "dynamics/load_solve.hpp"
#include "dynamics/rate_of.hpp"
#include "dynamics/unknowns_jacobian.hpp"

namespace steadyturn::dynamics {
namespace {

using LoadMatrix = UnknownsMatrix;

// Newton on the loads (MODEL.md §12): only the Magic Formula's N-dependence
// is non-linear; chord steps converge fast from the static share, and stop
// when the last load step is below this fraction of the weight (round-off
// of N is ~1e-16 of it).
constexpr double kLoadStepTolerance = 1e-12;
constexpr int kMaxLoadIterations = 60;
// A chord whose load steps shrink less than this per step is given up for a
// fresh Jacobian (a chord from 4° of steer away contracts by ≤ 0.1 on the
// default bike; docs/stability.md).
constexpr double kChordContraction = 0.5;

bool loads_enter_linearly(const vehicle::Vehicle& v) {
    // Only the rigid and linear laws are linear in N (MODEL.md §7); every
    // Magic Formula (Sharp 2004, .tir, Pacejka 2012 ch. 11) is not.
    const auto linear_in_load = [](const tyre::Tyre& t) {
        return t.kind == tyre::TyreModelKind::rigid || t.kind == tyre::TyreModelKind::linear;
    };
    return linear_in_load(v.rear_wheel.tyre) && linear_in_load(v.front_wheel.tyre);
}

}  // namespace

bool solve_kinematics(const Model& m, const StateVector& x, LoadSolve& solve) {
    return kinematics_into<double>(m, DynState<double>(x), solve.kinematics);
}

// Kinematics in double (they do not depend on z), the Newton on the loads
// with chord steps (the Jacobian from the start), and the Jacobian at the
// solution for the implicit-function step; all in double.
bool solve_loads(const Model& m, const StateVector& x, const LoadGuess* guess, bool jacobian_at_solution,
                 LoadSolve& solve) {
    if (!solve_kinematics(m, x, solve)) return false;
    return solve_loads_from_kinematics(m, guess, jacobian_at_solution, solve);
}

namespace {

double weight_of(const Model& m) { return m.vehicle->total_mass_kg() * m.vehicle->gravity_mps2; }

// The Newton start: the guess, or the static share of the weight.
void start_loads(const Model& m, const LoadGuess* guess, Unknowns<double>& z) {
    z.setZero();
    z[kLoadRear] = z[kLoadFront] = 0.5 * weight_of(m);
    if (guess != nullptr) {
        z[kLoadRear] = guess->load_N[0];
        z[kLoadFront] = guess->load_N[1];
        z[kLongitudinalRear] = guess->longitudinal_N[0];
        z[kLateralRear] = guess->lateral_N[0];
        z[kLongitudinalFront] = guess->longitudinal_N[1];
        z[kLateralFront] = guess->lateral_N[1];
    }
}

double load_step_of(const Unknowns<double>& step) {
    return std::max(std::abs(step[kLoadRear]), std::abs(step[kLoadFront]));
}

}  // namespace

bool solve_loads_from_kinematics(const Model& m, const LoadGuess* guess, bool jacobian_at_solution,
                                 LoadSolve& solve) {
    const double weight_N = weight_of(m);
    start_loads(m, guess, solve.z);
    // The equations at z and their 15×15 Jacobian (dynamics/unknowns_jacobian.hpp),
    // the tyre laws evaluated once, with their ∂/∂N, for both.
    const LawsAtLoads laws = laws_at_loads(m, solve.kinematics, solve.z);
    Unknowns<double> r = equations<double>(m, solve.kinematics, solve.z, &laws.value);
    LoadMatrix J = unknowns_jacobian(m, solve.kinematics, solve.z, &laws);
    solve.lu.compute(m, J);
    const bool linear = loads_enter_linearly(*m.vehicle);
    for (int it = 0; it < kMaxLoadIterations; ++it) {
        const Unknowns<double> step = -solve.lu.solve(r);
        if (!step.allFinite()) return false;
        solve.z += step;
        solve.iterations = it + 1;
        // Affine equations: one step is the solution, and J is exact there.
        if (linear) return true;
        const double load_step = load_step_of(step);
        // Only J's load columns depend on z (the tyre laws' ∂/∂N): a fresh
        // Jacobian is those two columns at the new z.
        if (load_step <= kLoadStepTolerance * weight_N) {
            if (jacobian_at_solution) {
                set_load_columns(m, solve.kinematics, laws_at_loads(m, solve.kinematics, solve.z), J);
                solve.lu.compute(m, J);
            }
            return true;
        }
        if (it == 0 && guess == nullptr) {
            // The static share can be far off: one fresh Jacobian makes the
            // chord steps contract fast.
            const LawsAtLoads fresh = laws_at_loads(m, solve.kinematics, solve.z);
            r = equations<double>(m, solve.kinematics, solve.z, &fresh.value);
            set_load_columns(m, solve.kinematics, fresh, J);
            solve.lu.compute(m, J);
        } else {
            r = equations<double>(m, solve.kinematics, solve.z);
        }
    }
    return false;
}

bool solve_loads_on_chord(const Model& m, const LoadGuess& guess, const UnknownsLU& chord, LoadSolve& solve) {
    const double weight_N = weight_of(m);
    start_loads(m, &guess, solve.z);
    double last_load_step = std::numeric_limits<double>::infinity();
    for (int it = 0; it < kMaxLoadIterations; ++it) {
        const Unknowns<double> step = -chord.solve(equations<double>(m, solve.kinematics, solve.z));
        if (!step.allFinite()) return false;
        solve.z += step;
        solve.iterations = it + 1;
        const double load_step = load_step_of(step);
        // Even affine equations need the test: the chord is not their J.
        if (load_step <= kLoadStepTolerance * weight_N) return true;
        if (!(load_step <= kChordContraction * last_load_step)) return false;
        last_load_step = load_step;
    }
    return false;
}

Model make_model(const vehicle::Vehicle& v, Control control, double steer_torque_Nm, double drive_torque_Nm,
                 double locked_steer_rad, double rider_inside) {
    for (const tyre::Tyre* t : {&v.rear_wheel.tyre, &v.front_wheel.tyre}) {
        if (t->kind == tyre::TyreModelKind::magic_formula && !t->magic.relaxation.given) {
            throw std::invalid_argument("tyre '" + t->name +
                                        "' has no relaxation length (magic_formula.relaxation c0, c1, c2 of "
                                        "SEL 2004 §4.8): its dynamics are not defined");
        }
        if (t->kind == tyre::TyreModelKind::tir || t->kind == tyre::TyreModelKind::pacejka2012_motorcycle) {
            throw std::invalid_argument("tyre '" + t->name +
                                        "' (.tir or Pacejka 2012 ch. 11) has no relaxation length in this tool "
                                        "yet: its dynamics are not defined (docs/tir.md)");
        }
    }
    return make_model_unchecked(v, control, steer_torque_Nm, drive_torque_Nm, locked_steer_rad, rider_inside);
}

Model make_model_unchecked(const vehicle::Vehicle& v, Control control, double steer_torque_Nm,
                           double drive_torque_Nm, double locked_steer_rad, double rider_inside) {
    Model m;
    m.vehicle = &v;
    // MODEL.md §11: the equations read the rear frame alone; give them the
    // rear frame with the posed rider, one rigid body.
    m.rear_frame = vehicle::rear_frame_body(v, rider_inside);
    m.control = control;
    m.layout = state_layout(*m.vehicle, control);
    m.steer_torque_Nm = steer_torque_Nm;
    m.drive_torque_Nm = drive_torque_Nm;
    m.locked_steer_rad = locked_steer_rad;
    return m;
}

StateRate state_rate_of(const Model& m, const LoadSolve& solve) {
    const Kinematics<double>& k = solve.kinematics;
    const Unknowns<double>& z = solve.z;
    StateRate out;
    out.state_rate = rate_of(m, k, z);
    for (int i = 0; i < 2; ++i) {
        const tyre::Tyre& t = eom_detail::tyre_of(m, i);
        out.contact_speed_mps[i] = k.contact_speed[i];
        out.relaxation_length_m[i] =
            is_rigid(t) ? 0.0
                        : relaxation_length<double>(t, z[eom_detail::kWheelSlots[i].load],
                                                    eom_detail::wheel_of(k.pose, i).camber, k.contact_speed[i]);
    }
    return out;
}

std::optional<StateRate> state_rate(const Model& m, const StateVector& x, const LoadGuess* guess) {
    LoadSolve solved;
    if (!solve_loads(m, x, guess, false, solved)) return std::nullopt;
    return state_rate_of(m, solved);
}

std::optional<Evaluation> evaluate(const Model& m, const StateVector& x, const LoadGuess* guess) {
    LoadSolve solved;
    if (!solve_loads(m, x, guess, false, solved)) return std::nullopt;
    const LoadSolve* solve = &solved;
    const Kinematics<double>& k = solve->kinematics;
    const Unknowns<double>& z = solve->z;
    const StateRate rate = state_rate_of(m, solved);
    Evaluation e;
    e.state_rate = rate.state_rate;
    e.newton_iterations = solve->iterations;
    e.pitch_rad = k.pose.pitch;
    for (int i = 0; i < kSpeedCount; ++i) {
        e.speeds[i] = k.speeds[i];
        e.speed_rates[i] = solve->z[i];
    }
    for (int i = 0; i < 2; ++i) {
        const eom_detail::WheelSlots& slot = eom_detail::kWheelSlots[i];
        e.load_N[i] = solve->z[slot.load];
        e.longitudinal_N[i] = solve->z[slot.longitudinal];
        e.lateral_N[i] = solve->z[slot.lateral];
        e.slip_rad[i] = k.slip[i];
        e.kappa[i] = k.kappa[i];
        e.contact_speed_mps[i] = rate.contact_speed_mps[i];
        e.relaxation_length_m[i] = rate.relaxation_length_m[i];
    }
    const Speeds<double> rates = z.head<kSpeedCount>();
    const Accelerations<double> a = accelerations(k.pose, k.speeds, k.velocity, rates);
    for (int c = 0; c < 3; ++c) {
        e.rear_centre_velocity_mps[c] = k.velocity[kRearCentre][c];
        e.rear_centre_acceleration_mps2[c] = a.rear_centre[c];
    }
    // Energy rate, MODEL.md §12: d(KE)/dt = Σ m v·a + ω·Ḣ, d(PE)/dt = −Σ m g v_z.
    const vehicle::Vehicle& v = *m.vehicle;
    const Pose<double>& p = k.pose;
    const double g = v.gravity_mps2;
    const std::array<double, 4> mass{m.rear_frame.mass_kg, v.front_frame.mass_kg, v.rear_wheel.mass_kg,
                                     v.front_wheel.mass_kg};
    const std::array<int, 4> centre{kRearFrameCentre, kFrontFrameCentre, kRearCentre, kFrontCentre};
    const std::array<const Vec3<double>*, 4> acc{&a.rear_frame_centre, &a.front_frame_centre, &a.rear_centre,
                                                &a.front_centre};
    const std::array<int, 4> omega{kOmegaRearFrame, kOmegaFrontFrame, kOmegaRearWheel, kOmegaFrontWheel};
    const std::array<Mat3<double>, 4> inertia{p.rear_frame_inertia, p.front_frame_inertia,
                                             eom_detail::wheel_inertia(v.rear_wheel, p.rear.axis),
                                             eom_detail::wheel_inertia(v.front_wheel, p.front.axis)};
    const std::array<const Vec3<double>*, 4> alpha{&a.alpha_rear_frame, &a.alpha_front_frame, &a.alpha_rear_wheel,
                                                  &a.alpha_front_wheel};
    for (int b = 0; b < 4; ++b) {
        const Vec3<double>& vel = k.velocity[centre[b]];
        const Vec3<double>& w = k.velocity[omega[b]];
        e.energy_rate_terms[3 * b] = mass[b] * vel.dot(*acc[b]);
        e.energy_rate_terms[3 * b + 1] =
            w.dot(eom_detail::frame_torque(inertia[b], w, *alpha[b]));
        e.energy_rate_terms[3 * b + 2] = -mass[b] * g * vel.z();
    }
    const double tau = m.control == Control::free ? m.steer_torque_Nm : 0.0;
    e.energy_rate_terms[12] = -tau * e.speeds[kSteerRate];
    return e;
}

}  // namespace steadyturn::dynamics
