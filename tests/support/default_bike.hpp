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

}  // namespace steadyturn::test
