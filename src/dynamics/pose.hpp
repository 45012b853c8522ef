#pragma once
// The configuration of MODEL.md §3 at (φ, δ), templated on the scalar so that
// the dynamic model can differentiate through it. The pitch root comes from
// vehicle::configure() (the same Newton search every command uses) and is
// made a differentiable function of (φ, δ) by one implicit-function step on
// the contact height h(φ, δ, μ) = P_f·ẑ − P_r·ẑ.
//
// The frame is the yaw-free frame of the rear wheel (MODEL.md §12: ψ is
// cyclic): x along the rear heading c_r, z down, origin at the rear contact.

#include <cmath>
#include <optional>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "dynamics/scalar.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::dynamics {

// One wheel: its centre W, spin axis w, in-plane downward direction
// e = unit(ẑ − (ẑ·w) w), contact P = W + (r − t) e + t ẑ (MODEL.md §3 step 2),
// heading c = unit(w × ẑ), lateral n = ẑ × c, camber γ = asin(w·ẑ).
template <class T>
struct WheelGeometry {
    Vec3<T> centre, axis, down, contact, heading, lateral;
    T camber;
    T rolling_radius;  // ρ = r − t + t cos γ
    double outer_radius_m = 0.0, crown_radius_m = 0.0;

    // The same wheel with every scalar mapped by f (T → S).
    template <class S, class F>
    WheelGeometry<S> mapped(const F& f) const {
        return {centre.unaryExpr(f), axis.unaryExpr(f), down.unaryExpr(f), contact.unaryExpr(f),
                heading.unaryExpr(f), lateral.unaryExpr(f), f(camber), f(rolling_radius),
                outer_radius_m, crown_radius_m};
    }
};

template <class T>
struct Pose {
    T roll, steer, pitch;
    Mat3<T> rear_rotation;   // Rx(φ) Ry(μ)
    Mat3<T> front_rotation;  // Rx(φ) Ry(μ) Rs(δ)
    Vec3<T> pitch_axis;      // Rx(φ) ŷ: the axis of μ̇
    Vec3<T> steer_axis;      // s
    Vec3<T> steer_point;     // A, a point of the steering axis
    Vec3<T> rear_frame_centre, front_frame_centre, centre_of_pressure;
    Mat3<T> rear_frame_inertia, front_frame_inertia;  // about their mass centres, frame axes
    WheelGeometry<T> rear, front;

    // The same pose with every scalar mapped by f (T → S).
    template <class S, class F>
    Pose<S> mapped(const F& f) const {
        return {f(roll), f(steer), f(pitch),
                rear_rotation.unaryExpr(f), front_rotation.unaryExpr(f),
                pitch_axis.unaryExpr(f), steer_axis.unaryExpr(f), steer_point.unaryExpr(f),
                rear_frame_centre.unaryExpr(f), front_frame_centre.unaryExpr(f),
                centre_of_pressure.unaryExpr(f),
                rear_frame_inertia.unaryExpr(f), front_frame_inertia.unaryExpr(f),
                rear.template mapped<S>(f), front.template mapped<S>(f)};
    }

    // The same pose in another scalar (constant: no derivatives).
    template <class S>
    Pose<S> cast() const {
        return mapped<S>([](const T& a) { return S(a); });
    }
};

