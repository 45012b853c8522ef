#pragma once
// Rigid-body kinematics of the four bodies in the yaw-free frame (MODEL.md
// §12): velocities linear in the nine speeds, accelerations linear in their
// rates. The speeds are the seven of MODEL.md §12 and two that the holonomic
// contacts hold at zero, the pitch rate μ̇ and the rear contact's height rate
// ḣ; keeping them lets the contact loads N_r, N_f enter the equations of
// motion as the unknowns that enforce those contacts.
//
// Angular velocities (R_rear = Rz(ψ) Rx(φ) Ry(μ), so in the yaw-free frame):
//   ω_rf = r ẑ + φ̇ x̂ + μ̇ Rx(φ) ŷ,   ω_ff = ω_rf + δ̇ s,
//   ω_w  = ω_carrier + ω_s w.
// Translation: the rear contact P_r moves at (u, v, ḣ); the rear wheel centre
// W_r = P_r − (r − t) e_r (t ẑ is constant), so v_W = (u, v, ḣ) − (r − t) ė_r;
// every other frame point follows its frame's rotation.
//
// Two scalars: P for the pose and the partial velocities (functions of φ, δ
// alone), S for the speeds and everything that depends on them; P is S or
// double. So the speed and lag directions of A can be differentiated with
// the pose as plain doubles (dynamics/linearise.cpp): a product pose × speed
// then costs one multiplication per direction.

#include <array>
#include <utility>

#include "dynamics/pose.hpp"

