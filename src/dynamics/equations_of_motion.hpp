#pragma once
// The equations of motion of MODEL.md §12 by Kane's method: Newton–Euler
// loads of the four bodies projected onto the partial velocities of all nine
// speeds of dynamics/motion.hpp,
//
//   Σ_b [ v_b,k · (F_b − m_b a_b) + ω_b,k · (M_b − Ḣ_b) ] = 0,  k = 1…9,
//   Ḣ_b = I_b α_b + ω_b × I_b ω_b,
//
// together with the contacts at acceleration level. The unknowns are the
// nine speed rates, the loads N_r, N_f (which enforce the two holonomic
// contacts, so they are those of that instant) and each tyre's S, F: for a
// rigid tyre the constraint forces of rolling without slip, for a slipping
// tyre the values of its force law at the lagged slip and the current load.
// Joint forces do no work on the partial velocities and never appear.
// Templated on the scalar, no I/O: S for the speeds and what follows from
// them, P for the pose and partial velocities (S or double, as in
// dynamics/motion.hpp), the unknowns z in S or double (constants).

#include <optional>

#include "dynamics/motion.hpp"
#include "dynamics/state.hpp"
#include "tyre/tyre_model.hpp"

namespace steadyturn::dynamics {

// The unknowns of one evaluation: speed rates (indexed by Speed), then loads.
enum Unknown : int {
    kLoadRear = kSpeedCount, kLoadFront,
    kLongitudinalRear, kLateralRear, kLongitudinalFront, kLateralFront,
    kUnknownCount
};

template <class S>
using Unknowns = Eigen::Matrix<S, kUnknownCount, 1>;

template <class S>
using DynState = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMaxStateSize, 1>;

// The dynamic model: a vehicle, a control and the inputs held at their trim
// values (MODEL.md §12). It refers to the vehicle, which must outlive it.
// The equations read the rear frame from `rear_frame`, never from the
// vehicle: with a rider block it is the rear frame with the rider posed and
// merged (MODEL.md §11: the pose of the steady turn, fixed). Only that body
// is held, not a copy of the whole vehicle (a model is made per map point).
struct Model {
    const vehicle::Vehicle* vehicle = nullptr;
    vehicle::RigidBody rear_frame;  // rear frame and posed rider, one rigid body
    Control control = Control::free;
    StateLayout layout;
    double steer_torque_Nm = 0.0;   // τ, held (free control)
    double drive_torque_Nm = 0.0;   // T_d, held
    double locked_steer_rad = 0.0;  // δ of fixed control
    // Where the pitch root's search starts (MODEL.md §3 step 4): a steady
    // turn's own pitch, so that at its relative equilibrium the root is
    // found at once; 0 (the nominal pitch) otherwise.
    double pitch_guess_rad = 0.0;
};

// Relaxation length of a slipping tyre at load N, camber γ and contact speed
// V = |u_c| (MODEL.md §12): constant for a linear tyre, K_yα(N, γ)
// (c0 + c1 V + c2 V²) for the Magic Formula (SEL 2004 §4.8).
template <class S>
S relaxation_length(const tyre::Tyre& t, const S& load_N, const S& camber_rad, const S& speed_mps) {
    if (t.kind == tyre::TyreModelKind::magic_formula) {
        const tyre::MFRelaxation& c = t.magic.relaxation;
        return S(tyre::mf_cornering_stiffness_Kya(t.magic, load_N, camber_rad) *
                 (c.c0 + c.c1 * speed_mps + c.c2 * speed_mps * speed_mps));
    }
    return S(t.linear.relaxation_length_m);
}

// Everything that follows from the state alone.
template <class S, class P = S>
struct Kinematics {
    Pose<P> pose;
    Speeds<S> speeds;
    PartialVelocities<P> partials;
    Velocities<S> velocity;
    std::array<S, 2> slip;          // λ = −atan2(v_c, u_c) at the crown centre K
    std::array<S, 2> force_slip;    // λ′ when the tyre lags, else λ
    std::array<S, 2> kappa;         // −(v_m·c)/|u_c|
    std::array<S, 2> contact_speed; // |u_c|

