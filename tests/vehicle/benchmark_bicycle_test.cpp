// Published benchmarks of the vehicle model on the Meijaard et al. 2007
// benchmark bicycle with rigid thin wheels (MODEL.md §10).

#include <gtest/gtest.h>

#include <cmath>

#include "solver/point_solver.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn {
namespace {

using solver::PointStatus;
using testing::benchmark_bicycle;
using testing::deg;

// MODEL.md §10, "Large angles on the benchmark bicycle": values of an
// independent implementation of the same model, to 1e-8 relative (they are
// given to 10 significant figures).
TEST(BenchmarkBicycleLargeAngles, Roll30Steer2) {
    const auto p = solver::solve_point(benchmark_bicycle(), deg(30.0), deg(2.0));
    ASSERT_EQ(p.status, PointStatus::solved);
    EXPECT_NEAR(p.speed_mps / 12.31134151 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.radius_m / 26.59675077 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.steer_torque_Nm / 0.7328562782 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.rear.load_N / 608.8119622 - 1.0, 0.0, 1e-8);
}

TEST(BenchmarkBicycleLargeAngles, Roll10Steer10) {
    const auto p = solver::solve_point(benchmark_bicycle(), deg(10.0), deg(10.0));
    ASSERT_EQ(p.status, PointStatus::solved);
    EXPECT_NEAR(p.speed_mps / 3.28753588 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.radius_m / 5.992047353 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.steer_torque_Nm / -0.6304137004 - 1.0, 0.0, 1e-8);
    EXPECT_NEAR(p.pitch_rad * 180.0 / M_PI / -0.1379771163 - 1.0, 0.0, 1e-8);
}

}  // namespace
}  // namespace steadyturn
