#include "vehicle/rider_pose.hpp"

#include <array>

namespace steadyturn::vehicle {

double inside_sign(const Vehicle& v, double roll_rad, double steer_rad) {
    switch (v.rider_inside) {
        case InsideSide::right: return 1.0;
        case InsideSide::left: return -1.0;
        case InsideSide::from_point: break;
    }
    // MODEL.md §11: s = sgn φ, s = sgn δ at φ = 0; no pose at φ = δ = 0.
    if (roll_rad != 0.0) return roll_rad > 0.0 ? 1.0 : -1.0;
    if (steer_rad != 0.0) return steer_rad > 0.0 ? 1.0 : -1.0;
    return 0.0;
}

Vehicle with_inside_fixed(const Vehicle& v, double sense) {
    Vehicle out = v;
    out.rider_inside = sense > 0.0 ? InsideSide::right : InsideSide::left;
    return out;
}

Vehicle with_rider_merged(const Vehicle& v, double inside) {
    Vehicle out = v;
    if (!v.rider) return out;
    out.rear_frame = rear_frame_body(v, inside);
    out.rider.reset();
    return out;
}

RigidBody posed_rider(const Rider& rider, double inside) {
    RigidBody posed = rider.body;
    if (inside == 0.0) return posed;
    const Eigen::Matrix3d lean =
        Eigen::AngleAxisd(inside * rider.pose.lean_in_rad, Eigen::Vector3d::UnitX()).toRotationMatrix();
    // MODEL.md §11: X ↦ pivot + s d ŷ + Rx(s ℓ) (X − pivot).
    posed.centre_m = rider.pivot_m + inside * rider.pose.offset_in_m * Eigen::Vector3d::UnitY() +
                     lean * (rider.body.centre_m - rider.pivot_m);
    posed.inertia_kgm2 = lean * rider.body.inertia_kgm2 * lean.transpose();
    return posed;
}

RigidBody rear_frame_body(const Vehicle& v, double inside) {
    if (!v.rider) return v.rear_frame;
    const std::array<RigidBody, 2> parts{v.rear_frame, posed_rider(*v.rider, inside)};
    return combine(parts);
}

}  // namespace steadyturn::vehicle