    // The same kinematics with every scalar mapped by f (S, P → S2).
    template <class S2, class F>
    Kinematics<S2> mapped(const F& f) const {
        Kinematics<S2> k;
        k.pose = pose.template mapped<S2>(f);
        k.speeds = speeds.unaryExpr(f);
        for (int j = 0; j < kSpeedCount; ++j) {
            for (int i = 0; i < kVelocityCount; ++i) k.partials[j][i] = partials[j][i].unaryExpr(f);
        }
        for (int i = 0; i < kVelocityCount; ++i) k.velocity[i] = velocity[i].unaryExpr(f);
        for (int i = 0; i < 2; ++i) {
            k.slip[i] = f(slip[i]);
            k.force_slip[i] = f(force_slip[i]);
            k.kappa[i] = f(kappa[i]);
            k.contact_speed[i] = f(contact_speed[i]);
        }
        return k;
    }

    // Their values (differentiated kinematics without the derivatives).
    Kinematics<double> values() const {
        return mapped<double>([](const auto& a) { return value_of(a); });
    }

    // The same kinematics in another scalar (constant: no derivatives).
    template <class S2>
    Kinematics<S2> cast() const {
        return mapped<S2>([](const auto& a) { return S2(a); });
    }
};

namespace eom_detail {

// One wheel's places (0 rear, 1 front) among the unknowns z, the speeds and
// the velocities (dynamics/motion.hpp).
struct WheelSlots {
    int load, longitudinal, lateral;  // z: N, S, F
    int spin;                         // the speeds: ω_s
    int omega, material;              // the velocities: the wheel's ω, its material point at P
};
inline constexpr std::array<WheelSlots, 2> kWheelSlots{{
    {kLoadRear, kLongitudinalRear, kLateralRear, kRearSpin, kOmegaRearWheel, kRearMaterial},
    {kLoadFront, kLongitudinalFront, kLateralFront, kFrontSpin, kOmegaFrontWheel, kFrontMaterial},
}};

inline const tyre::Tyre& tyre_of(const Model& m, int wheel) {
    return wheel == 0 ? m.vehicle->rear_wheel.tyre : m.vehicle->front_wheel.tyre;
}

template <class S>
const WheelGeometry<S>& wheel_of(const Pose<S>& p, int wheel) {
    return wheel == 0 ? p.rear : p.front;
}

// The speeds the contacts hold: μ̇ always (front contact height), u, v for a
// rigid rear and r, ω_s,f for a rigid front (rolling without slip). Returns
// the speeds with those filled in; the linear constraint system is solved in
// double and made differentiable by one implicit-function step.
template <class S, class P>
Speeds<S> dependent_speeds(const Model& m, const Pose<P>& p, const PartialVelocities<P>& partials,
                           Speeds<S> s) {
    constexpr int kMax = 5;
    std::array<int, kMax> unknown{};
    int n = 0;
    unknown[n++] = kPitchRate;
    const bool rigid_rear = is_rigid(m.vehicle->rear_wheel.tyre);
    const bool rigid_front = is_rigid(m.vehicle->front_wheel.tyre);
    if (rigid_rear) {
        unknown[n++] = kForward;
        unknown[n++] = kSideways;
    }
    if (rigid_front) {
        unknown[n++] = kYawRate;
        unknown[n++] = kFrontSpin;
    }
    // Constraint g(s) = G s: Ṗ_f·ẑ = 0; v_m·c = v_m·n = 0 of each rigid tyre.
    auto constraints = [&](const Velocities<P>& v) {
        Eigen::Matrix<P, Eigen::Dynamic, 1, 0, kMax, 1> g(n);
        int i = 0;
        g[i++] = v[kFrontContactRate].z();
        if (rigid_rear) {
            g[i++] = v[kRearMaterial].dot(p.rear.heading);
            g[i++] = v[kRearMaterial].dot(p.rear.lateral);
        }
        if (rigid_front) {
            g[i++] = v[kFrontMaterial].dot(p.front.heading);
            g[i++] = v[kFrontMaterial].dot(p.front.lateral);
        }
        return g;
    };
    for (int j = 0; j < n; ++j) s[unknown[j]] = S(0.0);
    // g is linear in the speeds: g(s) = Σ_k s_k g(partial k).
    std::array<Eigen::Matrix<P, Eigen::Dynamic, 1, 0, kMax, 1>, kSpeedCount> per_speed;
    for (int k = 0; k < kSpeedCount; ++k) per_speed[k] = constraints(partials[k]);
    auto constraint_at = [&](const Speeds<S>& speeds) {
        Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMax, 1> g = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, kMax, 1>::Zero(n);
        for (int k = 0; k < kSpeedCount; ++k) g += speeds[k] * per_speed[k];
        return g;
    };
    const auto known = constraint_at(s);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMax, kMax> G(n, n);
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) G(i, j) = value_of(per_speed[unknown[j]][i]);
    }
    const Eigen::PartialPivLU<decltype(G)> lu(G);
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> known_values(n);
    for (int i = 0; i < n; ++i) known_values[i] = value_of(known[i]);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1> d0 = -lu.solve(known_values);
    for (int j = 0; j < n; ++j) s[unknown[j]] = S(d0[j]);
    const auto residual = constraint_at(s);
    const auto d = implicit_step<S>(d0, lu, residual);
    for (int j = 0; j < n; ++j) s[unknown[j]] = d[j];
    return s;
}

