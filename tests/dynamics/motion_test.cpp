// The partial velocities of the dynamic model (dynamics/motion.hpp) are the
// velocities at each unit speed: partial_velocities fills five of the nine
// without the general formula, which must give the same vectors.

#include <gtest/gtest.h>

#include <string>

#include "dynamics/motion.hpp"
#include "support/default_bike.hpp"
#include "vehicle/rider_pose.hpp"

namespace steadyturn::dynamics {
namespace {

// At poses of the default bike over roll and steer (rider posed inside),
// every slot of every unit speed agrees with velocities() to 1e-15 of the
// slot's largest entry (exactly, but for the signs of zeros).
TEST(PartialVelocities, AreTheVelocitiesAtUnitSpeeds) {
    const vehicle::Vehicle v = test::default_bike();
    int poses = 0;
    for (const double roll : {-0.8, -0.3, 0.0, 0.4, 0.9}) {
        for (const double steer : {-0.3, 0.0, 0.05, 0.4}) {
            const vehicle::RigidBody rear_frame = vehicle::rear_frame_body(v, roll >= 0.0 ? 1.0 : -1.0);
            const std::optional<Pose<double>> p = pose_at<double>(v, rear_frame, roll, steer, 0.0);
            ASSERT_TRUE(p) << roll << ", " << steer;
            const PartialVelocities<double> partials = partial_velocities(*p);
            for (int k = 0; k < kSpeedCount; ++k) {
                const Velocities<double> direct = velocities<double>(*p, Speeds<double>::Unit(k));
                for (int i = 0; i < kVelocityCount; ++i) {
                    const double size = std::max(1.0, direct[i].cwiseAbs().maxCoeff());
                    EXPECT_LE((partials[k][i] - direct[i]).cwiseAbs().maxCoeff(), 1e-15 * size)
                        << "roll " << roll << ", steer " << steer << ", speed " << k << ", slot " << i;
                }
            }
            ++poses;
        }
    }
    EXPECT_EQ(poses, 20);
}

}  // namespace
}  // namespace steadyturn::dynamics
