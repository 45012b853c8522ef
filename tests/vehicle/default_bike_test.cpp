// Invariants of the default motorcycle with Magic Formula tyres: the
// independent balance checks of MODEL.md §9, mirror symmetry (MODEL.md §1),
// and the statuses of inputs without a steady turn (MODEL.md §6).

#include <gtest/gtest.h>

#include <cmath>

#include "support/default_bike.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/point_solver.hpp"
#include "support/mirror.hpp"
#include "support/reference_vehicles.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn {
namespace {

using solver::NoTurnReason;
using solver::PointResult;
using solver::PointStatus;
using test::deg;
using test::expect_mirrored;

using test::default_bike;

// 5 rolls × 4 steers = 20 points over roll 5–50°, steer 0.2–6°.
const std::vector<double> kRolls_deg{5.0, 15.0, 27.0, 38.0, 50.0};
const std::vector<double> kSteers_deg{0.2, 1.0, 3.0, 6.0};

// MODEL.md §9: a direct solve reaches ~1e-12 of the force, moment and power
// scales; 1e-9 leaves room for the conditioning at 50° roll.
TEST(DefaultBikeChecks, IndependentBalancesHoldOverTheMap) {
    const auto v = default_bike();
    int solved = 0;
    for (double roll : kRolls_deg) {
        for (double steer : kSteers_deg) {
            const PointResult p = solver::solve_point(v, deg(roll), deg(steer));
            if (p.status != PointStatus::solved) {
                ADD_FAILURE() << "roll " << roll << " steer " << steer << ": " << solver::to_string(p.reason);
                continue;
            }
            ++solved;
            EXPECT_LT(p.residual_norm, 1e-10);
            EXPECT_LT(p.check_force_rel, 1e-9) << roll << " " << steer;
            EXPECT_LT(p.check_moment_rel, 1e-9) << roll << " " << steer;
            EXPECT_LT(p.check_power_rel, 1e-9) << roll << " " << steer;
            // Steer torque scale: m g × trail ≈ 300 Nm; 1e-9 of it.
            EXPECT_LT(std::abs(p.check_steer_torque_Nm), 3e-7) << roll << " " << steer;
            // Iteration counts are bounds, not exact values.
            EXPECT_LE(p.iterations, 12);
            // Speed rises with roll at fixed steer is checked below; here
            // the turn is into the lean.
            EXPECT_GT(p.yaw_rate_radps, 0.0);
        }
    }
    EXPECT_EQ(solved, 20);
}

// Seed trends (MODEL.md §10): speed rises with roll at fixed steer, radius
// falls with steer at fixed roll.
TEST(DefaultBikeTrends, SpeedRisesWithRollRadiusFallsWithSteer) {
    const auto v = default_bike();
    for (double steer : {1.0, 3.0}) {
        double last = 0.0;
        for (double roll : {10.0, 20.0, 30.0, 40.0}) {
            const PointResult p = solver::solve_point(v, deg(roll), deg(steer));
            ASSERT_EQ(p.status, PointStatus::solved);
            EXPECT_GT(p.speed_mps, last);
            last = p.speed_mps;
        }
    }
    double last = 1e9;
    for (double steer : {1.0, 2.0, 4.0, 6.0}) {
        const PointResult p = solver::solve_point(v, deg(30.0), deg(steer));
        ASSERT_EQ(p.status, PointStatus::solved);
        EXPECT_LT(p.radius_m, last);
        last = p.radius_m;
    }
}

// MODEL.md §1 and §7: a left turn mirrors the right one, to ~1e-3 with the
// published rBy3 (its combined-slip loss is slightly asymmetric) and to
// round-off with rBy3 = 0.
TEST(DefaultBikeMirror, LeftTurnMirrorsRightTurn) {
    auto v = default_bike();
    auto symmetric = v;
    symmetric.rear_wheel.tyre.magic.combined.rBy3 = 0.0;
    symmetric.front_wheel.tyre.magic.combined.rBy3 = 0.0;
    for (double roll : {10.0, 30.0, 45.0}) {
        for (double steer : {0.5, 2.0, 5.0}) {
            const auto right = solver::solve_point(v, deg(roll), deg(steer));
            const auto left = solver::solve_point(v, deg(-roll), deg(-steer));
            ASSERT_EQ(right.status, PointStatus::solved);
            ASSERT_EQ(left.status, PointStatus::solved);
            expect_mirrored(right, left, 2e-3);
            const auto right_sym = solver::solve_point(symmetric, deg(roll), deg(steer));
            const auto left_sym = solver::solve_point(symmetric, deg(-roll), deg(-steer));
            ASSERT_EQ(right_sym.status, PointStatus::solved);
            // Round-off of a well-conditioned solve: 1e-9 relative.
            expect_mirrored(right_sym, left_sym, 1e-9);
        }
    }
}

// MODEL.md §6: with rigid wheels (the Whipple limit, no camber force)
// countersteer needs Ω² ≤ 0: the linear steady turn of Meijaard et al. 2007,
// V² = g K₀ φ ... has the sign of δ/φ (MODEL.md §10).
TEST(DefaultBikeNoTurn, CountersteerHasNoSteadyTurn) {
    const auto p = solver::solve_point(test::benchmark_bicycle(), deg(30.0), deg(-5.0));
    EXPECT_EQ(p.status, PointStatus::no_steady_turn);
    EXPECT_EQ(p.reason, NoTurnReason::omega_squared_nonpositive);
    EXPECT_TRUE(std::isnan(p.speed_mps));
    EXPECT_TRUE(std::isnan(p.steer_torque_Nm));
    EXPECT_FALSE(std::isnan(p.kinematic_steer_rad));  // geometry is always given
}

// A countersteered turn held by camber force: out of the rigid guess's
// reach (it needs Ω² ≤ 0 there), found on the principal arc, and a true
// equilibrium by the §9 checks.
TEST(DefaultBikeCountersteer, CamberForceHoldsACountersteeredTurn) {
    const auto v = default_bike();
    const auto p = solver::solve_point(v, deg(40.0), deg(-1.0));
    ASSERT_EQ(p.status, PointStatus::solved);
    EXPECT_GT(p.yaw_rate_radps, 0.0);  // still a right turn, into the lean
    EXPECT_LT(p.check_force_rel, 1e-9);
    EXPECT_LT(p.check_moment_rel, 1e-9);
    EXPECT_LT(p.check_power_rel, 1e-9);
}

// 62° needs |F/N| ≈ tan 62° ≈ 1.9, beyond the tyres' grip (D_y ≤ 1.3 F_z).
TEST(DefaultBikeNoTurn, RollBeyondGripSaturatesATyre) {
    const auto p = solver::solve_point(default_bike(), deg(62.0), deg(2.0));
    EXPECT_EQ(p.status, PointStatus::no_steady_turn);
    EXPECT_TRUE(p.reason == NoTurnReason::tyre_saturated_rear || p.reason == NoTurnReason::tyre_saturated_front)
        << solver::to_string(p.reason);
    EXPECT_TRUE(std::isnan(p.speed_mps));
    EXPECT_TRUE(std::isnan(p.rear.load_N));
}

// MODEL.md §6: zero steer with slipping tyres is a steady turn (camber force
// holds it), the principal arc's crossing of δ = 0.
TEST(DefaultBikeZeroSteer, CamberForceHoldsAZeroSteerTurn) {
    const auto p = solver::solve_point(default_bike(), deg(30.0), 0.0);
    ASSERT_EQ(p.status, PointStatus::solved);
    EXPECT_GT(p.speed_mps, 0.0);
    EXPECT_LT(p.check_moment_rel, 1e-9);
}

// A warm start from a neighbour reaches the same point as the rigid start.
TEST(DefaultBikeWarmStart, SameSolutionFromANeighbour) {
    const auto v = default_bike();
    const auto neighbour = solver::solve_point(v, deg(30.0), deg(2.0));
    const auto cold = solver::solve_point(v, deg(31.0), deg(2.2));
    const auto warm = solver::solve_point(v, deg(31.0), deg(2.2), {}, &neighbour.solution);
    ASSERT_EQ(warm.status, PointStatus::solved);
    EXPECT_NEAR(warm.speed_mps / cold.speed_mps - 1.0, 0.0, 1e-12);
    EXPECT_NEAR(warm.steer_torque_Nm / cold.steer_torque_Nm - 1.0, 0.0, 1e-10);
}

}  // namespace
}  // namespace steadyturn

