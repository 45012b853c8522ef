#include "vehicle/configuration.hpp"

#include <cmath>

namespace steadyturn::vehicle {
namespace {

const Eigen::Vector3d kDown = Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kRight = Eigen::Vector3d::UnitY();

// Pitch root search: Newton on f(μ) = P_f(μ)·ẑ. The root is within a few
// degrees of zero for any real geometry; the bound only stops a runaway.
constexpr double kPitchTolerance_m = 1e-14;
constexpr double kPitchDifferenceStep_rad = 1e-7;
constexpr double kPitchSearchLimit_rad = 0.5;
constexpr int kPitchMaxIterations = 50;

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle_rad) {
    return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

// MODEL.md §3 step 2: toroidal contact of a wheel with centre W and spin axis w.
WheelPose wheel_pose(const Eigen::Vector3d& centre, const Eigen::Vector3d& spin_axis,
                     const tyre::TyreGeometry& shape) {
    WheelPose pose;
    pose.centre_m = centre;
    pose.spin_axis = spin_axis;
    const Eigen::Vector3d down_in_plane = (kDown - kDown.dot(spin_axis) * spin_axis).normalized();
    const double r = shape.outer_radius_m;
    const double t = shape.crown_radius_m;
    pose.contact_m = centre + (r - t) * down_in_plane + t * kDown;
    pose.heading = spin_axis.cross(kDown).normalized();
    pose.lateral = kDown.cross(pose.heading);
    pose.camber_rad = std::asin(spin_axis.dot(kDown));
    pose.rolling_radius_m = r - t + t * std::cos(pose.camber_rad);
    return pose;
}

struct Pose {
    Eigen::Matrix3d rear_rotation;
    Eigen::Matrix3d front_rotation;
    Eigen::Vector3d translation;
    WheelPose rear;
    WheelPose front;
};

// Everything that follows from (φ, δ, μ); the front contact height is the
// pitch equation's residual.
Pose pose_at(const Vehicle& v, double roll, double steer, double pitch) {
    Pose pose;
    pose.rear_rotation = rotation_about(Eigen::Vector3d::UnitX(), roll) *
                         rotation_about(Eigen::Vector3d::UnitY(), pitch);
    const Eigen::Matrix3d steer_rotation = rotation_about(nominal_steer_axis(v), steer);
    pose.front_rotation = pose.rear_rotation * steer_rotation;

    const double r_r = v.rear_wheel.tyre.geometry.outer_radius_m;
    const double r_f = v.front_wheel.tyre.geometry.outer_radius_m;
    const Eigen::Vector3d rear_centre_nominal(0.0, 0.0, -r_r);
    const Eigen::Vector3d front_centre_nominal(v.wheelbase_m, 0.0, -r_f);
    const Eigen::Vector3d axis_point = nominal_steer_axis_point(v);

    // First with T = 0, then T shifts the rear contact to the origin.
    WheelPose rear = wheel_pose(pose.rear_rotation * rear_centre_nominal,
                                pose.rear_rotation * kRight, v.rear_wheel.tyre.geometry);
    pose.translation = -rear.contact_m;
    pose.rear = wheel_pose(rear.centre_m + pose.translation, rear.spin_axis,
                           v.rear_wheel.tyre.geometry);
    const Eigen::Vector3d front_centre =
        pose.translation +
        pose.rear_rotation * (axis_point + steer_rotation * (front_centre_nominal - axis_point));
    pose.front = wheel_pose(front_centre, pose.front_rotation * kRight, v.front_wheel.tyre.geometry);
    return pose;
}

}  // namespace

Eigen::Vector3d nominal_steer_axis_point(const Vehicle& v) {
    return {v.wheelbase_m + v.trail_m, 0.0, 0.0};
}

Eigen::Vector3d nominal_steer_axis(const Vehicle& v) {
    return {std::sin(v.caster_rad), 0.0, std::cos(v.caster_rad)};
}

Eigen::Vector3d Configuration::rear_point(const Eigen::Vector3d& nominal) const {
    return translation_m + rear_rotation * nominal;
}

Eigen::Vector3d Configuration::front_point(const Eigen::Vector3d& nominal) const {
    // MODEL.md §3 step 1: T + R_rear (A + Rs(δ) (X − A)).
    return steer_axis_point_m + front_rotation * (nominal - steer_axis_point_nominal_m);
}

std::optional<Configuration> configure(const Vehicle& v, double roll_rad, double steer_rad,
                                       double pitch_guess_rad) {
    // MODEL.md §3 step 4: μ is the root of P_f·ẑ = 0 nearest the guess.
    auto height = [&](double pitch) { return pose_at(v, roll_rad, steer_rad, pitch).front.contact_m.z(); };
    double pitch = pitch_guess_rad;
    bool found = false;
    for (int i = 0; i < kPitchMaxIterations; ++i) {
        const double f = height(pitch);
        if (std::abs(f) <= kPitchTolerance_m) {
            found = true;
            break;
        }
        const double slope = (height(pitch + kPitchDifferenceStep_rad) -
                              height(pitch - kPitchDifferenceStep_rad)) /
                             (2.0 * kPitchDifferenceStep_rad);
        if (!std::isfinite(slope) || slope == 0.0) break;
        pitch -= f / slope;
        if (!std::isfinite(pitch) || std::abs(pitch) > kPitchSearchLimit_rad) break;
    }
    if (!found) return std::nullopt;

    const Pose pose = pose_at(v, roll_rad, steer_rad, pitch);
    Configuration c;
    c.roll_rad = roll_rad;
    c.steer_rad = steer_rad;
    c.pitch_rad = pitch;
    c.rear_rotation = pose.rear_rotation;
    c.front_rotation = pose.front_rotation;
    c.translation_m = pose.translation;
    c.rear = pose.rear;
    c.front = pose.front;
    c.steer_axis_point_nominal_m = nominal_steer_axis_point(v);
    c.steer_axis_point_m = c.rear_point(c.steer_axis_point_nominal_m);
    c.steer_axis = pose.rear_rotation * nominal_steer_axis(v);
    c.rear_frame_centre_m = c.rear_point(v.rear_frame.centre_m);
    c.front_frame_centre_m = c.front_point(v.front_frame.centre_m);
    c.rear_frame_inertia_kgm2 =
        c.rear_rotation * v.rear_frame.inertia_kgm2 * c.rear_rotation.transpose();
    c.front_frame_inertia_kgm2 =
        c.front_rotation * v.front_frame.inertia_kgm2 * c.front_rotation.transpose();
    c.centre_of_pressure_m = c.rear_point(v.aero.centre_of_pressure_m);
    // MODEL.md §3 step 5: signed angle from rear to front heading about ẑ.
    c.kinematic_steer_rad =
        std::atan2(c.rear.heading.cross(c.front.heading).dot(kDown), c.rear.heading.dot(c.front.heading));
    return c;
}

}  // namespace steadyturn::vehicle
