#pragma once
// Vehicles built in code for the analytic-limit and benchmark tests, so those
// tests do not depend on the parameter-file loader (which has its own tests).

#include <numbers>

#include "vehicle/vehicle.hpp"

namespace steadyturn::test {

inline vehicle::RigidBody body(double mass, double x, double z, double Ixx, double Iyy, double Izz,
                               double Ixz) {
    vehicle::RigidBody b;
    b.mass_kg = mass;
    b.centre_m = {x, 0.0, z};
    b.inertia_kgm2 << Ixx, 0.0, Ixz, 0.0, Iyy, 0.0, Ixz, 0.0, Izz;
    return b;
}

inline tyre::Tyre rigid_tyre(double radius_m, double crown_m = 0.0) {
    tyre::Tyre t;
    t.name = "rigid";
    t.kind = tyre::TyreModelKind::rigid;
    t.geometry = {radius_m, crown_m};
    return t;
}

// Meijaard, Papadopoulos, Ruina & Schwab 2007, Proc. R. Soc. A 463:1955–1982,
// Table 1, as restated in MODEL.md §10 (x forward, z down, rear contact origin).
inline vehicle::Vehicle benchmark_bicycle() {
    vehicle::Vehicle v;
    v.name = "Meijaard 2007 benchmark bicycle";
    v.gravity_mps2 = 9.81;
    v.wheelbase_m = 1.02;
    v.trail_m = 0.08;
    v.caster_rad = std::numbers::pi / 10.0;
    v.rear_wheel = {2.0, 0.12, 0.0603, 0.0, rigid_tyre(0.3)};
    v.front_wheel = {3.0, 0.28, 0.1405, 0.0, rigid_tyre(0.35)};
    v.rear_frame = body(85.0, 0.3, -0.9, 9.2, 11.0, 2.8, 2.4);
    v.front_frame = body(4.0, 0.9, -0.7, 0.05892, 0.06, 0.00708, -0.00756);
    return v;
}

// MODEL.md §10 point-mass limit: all mass in one point of the rear frame at
// height h above the road, massless wheels without inertia, no aero.
inline vehicle::Vehicle point_mass_bike(double height_m, double crown_m) {
    vehicle::Vehicle v;
    v.name = "point mass";
    v.gravity_mps2 = 9.81;
    v.wheelbase_m = 1.4;
    v.trail_m = 0.1;
    v.caster_rad = 25.0 * std::numbers::pi / 180.0;
    const double r = 0.3;
    v.rear_wheel = {0.0, 0.0, 0.0, 0.0, rigid_tyre(r, crown_m)};
    v.front_wheel = {0.0, 0.0, 0.0, 0.0, rigid_tyre(r, crown_m)};
    v.rear_frame = body(200.0, 0.6, -height_m, 0, 0, 0, 0);
    v.front_frame = body(0.0, 1.2, -0.6, 0, 0, 0, 0);
    return v;
}

inline double deg(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace steadyturn::test
