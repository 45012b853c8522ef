#pragma once
// The shipped default motorcycle with its tyres, as `steadyturn` loads it
// when no --bike is given.

#include "io/vehicle_loader.hpp"
#include "support/files.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::test {

inline vehicle::Vehicle default_bike() {
    return io::load_vehicle_file(source_path("params/sport-touring-650.yaml")).vehicle;
}

// The default motorcycle on linear tyres with lag (MODEL.md §7): the
// dynamics tests' second case, where the loads enter linearly.
inline vehicle::Vehicle default_bike_on_linear_tyres() {
    vehicle::Vehicle v = default_bike();
    for (vehicle::Wheel* w : {&v.rear_wheel, &v.front_wheel}) {
        w->tyre.kind = tyre::TyreModelKind::linear;
        w->tyre.linear = {};
        w->tyre.linear.slip_stiffness_per_rad = 12.0;
        w->tyre.linear.camber_stiffness_per_rad = 1.1;
        w->tyre.linear.kappa_stiffness = 15.0;
        w->tyre.linear.pneumatic_trail_m = 0.03;
        w->tyre.linear.twisting_m_per_rad = 0.01;
        w->tyre.linear.relaxation_length_m = 0.2;
    }
    return v;
}

}  // namespace steadyturn::test