// Ḣ = I α + ω × I ω of a rigid body (Euler), I in the yaw-free axes.
template <class P, class S>
Vec3<S> frame_torque(const Mat3<P>& inertia, const Vec3<S>& omega, const Vec3<S>& alpha) {
    return inertia * alpha + omega.cross(Vec3<S>(inertia * omega));
}

// An axisymmetric wheel's inertia: I_d (1 − w wᵀ) + I_s w wᵀ.
template <class S>
Mat3<S> wheel_inertia(const vehicle::Wheel& w, const Vec3<S>& axis) {
    const Mat3<S> axial = axis * axis.transpose();
    return S(w.diametral_inertia_kgm2) * (Mat3<S>::Identity() - axial) + S(w.spin_inertia_kgm2) * axial;
}

}  // namespace eom_detail

template <class S, class P>
void kinematics_from_pose(const Model& m, const DynState<S>& x, Kinematics<S, P>& k);

// The kinematics at state x (laid out as m.layout) into k; false when the
// pitch root does not exist. (In place: Kinematics holds the nine partial
// velocities, too large to copy on every evaluation.)
template <class S>
bool kinematics_into(const Model& m, const DynState<S>& x, Kinematics<S>& k) {
    using std::abs;
    const StateLayout& L = m.layout;
    auto get = [&](Component c, double otherwise) { return L.has(c) ? x[L.at(c)] : S(otherwise); };
    const S roll = x[L.at(kRoll)];
    const S steer = get(kSteer, m.locked_steer_rad);
    std::optional<Pose<S>> pose = pose_at<S>(*m.vehicle, m.rear_frame, roll, steer, m.pitch_guess_rad);
    if (!pose) return false;
    k.pose = *pose;
    k.partials = partial_velocities(k.pose);
    kinematics_from_pose(m, x, k);
    return true;
}

// The rest of the kinematics at state x when k.pose and k.partials are set
// already (they depend on (φ, δ) only): the speeds, dependent ones solved,
// the velocities and the slips.
template <class S, class P>
void kinematics_from_pose(const Model& m, const DynState<S>& x, Kinematics<S, P>& k) {
    using std::abs;
    const StateLayout& L = m.layout;
    auto get = [&](Component c, double otherwise) { return L.has(c) ? x[L.at(c)] : S(otherwise); };
    Speeds<S> s = Speeds<S>::Zero();
    s[kRollRate] = x[L.at(kRollRateState)];
    s[kSteerRate] = get(kSteerRateState, 0.0);
    s[kForward] = get(kForwardState, 0.0);
    s[kSideways] = get(kSidewaysState, 0.0);
    s[kYawRate] = get(kYawRateState, 0.0);
    s[kRearSpin] = x[L.at(kRearSpinState)];
    s[kFrontSpin] = get(kFrontSpinState, 0.0);
    k.speeds = eom_detail::dependent_speeds(m, k.pose, k.partials, s);
    k.velocity = combine(k.partials, k.speeds);
    const std::array<int, 2> crown{kRearCrownCentre, kFrontCrownCentre};
    const std::array<Component, 2> lag{kRearLag, kFrontLag};
    for (int i = 0; i < 2; ++i) {
        const WheelGeometry<P>& w = eom_detail::wheel_of(k.pose, i);
        if (is_rigid(eom_detail::tyre_of(m, i))) {
            k.slip[i] = k.force_slip[i] = k.kappa[i] = S(0.0);
            k.contact_speed[i] = tyre::abs_of(S(k.velocity[crown[i]].dot(w.heading)));
            continue;
        }
        // MODEL.md §12: slip of the carrier point at the crown centre K.
        const S u_c = k.velocity[crown[i]].dot(w.heading);
        const S v_c = k.velocity[crown[i]].dot(w.lateral);
        k.contact_speed[i] = tyre::abs_of(u_c);
        k.slip[i] = -atan2_of(v_c, u_c);
        k.force_slip[i] = L.has(lag[i]) ? x[L.at(lag[i])] : k.slip[i];
        k.kappa[i] = S(-k.velocity[eom_detail::kWheelSlots[i].material].dot(w.heading) / k.contact_speed[i]);
    }
}