namespace steadyturn {
namespace {

// MODEL.md §3 step 4 on toroidal tyres: Newton's method on the contact
// height with its envelope-theorem slope (vehicle/configuration.cpp) finds
// one root from every guess a command gives it: 0 (`point`), a pitch a few
// degrees off, and a neighbouring turn's pitch 1e-10 rad off (continuation).
// Each root holds P_f·ẑ to the search's 1e-14 m, and they agree to 1e-13 rad
// (the height's round-off over its slope, about a wheelbase).
TEST(DefaultBikePitchRoot, OneRootFromEveryGuess) {
    const auto v = test::default_bike();
    for (const double roll : {-40.0, 5.0, 30.0, 57.0}) {
        for (const double steer : {-3.0, 0.0, 1.0, 8.0, 30.0}) {
            const std::optional<double> root = vehicle::pitch_root(v, deg(roll), deg(steer), 0.0);
            ASSERT_TRUE(root.has_value()) << roll << " " << steer;
            const auto c = vehicle::configure(v, deg(roll), deg(steer), *root);
            ASSERT_TRUE(c.has_value());
            EXPECT_EQ(c->pitch_rad, *root);  // a root is its own guess's answer
            EXPECT_NEAR(c->front.contact_m.z(), 0.0, 1e-14) << roll << " " << steer;
            for (const double guess : {*root - 0.05, *root + 0.05, *root - 1e-10, *root + 1e-10}) {
                const std::optional<double> again = vehicle::pitch_root(v, deg(roll), deg(steer), guess);
                ASSERT_TRUE(again.has_value()) << roll << " " << steer << " from " << guess;
                EXPECT_NEAR(*again, *root, 1e-13) << roll << " " << steer << " from " << guess;
            }
        }
    }
}

}  // namespace
}  // namespace steadyturn
