#pragma once
// `sweep --set PARAMETER=VALUES`: one parameter (io/vehicle_variant.hpp) and
// the values it takes, a list x1,x2,... or a range a:b:step
// (io/grid_spec.hpp). Several --set make a full factorial, the first --set
// varying slowest.

#include <string_view>
#include <vector>

#include "io/vehicle_variant.hpp"

namespace steadyturn::io {

struct SweepAxis {
    Parameter parameter;
    std::vector<double> values;
};

// "front.LKYC=0.9,1.0,1.1", "bike.geometry.trail_m=0.09:0.12:0.01".
// Throws InputError naming `option`.
SweepAxis parse_sweep_axis(std::string_view text, std::string_view option);

// Every combination of one value per axis; one combination (no
// assignments) when there are no axes.
std::vector<std::vector<Assignment>> full_factorial(const std::vector<SweepAxis>& axes);

}  // namespace steadyturn::io
