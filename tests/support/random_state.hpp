#pragma once
// A general, non-steady state of the dynamic model (MODEL.md §12) drawn at
// random, for checks that hold at every state, not only at steady turns:
// roll ±0.6 rad, steer ±0.06 rad, roll and steer rates ±2 rad/s, forward
// speed 8–28 m/s with the wheels spinning within 2 % of rolling, small
// sideways speed, yaw rate and lagged slips.

#include <random>

#include "dynamics/equations_of_motion.hpp"
#include "dynamics/state.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::test {

inline dynamics::StateVector random_state(const dynamics::Model& m, const vehicle::Vehicle& v, std::mt19937& random) {
    using namespace dynamics;
    std::uniform_real_distribution<double> angle(-0.6, 0.6), rate(-2.0, 2.0), unit(-1.0, 1.0);
    StateVector x(m.layout.size);
    auto put = [&](Component c, double value) {
        if (m.layout.has(c)) x[m.layout.at(c)] = value;
    };
    const double forward_mps = 8.0 + 10.0 * (unit(random) + 1.0);
    put(kRoll, angle(random));
    put(kSteer, 0.1 * angle(random));
    put(kRollRateState, rate(random));
    put(kSteerRateState, rate(random));
    put(kForwardState, forward_mps);
    put(kSidewaysState, 0.5 * unit(random));
    put(kYawRateState, 0.5 * unit(random));
    put(kRearSpinState, -forward_mps / v.rear_wheel.tyre.geometry.outer_radius_m * (1.0 + 0.02 * unit(random)));
    put(kFrontSpinState, -forward_mps / v.front_wheel.tyre.geometry.outer_radius_m * (1.0 + 0.02 * unit(random)));
    put(kRearLag, 0.02 * unit(random));
    put(kFrontLag, 0.02 * unit(random));
    return x;
}

}  // namespace steadyturn::test
