#pragma once
// Steady-turn motion and loads of the four bodies for a trial state x:
// MODEL.md §4 (turn centre, velocities, spins, momentum rates) and §5 (external
// loads). The residual (§6), the steer and drive torques and the reported
// quantities are all assembled from this one evaluation.
//
// Sign of Ω: the unknown is Ω². Velocities are written for the unit yaw rate
// Ω̂ = ±1 whose sense makes the rear contact roll forwards; the actual ones are
// √Ω² times those, and every inertial and aerodynamic load is Ω² times its
// unit-rate value, so x may pass through Ω² < 0 (MODEL.md §4).

#include <array>
#include <cmath>

#include "tyre/scalar_ops.hpp"
#include "equilibrium/turn_centre.hpp"
#include "equilibrium/tyre_law_derivatives.hpp"
#include "equilibrium/unknowns.hpp"
#include "tyre/tyre_model.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::equilibrium {

using tyre::value_of;

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// A load on a body: a force through a point plus a free moment.
template <class T>
struct Wrench {
    Vec3<T> force = Vec3<T>::Zero();
    Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
    Vec3<T> moment = Vec3<T>::Zero();
};

enum Body : int { kRearFrame = 0, kFrontFrame, kRearWheel, kFrontWheel, kBodyCount };
enum WheelIndex : int { kRear = 0, kFront = 1 };

template <class T>
struct BodyDynamics {
    double mass_kg = 0.0;
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
    Vec3<T> inertial_force = Vec3<T>::Zero();  // m a_G
    Vec3<T> momentum_rate = Vec3<T>::Zero();   // dH/dt about the mass centre
    // External loads: gravity, then aerodynamics (rear frame) or the tyre (wheels).
    std::array<Wrench<T>, 2> loads;
    int load_count = 0;
};

template <class T>
struct WheelDynamics {
    T contact_speed_unit;  // û(P)·c: rolling speed per unit |Ω|
    T spin_unit;           // ω̂_s: spin per unit |Ω| (negative rolling forwards)
    Vec3<T> omega_unit;    // ω̂_w = Ω̂ ẑ + ω̂_s w
    T slip_rad, load_N, lateral_N, longitudinal_N, kappa;
    tyre::TyreForces<T> law;  // the tyre model at (λ, γ, N, κ); zero for rigid tyres
    T aligning_Nm;            // M_z acting on the wheel
};

template <class T>
struct Dynamics {
    bool has_turn_centre = false;
    Vec3<T> turn_centre_m = Vec3<T>::Zero();  // C, on the road
    double yaw_sign = 1.0;                    // Ω̂
    T omega_squared;
    std::array<BodyDynamics<T>, kBodyCount> bodies;
    std::array<WheelDynamics<T>, 2> wheels;
};

namespace detail {

template <class T>
Vec3<T> cast(const Eigen::Vector3d& v) {
    return v.template cast<T>();
}

inline const Eigen::Vector3d& down() {
    static const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    return z;
}

// Momentum rate of an axisymmetric wheel, per Ω²: Ω̂ ẑ × Ĥ with
// Ĥ = I_d (ω̂ − (ω̂·w) w) + I_s (ω̂·w) w (MODEL.md §4).
template <class T>
Vec3<T> wheel_momentum_rate_unit(const vehicle::Wheel& wheel, const Eigen::Vector3d& w,
                                 const Vec3<T>& omega_unit, double yaw_sign) {
    const Vec3<T> axis = cast<T>(w);
    const T spin_component = omega_unit.dot(axis);
    const Vec3<T> h = wheel.diametral_inertia_kgm2 * (omega_unit - spin_component * axis) +
                      wheel.spin_inertia_kgm2 * spin_component * axis;
    return (yaw_sign * cast<T>(down())).cross(h);
}

}  // namespace detail

