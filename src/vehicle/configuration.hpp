#pragma once
// Configuration kinematics of MODEL.md §3: for a roll φ and steer δ, the pose
// of every body, the toroidal contact points, the cambers and the pitch μ that
// keeps both tyres on the road. Purely geometric: no speed, no forces.

#include <Eigen/Dense>
#include <array>
#include <optional>

#include "vehicle/vehicle.hpp"

namespace steadyturn::vehicle {

// Pose of one wheel in the world frame.
struct WheelPose {
    Eigen::Vector3d centre_m;    // W
    Eigen::Vector3d spin_axis;   // w, unit, points to the right
    Eigen::Vector3d contact_m;   // P, toroidal contact point on the road
    Eigen::Vector3d heading;     // c = unit(w × ẑ), on the road
    Eigen::Vector3d lateral;     // n = ẑ × c, on the road
    double camber_rad = 0.0;     // γ = asin(w·ẑ)
    double rolling_radius_m = 0.0;  // ρ = r − t + t cos γ, lever of S about w
};

struct Configuration {
    double roll_rad = 0.0;
    double steer_rad = 0.0;
    double pitch_rad = 0.0;            // μ, nose-up positive
    double kinematic_steer_rad = 0.0;  // Δ, rear heading to front heading on the road

    Eigen::Matrix3d rear_rotation;   // R_rear = Rx(φ) Ry(μ): world from nominal, rear frame
    Eigen::Matrix3d front_rotation;  // R_rear Rs(δ): world from nominal, front frame
    Eigen::Vector3d translation_m;   // T: puts the rear contact at the origin

    // The rear-frame body: rear frame plus the rider posed towards
    // `rider_inside` (MODEL.md §11, vehicle/rider_pose.hpp), in general
    // asymmetric (a 3-D centre, a full inertia matrix).
    double rider_inside = 0.0;  // s: +1 right, −1 left, 0 pose not applied
    RiderPose rider_pose;       // the pose applied: zero without a rider or with s = 0
    double rear_frame_mass_kg = 0.0;
    Eigen::Vector3d rear_frame_centre_m;
    Eigen::Vector3d front_frame_centre_m;
    Eigen::Matrix3d rear_frame_inertia_kgm2;   // about its mass centre, world axes
    Eigen::Matrix3d front_frame_inertia_kgm2;
    WheelPose rear;
    WheelPose front;

    Eigen::Vector3d steer_axis;          // s, unit, down and forward
    Eigen::Vector3d steer_axis_point_m;  // Q: the world position of A, a point of the axis
    Eigen::Vector3d steer_axis_point_nominal_m;  // A = (p + a, 0, 0)
    Eigen::Vector3d centre_of_pressure_m;
    // MODEL.md §11: φ_G = atan2(ℓ_G, h_G), ℓ_G the road-plane distance of the
    // total mass centre from the line through the two contacts (positive to
    // its right, looking forward), h_G its height above the road.
    double mass_centre_roll_rad = 0.0;

    // Maps a nominal point of the rear / front frame to the world.
    Eigen::Vector3d rear_point(const Eigen::Vector3d& nominal) const;
    Eigen::Vector3d front_point(const Eigen::Vector3d& nominal) const;
};

// Nominal steering-axis point A = (p + a, 0, 0) and direction s = (sin ε, 0, cos ε).
Eigen::Vector3d nominal_steer_axis_point(const Vehicle& v);
Eigen::Vector3d nominal_steer_axis(const Vehicle& v);

// What every configuration at one roll φ shares: φ's sine and cosine, the
// nominal steering axis, and the rear-frame body with the rider posed to
// each side MODEL.md §11 allows at that roll (inside_sign: one side unless
// φ = 0). A principal arc forms
// it once for all its configurations instead of at every one (the rider's
// pose and the combined body are 0.6 k of a configuration's 4.5 k
// instructions). Built from one vehicle, for configurations of that vehicle.
class RollGeometry {
public:
    RollGeometry(const Vehicle& v, double roll_rad);
    double roll_rad() const { return roll_rad_; }
    double sin_roll() const { return sin_roll_; }
    double cos_roll() const { return cos_roll_; }
    const Eigen::Vector3d& steer_axis() const { return steer_axis_; }  // nominal_steer_axis
    // The rear frame with the rider posed towards `inside`, one of the sides
    // inside_sign gives at this roll (std::logic_error otherwise).
    const RigidBody& rear_body(double inside) const;

private:
    double roll_rad_, sin_roll_, cos_roll_;
    Eigen::Vector3d steer_axis_;
    std::array<std::optional<RigidBody>, 3> rear_body_;  // s = −1, 0, +1 at s + 1
};

// The configuration at (φ, δ), with μ the root of P_f·ẑ = 0 nearest to
// `pitch_guess_rad` (0 unless warm-started). Empty when no root is found
// within the search range (status `no_pitch_root`).
std::optional<Configuration> configure(const Vehicle& v, double roll_rad, double steer_rad,
                                       double pitch_guess_rad = 0.0);
// The same at the roll of `roll`, formed from `v`: the same numbers bit for bit.
std::optional<Configuration> configure(const Vehicle& v, const RollGeometry& roll, double steer_rad,
                                       double pitch_guess_rad = 0.0);

// Only the pitch μ of that configuration (the same root from the same guess),
// for code that builds its own pose (the dynamics, dynamics/pose.hpp).
std::optional<double> pitch_root(const Vehicle& v, double roll_rad, double steer_rad,
                                 double pitch_guess_rad = 0.0);

}  // namespace steadyturn::vehicle