namespace steadyturn::dynamics {

enum Speed : int {
    kRollRate = 0,  // φ̇
    kSteerRate,     // δ̇
    kForward,       // u: rear contact's rate along c_r
    kSideways,      // v: along n_r
    kYawRate,       // r = ψ̇
    kRearSpin,      // ω_s,r, relative to the rear frame
    kFrontSpin,     // ω_s,f, relative to the front frame
    kPitchRate,     // μ̇ (held by the front contact)
    kHeightRate,    // ḣ of the rear contact (held at zero)
    kSpeedCount
};

template <class T>
using Speeds = Eigen::Matrix<T, kSpeedCount, 1>;

// Time derivatives of the in-plane direction e of a wheel whose spin axis w
// moves with ẇ, ẅ: e = N/c with N = ẑ − σ w, c = √(1 − σ²), σ = w·ẑ.
//   ė = N'/c − N c'/c²,  ë = N''/c − 2 N' c'/c² − N c''/c² + 2 N c'²/c³,
//   c' = −σ σ'/c,  c'' = −(σ'² + σ σ'')/c − σ² σ'²/c³.
template <class P, class S>
Vec3<S> down_rate(const Vec3<P>& w, const Vec3<S>& w_dot) {
    using std::sqrt;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const P sigma = w.z();
    const S sigma_dot = w_dot.z();
    const P c = sqrt(P(1.0) - sigma * sigma);
    const S c_dot = -sigma * sigma_dot / c;
    const Vec3<P> n = z - sigma * w;
    const Vec3<S> n_dot = -(sigma_dot * w) - sigma * w_dot;
    return n_dot / c - n * S(c_dot / (c * c));
}

template <class P, class S>
Vec3<S> down_acceleration(const Vec3<P>& w, const Vec3<S>& w_dot, const Vec3<S>& w_ddot) {
    using std::sqrt;
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const P sigma = w.z();
    const S s1 = w_dot.z(), s2 = w_ddot.z();
    const P c = sqrt(P(1.0) - sigma * sigma);
    const S c1 = -sigma * s1 / c;
    const S c2 = -(s1 * s1 + sigma * s2) / c - sigma * sigma * s1 * s1 / (c * c * c);
    const Vec3<P> n = z - sigma * w;
    const Vec3<S> n1 = -(s1 * w) - sigma * w_dot;
    const Vec3<S> n2 = -(s2 * w) - 2.0 * s1 * w_dot - sigma * w_ddot;
    return n2 / c - n1 * S(2.0 * c1 / (c * c)) - n * S(c2 / (c * c)) + n * S(2.0 * c1 * c1 / (c * c * c));
}

// Velocities of everything the loads act on, indexed so that the velocity at
// any speeds is the same combination of the velocities at unit speeds (the
// partial velocities of Kane's method).
enum VelocityOf : int {
    kOmegaRearFrame = 0, kOmegaFrontFrame, kOmegaRearWheel, kOmegaFrontWheel,
    kRearAxisRate, kFrontAxisRate,      // ẇ
    kRearDownRate, kFrontDownRate,      // ė
    kRearCentre, kFrontCentre,          // wheel centres W
    kSteerPoint,                        // A
    kRearFrameCentre, kFrontFrameCentre, kCentreOfPressure,
    kRearContactRate, kFrontContactRate,  // Ṗ of the geometric contact points
    kRearMaterial, kFrontMaterial,        // material point of the wheel at P
    kRearCrownCentre, kFrontCrownCentre,  // K = P − t ẑ as a point of the carrier
    kVelocityCount
};

template <class T>
using Velocities = std::array<Vec3<T>, kVelocityCount>;

template <class T>
Velocities<T> velocities(const Pose<T>& p, const Speeds<T>& s) {
    const Vec3<T> z = Vec3<T>::UnitZ();
    const Vec3<T> x = Vec3<T>::UnitX();
    Velocities<T> out;
    out[kOmegaRearFrame] = s[kYawRate] * z + s[kRollRate] * x + s[kPitchRate] * p.pitch_axis;
    out[kOmegaFrontFrame] = out[kOmegaRearFrame] + s[kSteerRate] * p.steer_axis;
    out[kOmegaRearWheel] = out[kOmegaRearFrame] + s[kRearSpin] * p.rear.axis;
    out[kOmegaFrontWheel] = out[kOmegaFrontFrame] + s[kFrontSpin] * p.front.axis;
    out[kRearAxisRate] = out[kOmegaRearFrame].cross(p.rear.axis);
    out[kFrontAxisRate] = out[kOmegaFrontFrame].cross(p.front.axis);
    out[kRearDownRate] = down_rate(p.rear.axis, out[kRearAxisRate]);
    out[kFrontDownRate] = down_rate(p.front.axis, out[kFrontAxisRate]);
    out[kRearContactRate] = Vec3<T>(s[kForward], s[kSideways], s[kHeightRate]);
    const double rear_lever = p.rear.outer_radius_m - p.rear.crown_radius_m;
    out[kRearCentre] = out[kRearContactRate] - rear_lever * out[kRearDownRate];
    auto rear_point = [&](const Vec3<T>& at) -> Vec3<T> {
        return out[kRearCentre] + out[kOmegaRearFrame].cross(Vec3<T>(at - p.rear.centre));
    };
    out[kSteerPoint] = rear_point(p.steer_point);
    auto front_point = [&](const Vec3<T>& at) -> Vec3<T> {
        return out[kSteerPoint] + out[kOmegaFrontFrame].cross(Vec3<T>(at - p.steer_point));
    };
    out[kFrontCentre] = front_point(p.front.centre);
    out[kRearFrameCentre] = rear_point(p.rear_frame_centre);
    out[kFrontFrameCentre] = front_point(p.front_frame_centre);
    out[kCentreOfPressure] = rear_point(p.centre_of_pressure);
    const double front_lever = p.front.outer_radius_m - p.front.crown_radius_m;
    out[kFrontContactRate] = out[kFrontCentre] + front_lever * out[kFrontDownRate];
    out[kRearMaterial] = out[kRearCentre] + out[kOmegaRearWheel].cross(Vec3<T>(p.rear.contact - p.rear.centre));
    out[kFrontMaterial] = out[kFrontCentre] + out[kOmegaFrontWheel].cross(Vec3<T>(p.front.contact - p.front.centre));
    out[kRearCrownCentre] = rear_point(Vec3<T>(p.rear.contact - p.rear.crown_radius_m * z));
    out[kFrontCrownCentre] = front_point(Vec3<T>(p.front.contact - p.front.crown_radius_m * z));
    return out;
}

// The partial velocities: velocities at each unit speed.
template <class T>
using PartialVelocities = std::array<Velocities<T>, kSpeedCount>;

// The velocity slots of points (the rest are angular velocities and the
// rates of the wheels' axes and down directions).
inline constexpr std::array<int, 12> kPointVelocities{
    kRearCentre,       kFrontCentre,      kSteerPoint,       kRearFrameCentre, kFrontFrameCentre, kCentreOfPressure,
    kRearContactRate,  kFrontContactRate, kRearMaterial,     kFrontMaterial,   kRearCrownCentre,  kFrontCrownCentre};

// velocities() at each unit speed, the same vectors, where five of the nine
// need no general evaluation: the rear contact's translation (u, v, ḣ) turns
// nothing and moves every point alike; a wheel's spin turns that wheel
// alone, and of the points only its material point at P moves. (Measured:
// 3.6 k instructions a relative-equilibrium check instead of 6.5 k.)
template <class T>
PartialVelocities<T> partial_velocities(const Pose<T>& p) {
    PartialVelocities<T> partials;
    for (const int k : {kRollRate, kSteerRate, kYawRate, kPitchRate}) {
        partials[k] = velocities<T>(p, Speeds<T>::Unit(k));
    }
    const std::array<std::pair<int, int>, 3> translations{
        {{kForward, 0}, {kSideways, 1}, {kHeightRate, 2}}};
    for (const auto& [k, axis] : translations) {
        partials[k].fill(Vec3<T>::Zero());
        for (const int i : kPointVelocities) partials[k][i] = Vec3<T>::Unit(axis);
    }
    partials[kRearSpin].fill(Vec3<T>::Zero());
    partials[kRearSpin][kOmegaRearWheel] = p.rear.axis;
    partials[kRearSpin][kRearMaterial] = p.rear.axis.cross(Vec3<T>(p.rear.contact - p.rear.centre));
    partials[kFrontSpin].fill(Vec3<T>::Zero());
    partials[kFrontSpin][kOmegaFrontWheel] = p.front.axis;
    partials[kFrontSpin][kFrontMaterial] = p.front.axis.cross(Vec3<T>(p.front.contact - p.front.centre));
    return partials;
}

// Σ_k s_k (partial k): the velocities at speeds s.
template <class P, class S>
Velocities<S> combine(const PartialVelocities<P>& partials, const Speeds<S>& s) {
    Velocities<S> out;
    if constexpr (!DualNumber<P> && DualNumber<S>) {
        // Constant partials: values and derivatives are two products with
        // the 60 × 9 matrix of the partials, [v] = [partials] s and
        // ∂[v] = [partials] ∂s.
        constexpr int kRows = 3 * kVelocityCount;
        constexpr int kDirections = S::DerType::RowsAtCompileTime;
        Eigen::Matrix<double, kRows, kSpeedCount> by_speed;
        Eigen::Matrix<double, kSpeedCount, 1> speed;
        Eigen::Matrix<double, kSpeedCount, kDirections> speed_derivatives;
        for (int k = 0; k < kSpeedCount; ++k) {
            for (int i = 0; i < kVelocityCount; ++i) by_speed.template block<3, 1>(3 * i, k) = partials[k][i];
            speed[k] = s[k].value();
            speed_derivatives.row(k) = s[k].derivatives().transpose();
        }
        const Eigen::Matrix<double, kRows, 1> value = by_speed * speed;
        const Eigen::Matrix<double, kRows, kDirections> derivatives = by_speed.lazyProduct(speed_derivatives);
        for (int r = 0; r < kRows; ++r) out[r / 3][r % 3] = S(value[r], derivatives.row(r).transpose());
    } else {
        for (int i = 0; i < kVelocityCount; ++i) {
            out[i] = Vec3<S>::Zero();
            for (int k = 0; k < kSpeedCount; ++k) out[i] += s[k] * partials[k][i];
        }
    }
    return out;
}

// Inertial accelerations (components in the yaw-free frame) for speeds s and
// their rates s_dot (scalar R: S, or double when the rates are constants).
template <class T>
struct Accelerations {
    Vec3<T> alpha_rear_frame, alpha_front_frame, alpha_rear_wheel, alpha_front_wheel;
    Vec3<T> rear_centre, front_centre, rear_frame_centre, front_frame_centre;
    Vec3<T> front_contact;                      // P̈_f (its z part must vanish)
    Vec3<T> rear_material_rate, front_material_rate;  // d/dt of the material contact velocity
};

template <class P, class S, class R>
Accelerations<S> accelerations(const Pose<P>& p, const Speeds<S>& s, const Velocities<S>& v,
                               const Speeds<R>& s_dot) {
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    Accelerations<S> a;
    // The axis x̂ of φ̇ turns with r ẑ; the axis Rx(φ) ŷ of μ̇ with r ẑ + φ̇ x̂;
    // s and w_r are fixed in the rear frame, w_f in the front frame.
    const Vec3<S> roll_axis_rate = s[kYawRate] * z.cross(x);
    const Vec3<S> pitch_axis_rate = Vec3<S>(s[kYawRate] * z + s[kRollRate] * x).cross(p.pitch_axis);
    a.alpha_rear_frame = s_dot[kYawRate] * z + s_dot[kRollRate] * x + s[kRollRate] * roll_axis_rate +
                         s_dot[kPitchRate] * p.pitch_axis + s[kPitchRate] * pitch_axis_rate;
    a.alpha_front_frame = a.alpha_rear_frame + s_dot[kSteerRate] * p.steer_axis +
                          s[kSteerRate] * Vec3<S>(v[kOmegaRearFrame].cross(p.steer_axis));
    a.alpha_rear_wheel = a.alpha_rear_frame + s_dot[kRearSpin] * p.rear.axis + s[kRearSpin] * v[kRearAxisRate];
    a.alpha_front_wheel = a.alpha_front_frame + s_dot[kFrontSpin] * p.front.axis + s[kFrontSpin] * v[kFrontAxisRate];

    const Vec3<S> rear_axis_acc = a.alpha_rear_frame.cross(p.rear.axis) + v[kOmegaRearFrame].cross(v[kRearAxisRate]);
    const Vec3<S> front_axis_acc =
        a.alpha_front_frame.cross(p.front.axis) + v[kOmegaFrontFrame].cross(v[kFrontAxisRate]);
    const Vec3<S> rear_down_acc = down_acceleration(p.rear.axis, v[kRearAxisRate], rear_axis_acc);
    const Vec3<S> front_down_acc = down_acceleration(p.front.axis, v[kFrontAxisRate], front_axis_acc);

    // P_r's velocity (u, v, ḣ) has yaw-frame components: its inertial rate
    // adds r ẑ × (u, v, ḣ).
    const Vec3<S> rear_contact_acc = Vec3<R>(s_dot[kForward], s_dot[kSideways], s_dot[kHeightRate]) +
                                     s[kYawRate] * Vec3<S>(z.cross(v[kRearContactRate]));
    a.rear_centre = rear_contact_acc - (p.rear.outer_radius_m - p.rear.crown_radius_m) * rear_down_acc;
    auto frame_point = [](const Vec3<S>& origin_acc, const Vec3<S>& alpha, const Vec3<S>& omega,
                          const Vec3<P>& r) -> Vec3<S> {
        return origin_acc + alpha.cross(r) + omega.cross(Vec3<S>(omega.cross(r)));
    };
    const Vec3<S> steer_point_acc =
        frame_point(a.rear_centre, a.alpha_rear_frame, v[kOmegaRearFrame], Vec3<P>(p.steer_point - p.rear.centre));
    a.rear_frame_centre = frame_point(a.rear_centre, a.alpha_rear_frame, v[kOmegaRearFrame],
                                      Vec3<P>(p.rear_frame_centre - p.rear.centre));
    a.front_centre = frame_point(steer_point_acc, a.alpha_front_frame, v[kOmegaFrontFrame],
                                 Vec3<P>(p.front.centre - p.steer_point));
    a.front_frame_centre = frame_point(steer_point_acc, a.alpha_front_frame, v[kOmegaFrontFrame],
                                       Vec3<P>(p.front_frame_centre - p.steer_point));
    a.front_contact = a.front_centre + (p.front.outer_radius_m - p.front.crown_radius_m) * front_down_acc;
    // d/dt [v_W + ω_w × (P − W)] with P moving over the wheel: Ṗ − Ẇ = (r − t) ė.
    a.rear_material_rate = a.rear_centre + a.alpha_rear_wheel.cross(Vec3<P>(p.rear.contact - p.rear.centre)) +
                           v[kOmegaRearWheel].cross(Vec3<S>(v[kRearContactRate] - v[kRearCentre]));
    a.front_material_rate = a.front_centre + a.alpha_front_wheel.cross(Vec3<P>(p.front.contact - p.front.centre)) +
                            v[kOmegaFrontWheel].cross(Vec3<S>(v[kFrontContactRate] - v[kFrontCentre]));
    return a;
}

}  // namespace steadyturn::dynamics
