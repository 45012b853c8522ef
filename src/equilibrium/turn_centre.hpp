#pragma once
// The turn centre of MODEL.md §4 and the speed of the rear contact about it.
// The velocity at each contact is its heading turned by −λ, so C is where
// the road-plane normals to those velocities meet; V = |Ω| R with R the road
// distance from C to the rear contact. Shared by the dynamics of a state
// (equilibrium/dynamics.hpp) and the speed points of the principal arc
// (solver/speed_newton.hpp), which differentiate V.

#include <Eigen/Dense>
#include <array>

#include "tyre/scalar_ops.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::equilibrium {

template <class T>
struct TurnCentre {
    bool exists = false;  // false: the normals are parallel (straight running, rigid tyres at δ = 0)
    Eigen::Matrix<T, 3, 1> centre_m = Eigen::Matrix<T, 3, 1>::Zero();  // C, on the road
    double yaw_sign = 1.0;  // Ω̂: the sense that makes the rear contact roll forwards
};

template <class T>
TurnCentre<T> turn_centre(const vehicle::Configuration& c, const T& slip_rear_rad, const T& slip_front_rad) {
    using std::cos;
    using std::sin;
    using Vec3 = Eigen::Matrix<T, 3, 1>;
    auto cross2 = [](const Vec3& a, const Vec3& b) { return a.x() * b.y() - a.y() * b.x(); };
    const std::array<const vehicle::WheelPose*, 2> pose{&c.rear, &c.front};
    const std::array<T, 2> slip{slip_rear_rad, slip_front_rad};
    std::array<Vec3, 2> normal;
    for (int i = 0; i < 2; ++i) {
        normal[i] = pose[i]->lateral.template cast<T>() * cos(slip[i]) +
                    pose[i]->heading.template cast<T>() * sin(slip[i]);
    }
    TurnCentre<T> out;
    const T det = cross2(normal[0], normal[1]);
    if (tyre::value_of(det) == 0.0) return out;  // parallel: no turn centre
    const Vec3 gap = (c.front.contact_m - c.rear.contact_m).template cast<T>();
    const T alpha = cross2(gap, normal[1]) / det;  // C = P_r + α m_r
    out.exists = true;
    out.centre_m = c.rear.contact_m.template cast<T>() + alpha * normal[0];
    out.centre_m.z() = T(0.0);
    out.yaw_sign = tyre::sgn(alpha);
    return out;
}

// V = √Ω² · |(P_r − C)_h| (MODEL.md §4), as the reported speed_mps is
// computed; Ω² ≤ 0 gives 0.
template <class T>
T rear_contact_speed(const vehicle::Configuration& c, const T& omega_squared, const TurnCentre<T>& centre) {
    using std::max;
    using std::sqrt;
    const Eigen::Matrix<T, 2, 1> to_rear = (c.rear.contact_m.template cast<T>() - centre.centre_m).template head<2>();
    const T rate = tyre::value_of(omega_squared) > 0.0 ? T(sqrt(omega_squared)) : T(0.0);
    return rate * to_rear.norm();
}

}  // namespace steadyturn::equilibrium