namespace pose_detail {

template <class T>
Mat3<T> rotation_x(const T& a) {
    using std::cos;
    using std::sin;
    Mat3<T> r;
    r << T(1.0), T(0.0), T(0.0), T(0.0), cos(a), -sin(a), T(0.0), sin(a), cos(a);
    return r;
}

template <class T>
Mat3<T> rotation_y(const T& a) {
    using std::cos;
    using std::sin;
    Mat3<T> r;
    r << cos(a), T(0.0), sin(a), T(0.0), T(1.0), T(0.0), -sin(a), T(0.0), cos(a);
    return r;
}

// Rodrigues: rotation by a about the unit axis k.
template <class T>
Mat3<T> rotation_about(const Eigen::Vector3d& k, const T& a) {
    using std::cos;
    using std::sin;
    Mat3<T> cross;
    cross << T(0.0), T(-k.z()), T(k.y()), T(k.z()), T(0.0), T(-k.x()), T(-k.y()), T(k.x()), T(0.0);
    const Mat3<T> kk = (k * k.transpose()).template cast<T>();
    return cos(a) * Mat3<T>::Identity() + sin(a) * cross + (T(1.0) - cos(a)) * kk;
}

template <class T>
WheelGeometry<T> wheel(const Vec3<T>& centre, const Vec3<T>& axis, const tyre::TyreGeometry& shape) {
    using std::asin;
    using std::cos;
    const Vec3<T> z = Vec3<T>::UnitZ();
    WheelGeometry<T> w;
    w.outer_radius_m = shape.outer_radius_m;
    w.crown_radius_m = shape.crown_radius_m;
    w.centre = centre;
    w.axis = axis;
    const Vec3<T> in_plane = z - axis.z() * axis;
    w.down = in_plane / in_plane.norm();
    w.contact = centre + (shape.outer_radius_m - shape.crown_radius_m) * w.down +
                T(shape.crown_radius_m) * z;
    const Vec3<T> h = axis.cross(z);
    w.heading = h / h.norm();
    w.lateral = z.cross(w.heading);
    w.camber = asin(axis.z());
    w.rolling_radius = shape.outer_radius_m - shape.crown_radius_m + shape.crown_radius_m * cos(w.camber);
    return w;
}

}  // namespace pose_detail

// The pose at (φ, δ, μ), μ given: MODEL.md §3 steps 1–3 and 5, with the
// translation that puts the rear contact at the origin (step 4's T).
// `rear_frame` is the rear-frame body the dynamics use (the rider merged).
template <class T>
Pose<T> pose_at_pitch(const vehicle::Vehicle& v, const vehicle::RigidBody& rear_frame, const T& roll, const T& steer,
                      const T& pitch) {
    using namespace pose_detail;
    Pose<T> p;
    p.roll = roll;
    p.steer = steer;
    p.pitch = pitch;
    const Mat3<T> rx = rotation_x(roll);
    p.rear_rotation = rx * rotation_y(pitch);
    const Eigen::Vector3d s_nominal = vehicle::nominal_steer_axis(v);
    const Eigen::Vector3d a_nominal = vehicle::nominal_steer_axis_point(v);
    const Mat3<T> steer_rotation = rotation_about(s_nominal, steer);
    p.front_rotation = p.rear_rotation * steer_rotation;
    p.pitch_axis = rx.col(1);

    const tyre::TyreGeometry& rear_shape = v.rear_wheel.tyre.geometry;
    const tyre::TyreGeometry& front_shape = v.front_wheel.tyre.geometry;
    const Vec3<T> rear_centre_untranslated =
        p.rear_rotation * Vec3<T>(T(0.0), T(0.0), T(-rear_shape.outer_radius_m));
    const Vec3<T> rear_axis = p.rear_rotation.col(1);
    const Vec3<T> translation = -wheel(rear_centre_untranslated, rear_axis, rear_shape).contact;
    auto rear_point = [&](const Eigen::Vector3d& nominal) -> Vec3<T> {
        return translation + p.rear_rotation * cast3<T>(nominal);
    };
    p.steer_point = rear_point(a_nominal);
    auto front_point = [&](const Eigen::Vector3d& nominal) -> Vec3<T> {
        return p.steer_point + p.front_rotation * cast3<T>(nominal - a_nominal);
    };
    p.steer_axis = p.rear_rotation * cast3<T>(s_nominal);
    p.rear = wheel(Vec3<T>(rear_centre_untranslated + translation), rear_axis, rear_shape);
    p.front = wheel(front_point(Eigen::Vector3d(v.wheelbase_m, 0.0, -front_shape.outer_radius_m)),
                    Vec3<T>(p.front_rotation.col(1)), front_shape);
    p.rear_frame_centre = rear_point(rear_frame.centre_m);
    p.front_frame_centre = front_point(v.front_frame.centre_m);
    p.centre_of_pressure = rear_point(v.aero.centre_of_pressure_m);
    p.rear_frame_inertia =
        p.rear_rotation * rear_frame.inertia_kgm2.template cast<T>() * p.rear_rotation.transpose();
    p.front_frame_inertia =
        p.front_rotation * v.front_frame.inertia_kgm2.template cast<T>() * p.front_rotation.transpose();
    return p;
}

