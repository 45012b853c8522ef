#include "vehicle/configuration.hpp"

#include <cmath>
#include <stdexcept>

#include "vehicle/rider_pose.hpp"

namespace steadyturn::vehicle {
namespace {

const Eigen::Vector3d kDown = Eigen::Vector3d::UnitZ();
const Eigen::Vector3d kRight = Eigen::Vector3d::UnitY();

// Pitch root search: Newton's method on f(μ) = P_f(μ)·ẑ − P_r(μ)·ẑ with its
// exact slope (front_contact_height), each step costing two contact points.
// f is nearly linear in μ (a rotation of the front contact about the rear
// one): from a neighbouring turn's pitch one step usually meets the
// tolerance. On the 200 × 200 roll × speed map a configuration now costs 2.1
// height evaluations on average (the secant it replaces, its second point
// 1e-3 rad away, 3.2). The root is within a few degrees of zero for any
// real geometry; the bound only stops a runaway.
constexpr double kPitchTolerance_m = 1e-14;
constexpr double kPitchSearchLimit_rad = 0.5;
constexpr int kPitchMaxIterations = 50;

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle_rad) {
    return Eigen::AngleAxisd(angle_rad, axis).toRotationMatrix();
}

// MODEL.md §3 step 2: toroidal contact point of a wheel with centre W and
// spin axis w, P = W + (r − t) e + t ẑ with e = unit(ẑ − (ẑ·w) w).
Eigen::Vector3d contact_point(const Eigen::Vector3d& centre, const Eigen::Vector3d& spin_axis,
                              const tyre::TyreGeometry& shape) {
    const Eigen::Vector3d down_in_plane = (kDown - kDown.dot(spin_axis) * spin_axis).normalized();
    const double r = shape.outer_radius_m;
    const double t = shape.crown_radius_m;
    return centre + (r - t) * down_in_plane + t * kDown;
}

// MODEL.md §3 steps 2–3: contact, camber, heading and rolling radius.
WheelPose wheel_pose(const Eigen::Vector3d& centre, const Eigen::Vector3d& spin_axis,
                     const tyre::TyreGeometry& shape) {
    WheelPose pose;
    pose.centre_m = centre;
    pose.spin_axis = spin_axis;
    const double r = shape.outer_radius_m;
    const double t = shape.crown_radius_m;
    pose.contact_m = contact_point(centre, spin_axis, shape);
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

// What does not change while the pitch root is sought: the roll, the steer
// rotation and the wheels in the rear frame's nominal axes (the front
// wheel's after the steer rotation about the axis through A).
struct FixedParts {
    double sin_roll, cos_roll;
    Eigen::Vector3d pitch_axis;  // Rx(φ) ŷ
    Eigen::Matrix3d steer;       // Rs(δ)
    Eigen::Vector3d rear_centre;
    Eigen::Vector3d front_centre;      // A + Rs(δ) (W_f − A)
    Eigen::Vector3d front_spin_axis;   // Rs(δ) ŷ
};

FixedParts fixed_parts(const Vehicle& v, double sin_roll, double cos_roll, const Eigen::Vector3d& steer_axis,
                       double steer) {
    FixedParts f;
    f.sin_roll = sin_roll;
    f.cos_roll = cos_roll;
    f.pitch_axis = {0.0, f.cos_roll, f.sin_roll};
    f.steer = rotation_about(steer_axis, steer);
    const Eigen::Vector3d axis_point = nominal_steer_axis_point(v);
    f.rear_centre = {0.0, 0.0, -v.rear_wheel.tyre.geometry.outer_radius_m};
    const Eigen::Vector3d front_centre_nominal(v.wheelbase_m, 0.0, -v.front_wheel.tyre.geometry.outer_radius_m);
    f.front_centre = axis_point + f.steer * (front_centre_nominal - axis_point);
    f.front_spin_axis = f.steer * kRight;
    return f;
}

// MODEL.md §1: Rx(φ) Ry(μ), written out (the pitch search forms it at every
// height evaluation).
Eigen::Matrix3d rear_rotation_at(const FixedParts& fixed, double pitch) {
    const double s = fixed.sin_roll, c = fixed.cos_roll;
    const double sp = std::sin(pitch), cp = std::cos(pitch);
    Eigen::Matrix3d r;
    r << cp, 0.0, sp, s * sp, c, -s * cp, -c * sp, s, c * cp;
    return r;
}

// The pitch equation's residual (MODEL.md §3 step 4): the height of the front
// contact above the rear one, P_f·ẑ − P_r·ẑ, without the rest of the pose;
// and its slope in μ.
struct ContactHeight {
    double height_m;
    double slope_m_per_rad;
};

ContactHeight front_contact_height(const Vehicle& v, const FixedParts& fixed, double pitch) {
    const Eigen::Matrix3d rotation = rear_rotation_at(fixed, pitch);
    const Eigen::Vector3d rear =
        contact_point(rotation * fixed.rear_centre, rotation * kRight, v.rear_wheel.tyre.geometry);
    const Eigen::Vector3d front = contact_point(rotation * fixed.front_centre, rotation * fixed.front_spin_axis,
                                                v.front_wheel.tyre.geometry);
    // Each contact is the lowest point of its torus, so (envelope theorem)
    // its height moves as the wheel's material point there does: the pitch
    // turns the frame about a = Rx(φ) ŷ (∂/∂μ Rx(φ) Ry(μ) X = a × Rx(φ) Ry(μ) X),
    // and d(P_f·ẑ − P_r·ẑ)/dμ = ẑ·(a × (P_f − P_r)).
    return {front.z() - rear.z(), kDown.dot(fixed.pitch_axis.cross(front - rear))};
}

// Everything that follows from (φ, δ, μ).
Pose pose_at(const Vehicle& v, const FixedParts& fixed, double pitch) {
    Pose pose;
    pose.rear_rotation = rear_rotation_at(fixed, pitch);
    pose.front_rotation = pose.rear_rotation * fixed.steer;

    // First with T = 0, then T shifts the rear contact to the origin; a
    // translation moves only the wheel's two points.
    pose.rear = wheel_pose(pose.rear_rotation * fixed.rear_centre, pose.rear_rotation * kRight,
                           v.rear_wheel.tyre.geometry);
    pose.translation = -pose.rear.contact_m;
    pose.rear.centre_m += pose.translation;
    pose.rear.contact_m.setZero();
    const Eigen::Vector3d front_centre = pose.translation + pose.rear_rotation * fixed.front_centre;
    pose.front = wheel_pose(front_centre, pose.rear_rotation * fixed.front_spin_axis, v.front_wheel.tyre.geometry);
    return pose;
}

// MODEL.md §11: φ_G = atan2(ℓ_G, h_G) of the total mass centre G.
double mass_centre_roll(const Vehicle& v, const Configuration& c) {
    const Eigen::Vector3d centre =
        (c.rear_frame_mass_kg * c.rear_frame_centre_m + v.front_frame.mass_kg * c.front_frame_centre_m +
         v.rear_wheel.mass_kg * c.rear.centre_m + v.front_wheel.mass_kg * c.front.centre_m) /
        v.total_mass_kg();
    Eigen::Vector3d forward = c.front.contact_m - c.rear.contact_m;
    forward.z() = 0.0;
    const Eigen::Vector3d right = kDown.cross(forward.normalized());  // ẑ × x̂ = ŷ
    Eigen::Vector3d from_line = centre - c.rear.contact_m;
    from_line.z() = 0.0;
    return std::atan2(from_line.dot(right), -centre.z());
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

namespace {

// MODEL.md §3 step 4: μ, the root of P_f·ẑ = 0 nearest the guess, by
// Newton's method; empty when none is found.
std::optional<double> pitch_root_of(const Vehicle& v, const FixedParts& fixed, double pitch_guess_rad) {
    double pitch = pitch_guess_rad;
    for (int i = 0; i < kPitchMaxIterations; ++i) {
        const ContactHeight f = front_contact_height(v, fixed, pitch);
        if (std::abs(f.height_m) <= kPitchTolerance_m) return pitch;
        if (!std::isfinite(f.slope_m_per_rad) || f.slope_m_per_rad == 0.0) break;
        pitch -= f.height_m / f.slope_m_per_rad;
        if (!std::isfinite(pitch) || std::abs(pitch) > kPitchSearchLimit_rad) break;
    }
    return std::nullopt;
}

// RollGeometry's slot of the side s = −1, 0, +1.
std::size_t side_index(double inside) { return inside < 0.0 ? 0 : inside == 0.0 ? 1 : 2; }

}  // namespace

RollGeometry::RollGeometry(const Vehicle& v, double roll_rad)
    : roll_rad_(roll_rad),
      sin_roll_(std::sin(roll_rad)),
      cos_roll_(std::cos(roll_rad)),
      steer_axis_(nominal_steer_axis(v)) {
    // inside_sign reads δ only through its sign, and only at φ = 0.
    for (const double steer_sign : {1.0, -1.0, 0.0}) {
        const double inside = inside_sign(v, roll_rad, steer_sign);
        std::optional<RigidBody>& body = rear_body_[side_index(inside)];
        if (!body) body = rear_frame_body(v, inside);
    }
}

const RigidBody& RollGeometry::rear_body(double inside) const {
    const std::optional<RigidBody>& body = rear_body_[side_index(inside)];
    if (!body) throw std::logic_error("RollGeometry: a rider side this roll does not have");
    return *body;
}

std::optional<double> pitch_root(const Vehicle& v, double roll_rad, double steer_rad, double pitch_guess_rad) {
    const FixedParts fixed = fixed_parts(v, std::sin(roll_rad), std::cos(roll_rad), nominal_steer_axis(v), steer_rad);
    return pitch_root_of(v, fixed, pitch_guess_rad);
}

std::optional<Configuration> configure(const Vehicle& v, double roll_rad, double steer_rad,
                                       double pitch_guess_rad) {
    return configure(v, RollGeometry(v, roll_rad), steer_rad, pitch_guess_rad);
}

std::optional<Configuration> configure(const Vehicle& v, const RollGeometry& roll, double steer_rad,
                                       double pitch_guess_rad) {
    const double roll_rad = roll.roll_rad();
    const FixedParts fixed = fixed_parts(v, roll.sin_roll(), roll.cos_roll(), roll.steer_axis(), steer_rad);
    const std::optional<double> root = pitch_root_of(v, fixed, pitch_guess_rad);
    if (!root) return std::nullopt;
    const double pitch = *root;

    const Pose pose = pose_at(v, fixed, pitch);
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
    c.steer_axis = pose.rear_rotation * roll.steer_axis();
    c.rider_inside = inside_sign(v, roll_rad, steer_rad);
    if (v.rider && c.rider_inside != 0.0) c.rider_pose = v.rider->pose;
    const RigidBody& rear_body = roll.rear_body(c.rider_inside);
    c.rear_frame_mass_kg = rear_body.mass_kg;
    c.rear_frame_centre_m = c.rear_point(rear_body.centre_m);
    c.front_frame_centre_m = c.front_point(v.front_frame.centre_m);
    c.rear_frame_inertia_kgm2 = c.rear_rotation * rear_body.inertia_kgm2 * c.rear_rotation.transpose();
    c.front_frame_inertia_kgm2 =
        c.front_rotation * v.front_frame.inertia_kgm2 * c.front_rotation.transpose();
    c.centre_of_pressure_m = c.rear_point(v.aero.centre_of_pressure_m);
    c.mass_centre_roll_rad = mass_centre_roll(v, c);
    // MODEL.md §3 step 5: signed angle from rear to front heading about ẑ.
    c.kinematic_steer_rad =
        std::atan2(c.rear.heading.cross(c.front.heading).dot(kDown), c.rear.heading.dot(c.front.heading));
    return c;
}

}  // namespace steadyturn::vehicle