// Evaluates motion and loads at state x. `rigid_laws` replaces every tyre law
// by λ = κ = 0 (used for the rigid-tyre first guess); it changes nothing here
// but the tyre law outputs, which are then zero.
template <class T>
Dynamics<T> evaluate_dynamics(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                              const StateVector<T>& x, bool rigid_laws) {
    using detail::cast;
    Dynamics<T> d;
    d.omega_squared = x[kOmegaSquared];
    const Vec3<T> z = cast<T>(detail::down());

    const std::array<const vehicle::WheelPose*, 2> pose{&c.rear, &c.front};
    const std::array<const vehicle::Wheel*, 2> wheel{&v.rear_wheel, &v.front_wheel};
    const std::array<T, 2> slip{x[kSlipRear], x[kSlipFront]};

    // MODEL.md §4: C, where the road-plane normals to the contact velocities meet.
    const TurnCentre<T> centre = turn_centre(c, slip[kRear], slip[kFront]);
    if (!centre.exists) return d;
    d.has_turn_centre = true;
    d.turn_centre_m = centre.centre_m;
    d.yaw_sign = centre.yaw_sign;
    const Vec3<T> yaw_unit = d.yaw_sign * z;
    auto unit_velocity = [&](const Eigen::Vector3d& point) -> Vec3<T> {
        return yaw_unit.cross(cast<T>(point) - d.turn_centre_m);
    };
    auto horizontal = [](Vec3<T> r) {
        r.z() = T(0.0);
        return r;
    };

    // Gravity at each mass centre (MODEL.md §5) and the inertial terms
    // m a_G = −m Ω² (G − C)_h, dH/dt = Ω ẑ × H (MODEL.md §4).
    auto start_body = [&](BodyDynamics<T>& b, double mass, const Eigen::Vector3d& centre) {
        b.mass_kg = mass;
        b.centre_m = centre;
        b.inertial_force = -mass * d.omega_squared * horizontal(cast<T>(centre) - d.turn_centre_m);
        b.loads[0].force = cast<T>(mass * v.gravity_mps2 * detail::down());
        b.loads[0].point_m = centre;
        b.load_count = 1;
    };
    auto& rear_frame = d.bodies[kRearFrame];
    start_body(rear_frame, c.rear_frame_mass_kg, c.rear_frame_centre_m);
    rear_frame.momentum_rate =
        d.omega_squared * z.cross(c.rear_frame_inertia_kgm2.template cast<T>() * z);
    auto& front_frame = d.bodies[kFrontFrame];
    start_body(front_frame, v.front_frame.mass_kg, c.front_frame_centre_m);
    front_frame.momentum_rate =
        d.omega_squared * z.cross(c.front_frame_inertia_kgm2.template cast<T>() * z);

    // Aerodynamics at the centre of pressure, still air (MODEL.md §5).
    {
        const Vec3<T> u = unit_velocity(c.centre_of_pressure_m);
        const T u_norm = u.norm();
        const double half_rho = 0.5 * v.aero.air_density_kgpm3;
        Wrench<T>& aero = rear_frame.loads[rear_frame.load_count++];
        aero.point_m = c.centre_of_pressure_m;
        aero.force = d.omega_squared * (-half_rho * v.aero.drag_area_m2 * u_norm * u -
                                        half_rho * v.aero.lift_area_m2 * u_norm * u_norm * z);
    }

    const std::array<int, 2> body_of{kRearWheel, kFrontWheel};
    const std::array<int, 2> load_index{kLoadRear, kLoadFront};
    const std::array<int, 2> lateral_index{kLateralRear, kLateralFront};
    const std::array<int, 2> longitudinal_index{kLongitudinalRear, kLongitudinalFront};
    const std::array<int, 2> kappa_index{kKappaRear, kKappaFront};
    for (int i = 0; i < 2; ++i) {
        const vehicle::WheelPose& p = *pose[i];
        WheelDynamics<T>& wd = d.wheels[i];
        wd.slip_rad = slip[i];
        wd.load_N = x[load_index[i]];
        wd.lateral_N = x[lateral_index[i]];
        wd.longitudinal_N = x[longitudinal_index[i]];
        wd.kappa = x[kappa_index[i]];

        // MODEL.md §4: κ = −(v_material·c)/|v(P)·c|, so ω_s = −(κ|v·c| + v·c)/ρ.
        wd.contact_speed_unit = unit_velocity(p.contact_m).dot(cast<T>(p.heading));
        wd.spin_unit = -(wd.kappa * tyre::abs_of(wd.contact_speed_unit) + wd.contact_speed_unit) / p.rolling_radius_m;
        wd.omega_unit = yaw_unit + wd.spin_unit * cast<T>(p.spin_axis);

        const tyre::Tyre& law = wheel[i]->tyre;
        if (rigid_laws || law.kind == tyre::TyreModelKind::rigid) {
            wd.law = tyre::TyreForces<T>{T(0.0), T(0.0), T(0.0)};
        } else {
            wd.law = tyre_law(law, wd.slip_rad, p.camber_rad, wd.load_N, wd.kappa);
        }
        wd.aligning_Nm = wd.law.Mz_Nm;

        BodyDynamics<T>& b = d.bodies[body_of[i]];
        start_body(b, wheel[i]->mass_kg, p.centre_m);
        b.momentum_rate = d.omega_squared *
            detail::wheel_momentum_rate_unit(*wheel[i], p.spin_axis, wd.omega_unit, d.yaw_sign);
        // MODEL.md §5: S c + F n − N ẑ at P; M_z about ẑ; rolling resistance
        // −f_w N ρ sgn(ω_s) w opposing the spin.
        Wrench<T>& tyre_load = b.loads[b.load_count++];
        tyre_load.point_m = p.contact_m;
        tyre_load.force = wd.longitudinal_N * cast<T>(p.heading) + wd.lateral_N * cast<T>(p.lateral) -
                          wd.load_N * z;
        tyre_load.moment = wd.aligning_Nm * z -
                           (wheel[i]->rolling_resistance * p.rolling_radius_m * tyre::sgn(wd.spin_unit)) *
                               wd.load_N * cast<T>(p.spin_axis);
    }
    return d;
}

// Σ external moments about `point` minus the momentum terms
// Σ [(G − point) × m a_G + dH/dt], over the bodies in `which`.
template <class T, std::size_t N>
Vec3<T> moment_imbalance(const Dynamics<T>& d, const std::array<int, N>& which,
                         const Eigen::Vector3d& point) {
    Vec3<T> m = Vec3<T>::Zero();
    for (int index : which) {
        const BodyDynamics<T>& b = d.bodies[index];
        for (int k = 0; k < b.load_count; ++k) {
            const Wrench<T>& w = b.loads[k];
            m += detail::cast<T>(w.point_m - point).cross(w.force) + w.moment;
        }
        m -= detail::cast<T>(b.centre_m - point).cross(b.inertial_force) + b.momentum_rate;
    }
    return m;
}

template <class T, std::size_t N>
Vec3<T> force_imbalance(const Dynamics<T>& d, const std::array<int, N>& which) {
    Vec3<T> f = Vec3<T>::Zero();
    for (int index : which) {
        const BodyDynamics<T>& b = d.bodies[index];
        for (int k = 0; k < b.load_count; ++k) f += b.loads[k].force;
        f -= b.inertial_force;
    }
    return f;
}

inline constexpr std::array<int, 4> kAllBodies{kRearFrame, kFrontFrame, kRearWheel, kFrontWheel};
inline constexpr std::array<int, 2> kFrontAssembly{kFrontFrame, kFrontWheel};
inline constexpr std::array<int, 2> kRearAssembly{kRearFrame, kRearWheel};

}  // namespace steadyturn::equilibrium