// §3's configuration c as the dynamics' pose in double (MODEL.md §12: the
// dynamic code may share §3's configuration): the same frame (rear contact
// at the origin, x along the rear heading), and c's rear-frame body is the
// rider posed to c.rider_inside, as the dynamics' make_model forms it. To
// round-off the pose pose_at<double> forms at c's pitch.
inline Pose<double> pose_of(const vehicle::Vehicle& v, const vehicle::Configuration& c) {
    auto wheel_of = [](const vehicle::WheelPose& w, const tyre::TyreGeometry& shape) {
        WheelGeometry<double> out;
        out.outer_radius_m = shape.outer_radius_m;
        out.crown_radius_m = shape.crown_radius_m;
        out.centre = w.centre_m;
        out.axis = w.spin_axis;
        const Eigen::Vector3d in_plane = Eigen::Vector3d::UnitZ() - w.spin_axis.z() * w.spin_axis;
        out.down = in_plane / in_plane.norm();
        out.contact = w.contact_m;
        out.heading = w.heading;
        out.lateral = w.lateral;
        out.camber = w.camber_rad;
        out.rolling_radius = w.rolling_radius_m;
        return out;
    };
    Pose<double> p;
    p.roll = c.roll_rad;
    p.steer = c.steer_rad;
    p.pitch = c.pitch_rad;
    p.rear_rotation = c.rear_rotation;
    p.front_rotation = c.front_rotation;
    p.pitch_axis = c.rear_rotation.col(1);  // Rx(φ) Ry(μ) ŷ = Rx(φ) ŷ
    p.steer_axis = c.steer_axis;
    p.steer_point = c.steer_axis_point_m;
    p.rear_frame_centre = c.rear_frame_centre_m;
    p.front_frame_centre = c.front_frame_centre_m;
    p.centre_of_pressure = c.centre_of_pressure_m;
    p.rear_frame_inertia = c.rear_frame_inertia_kgm2;
    p.front_frame_inertia = c.front_frame_inertia_kgm2;
    p.rear = wheel_of(c.rear, v.rear_wheel.tyre.geometry);
    p.front = wheel_of(c.front, v.front_wheel.tyre.geometry);
    return p;
}

// The pose at (φ, δ) with μ the pitch root of MODEL.md §3 step 4 nearest
// `pitch_guess_rad` (a steady turn's own pitch starts it at the root), or
// empty when there is none.
template <class T>
std::optional<Pose<T>> pose_at(const vehicle::Vehicle& v, const vehicle::RigidBody& rear_frame, const T& roll,
                               const T& steer, double pitch_guess_rad = 0.0) {
    const std::optional<double> root = vehicle::pitch_root(v, value_of(roll), value_of(steer), pitch_guess_rad);
    if (!root) return std::nullopt;
    // In double the root is used as the search left it, |h| ≤ 1e-14 m (μ
    // within ~1e-14 rad), the pitch every steady-turn solve uses; only a
    // differentiable T needs the implicit step below.
    if constexpr (!DualNumber<T>) return pose_at_pitch<T>(v, rear_frame, roll, steer, T(*root));
    // Contact height h(μ) at the values of (φ, δ), and ∂h/∂μ by AutoDiff.
    using Dual1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    const Dual1 mu(*root, 1, 0);
    const Pose<Dual1> at_root =
        pose_at_pitch<Dual1>(v, rear_frame, Dual1(value_of(roll)), Dual1(value_of(steer)), mu);
    const Dual1 height = at_root.front.contact.z() - at_root.rear.contact.z();
    const double dh_dmu = height.derivatives()[0];
    // One Newton step in T: polishes the value and carries dμ/d(φ, δ) = −h_(φ,δ)/h_μ.
    const T pitch_guess = T(*root);
    const Pose<T> guess = pose_at_pitch<T>(v, rear_frame, roll, steer, pitch_guess);
    const T h = guess.front.contact.z() - guess.rear.contact.z();
    return pose_at_pitch<T>(v, rear_frame, roll, steer, T(pitch_guess - h / dh_dmu));
}

}  // namespace steadyturn::dynamics
