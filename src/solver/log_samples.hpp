#pragma once
// A logged run as the model reads it: samples in time order, SI and radians,
// signed in the world frame of MODEL.md §1 (roll and steer positive in a
// right-hand turn). The optional channels are empty when the log has none.
// io/log_reader.hpp fills it from a file.

#include <cstddef>
#include <vector>

namespace steadyturn::solver {

struct LogSamples {
    std::vector<double> time_s;     // non-decreasing
    std::vector<double> speed_mps;  // taken as the rear contact's speed V
    std::vector<double> roll_rad;
    std::vector<double> steer_rad;
    // Optional: turn radius, yaw rate, horizontal lateral acceleration.
    std::vector<double> radius_m;
    std::vector<double> yaw_rate_radps;
    std::vector<double> lateral_acceleration_mps2;

    std::size_t size() const { return time_s.size(); }
};

}  // namespace steadyturn::solver