// The same, returned (or empty).
template <class S>
std::optional<Kinematics<S>> kinematics(const Model& m, const DynState<S>& x) {
    std::optional<Kinematics<S>> k(std::in_place);
    if (!kinematics_into(m, x, *k)) return std::nullopt;
    return k;
}

// The loads of one wheel at the unknowns z: S c + F n − N ẑ at P on the
// wheel, and the free moment M_z ẑ − f_w N ρ sgn(ω_s) w (MODEL.md §5).
template <class S>
struct TyreLoad {
    Vec3<S> force, moment;
    S law_longitudinal, law_lateral;  // the force law's S, F (slipping tyres)
};

// `law` (optional): the tyre law at this wheel's lagged slip, camber, load
// and κ, when the caller has it already; else it is evaluated here.
template <class S, class P, class Z>
TyreLoad<S> tyre_load(const Model& m, const Kinematics<S, P>& k, const Unknowns<Z>& z, int i,
                      const tyre::TyreForces<S>* given_law = nullptr) {
    const tyre::Tyre& t = eom_detail::tyre_of(m, i);
    const vehicle::Wheel& wheel = i == 0 ? m.vehicle->rear_wheel : m.vehicle->front_wheel;
    const WheelGeometry<P>& w = eom_detail::wheel_of(k.pose, i);
    const eom_detail::WheelSlots& slot = eom_detail::kWheelSlots[i];
    const Z& load = z[slot.load];
    const Z& longitudinal = z[slot.longitudinal];
    const Z& lateral = z[slot.lateral];
    TyreLoad<S> out;
    S aligning = S(0.0);
    out.law_longitudinal = out.law_lateral = S(0.0);
    if (!is_rigid(t)) {
        const tyre::TyreForces<S> law =
            given_law != nullptr ? *given_law
                                 : tyre::tyre_forces<S>(t, k.force_slip[i], S(w.camber), S(load), k.kappa[i]);
        aligning = law.Mz_Nm;
        out.law_longitudinal = law.Fx_N;
        out.law_lateral = law.Fy_N;
    }
    const Eigen::Vector3d z_down = Eigen::Vector3d::UnitZ();
    out.force = longitudinal * w.heading + lateral * w.lateral - load * z_down;
    const double spin_sign = tyre::sgn(k.speeds[slot.spin]);
    out.moment = aligning * z_down - S((wheel.rolling_resistance * spin_sign) * load * w.rolling_radius) * w.axis;
    return out;
}

// The 15 equations at the unknowns z: Kane's nine (the steer one replaced by
// δ̈ = 0 in fixed control), ḧ = 0, P̈_f·ẑ = 0, and per tyre either rolling
// without slip at acceleration level (rigid: d/dt(v_m)·c = d/dt(v_m)·n = 0;
// v_m·ċ vanishes because v_m = 0 at a state that satisfies the constraints)
// or its force law (S − S_law, F − F_law). `laws` (optional): both tyres'
// laws at z's loads (rear, front), when the caller has them already.
template <class S, class P, class Z>
Unknowns<S> equations(const Model& m, const Kinematics<S, P>& k, const Unknowns<Z>& z,
                      const std::array<tyre::TyreForces<S>, 2>* laws = nullptr) {
    const vehicle::Vehicle& v = *m.vehicle;
    const Pose<P>& p = k.pose;
    const Velocities<S>& vel = k.velocity;
    const Speeds<Z> rates = z.template head<kSpeedCount>();
    const Accelerations<S> a = accelerations(p, k.speeds, vel, rates);
    const Eigen::Vector3d z_down = Eigen::Vector3d::UnitZ();
    const double g = v.gravity_mps2;

    // Net load on each body: force at a point (by its velocity index) and a
    // moment (by its angular velocity index), inertia included.
    struct Load {
        int point;
        Vec3<S> force;
    };
    struct Moment {
        int body;
        Vec3<S> moment;
    };
    std::array<Load, 8> forces;
    std::array<Moment, 4> moments;
    using eom_detail::frame_torque;
    using eom_detail::wheel_inertia;
    const TyreLoad<S> rear_tyre = tyre_load(m, k, z, 0, laws != nullptr ? &(*laws)[0] : nullptr);
    const TyreLoad<S> front_tyre = tyre_load(m, k, z, 1, laws != nullptr ? &(*laws)[1] : nullptr);

    // Aerodynamics at the centre of pressure, still air (MODEL.md §5).
    const Vec3<S>& air = vel[kCentreOfPressure];
    using std::sqrt;
    // |v| is not differentiable at rest, where the aero force vanishes anyway.
    const S airspeed = value_of(air.squaredNorm()) > 0.0 ? S(sqrt(S(air.squaredNorm()))) : S(0.0);
    const double half_rho = 0.5 * v.aero.air_density_kgpm3;
    const Vec3<S> aero = -half_rho * v.aero.drag_area_m2 * airspeed * air -
                         S(half_rho * v.aero.lift_area_m2 * airspeed * airspeed) * z_down;

    forces[0] = {kRearFrameCentre, Vec3<S>(m.rear_frame.mass_kg * (g * z_down - a.rear_frame_centre))};
    forces[1] = {kFrontFrameCentre, Vec3<S>(v.front_frame.mass_kg * (g * z_down - a.front_frame_centre))};
    forces[2] = {kRearCentre, Vec3<S>(v.rear_wheel.mass_kg * (g * z_down - a.rear_centre))};
    forces[3] = {kFrontCentre, Vec3<S>(v.front_wheel.mass_kg * (g * z_down - a.front_centre))};
    forces[4] = {kCentreOfPressure, aero};
    forces[5] = {kRearMaterial, rear_tyre.force};
    forces[6] = {kFrontMaterial, front_tyre.force};
    int force_count = 7;

    // Held inputs (MODEL.md §12): T_d between rear frame and rear wheel (on
    // the wheel −T_d w_r, MODEL.md §1), τ between rear and front frames about s.
    const double tau = m.control == Control::free ? m.steer_torque_Nm : 0.0;
    const Vec3<P> drive = m.drive_torque_Nm * p.rear.axis;
    const Vec3<P> steer = tau * p.steer_axis;
    moments[0] = {kOmegaRearFrame,
                  Vec3<S>(drive - steer - frame_torque(p.rear_frame_inertia, vel[kOmegaRearFrame], a.alpha_rear_frame))};
    moments[1] = {kOmegaFrontFrame,
                  Vec3<S>(steer - frame_torque(p.front_frame_inertia, vel[kOmegaFrontFrame], a.alpha_front_frame))};
    moments[2] = {kOmegaRearWheel,
                  Vec3<S>(rear_tyre.moment - drive -
                          frame_torque(wheel_inertia(v.rear_wheel, p.rear.axis), vel[kOmegaRearWheel], a.alpha_rear_wheel))};
    moments[3] = {kOmegaFrontWheel,
                  Vec3<S>(front_tyre.moment -
                          frame_torque(wheel_inertia(v.front_wheel, p.front.axis), vel[kOmegaFrontWheel],
                                       a.alpha_front_wheel))};

    Unknowns<S> e;
    for (int speed = 0; speed < kSpeedCount; ++speed) {
        const Velocities<P>& partial = k.partials[speed];
        S sum = S(0.0);
        for (int i = 0; i < force_count; ++i) sum += partial[forces[i].point].dot(forces[i].force);
        for (const Moment& mo : moments) sum += partial[mo.body].dot(mo.moment);
        e[speed] = sum;
    }
    if (m.control == Control::fixed) e[kSteerRate] = S(rates[kSteerRate]);
    e[kLoadRear] = S(rates[kHeightRate]);
    e[kLoadFront] = a.front_contact.z();
    const std::array<const TyreLoad<S>*, 2> loads{&rear_tyre, &front_tyre};
    const std::array<const Vec3<S>*, 2> material_rate{&a.rear_material_rate, &a.front_material_rate};
    for (int i = 0; i < 2; ++i) {
        const int row = eom_detail::kWheelSlots[i].longitudinal;
        const WheelGeometry<P>& w = eom_detail::wheel_of(p, i);
        if (is_rigid(eom_detail::tyre_of(m, i))) {
            e[row] = material_rate[i]->dot(w.heading);
            e[row + 1] = material_rate[i]->dot(w.lateral);
        } else {
            e[row] = z[row] - loads[i]->law_longitudinal;
            e[row + 1] = z[row + 1] - loads[i]->law_lateral;
        }
    }
    return e;
}

}  // namespace steadyturn::dynamics
