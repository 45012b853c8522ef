// The rider as a posed body of its own, MODEL.md §11: the checks that section
// asks for (mirror symmetry with the pose mirrored, zero pose = merged body,
// the point-mass limit of the mass-centre roll), the §9 balances of a general
// asymmetric rear frame, and the pose's geometry.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "support/default_bike.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/point_solver.hpp"
#include "support/mirror.hpp"
#include "support/reference_vehicles.hpp"
#include "vehicle/configuration.hpp"
#include "vehicle/rider_pose.hpp"

namespace steadyturn {
namespace {

using solver::PointResult;
using solver::PointStatus;
using test::deg;

using test::default_bike;

// The published rBy3 makes mirrored points differ by ~1e-3 (MODEL.md §7);
// without it a mirror is exact to round-off.
vehicle::Vehicle without_rby3(vehicle::Vehicle v) {
    v.rear_wheel.tyre.magic.combined.rBy3 = 0.0;
    v.front_wheel.tyre.magic.combined.rBy3 = 0.0;
    return v;
}

// MODEL.md §9 balances of a solved point, by their own route; 1e-9 as the
// default bike's checks over its map (round-off of a direct solve is ~1e-12).
void expect_checks_pass(const PointResult& p) {
    EXPECT_LT(p.check_force_rel, 1e-9);
    EXPECT_LT(p.check_moment_rel, 1e-9);
    EXPECT_LT(p.check_power_rel, 1e-9);
    EXPECT_LT(std::abs(p.check_steer_torque_Nm), 1e-9);
}

const std::vector<std::pair<double, double>> kPoints_deg{{30.0, 2.0}, {45.0, 4.0}, {-20.0, -1.5}, {10.0, 0.5}};

// MODEL.md §11: "a rider block at zero pose gives the same results as the
// same masses merged into the rear frame (1e-12)". The two differ only in
// the order of the parallel-axis sums, a few ulps.
TEST(RiderPose, ZeroPoseEqualsTheMergedBody) {
    const vehicle::Vehicle with_rider = default_bike();
    ASSERT_TRUE(with_rider.rider.has_value());
    ASSERT_EQ(with_rider.rider->pose.lean_in_rad, 0.0);
    vehicle::Vehicle merged = with_rider;
    const std::array<vehicle::RigidBody, 2> parts{with_rider.rear_frame, with_rider.rider->body};
    merged.rear_frame = vehicle::combine(parts);
    merged.rider.reset();
    for (const auto& [roll, steer] : kPoints_deg) {
        const PointResult a = solver::solve_point(with_rider, deg(roll), deg(steer));
        const PointResult b = solver::solve_point(merged, deg(roll), deg(steer));
        ASSERT_EQ(a.status, PointStatus::solved);
        ASSERT_EQ(b.status, PointStatus::solved);
        auto same = [](double x, double y, const char* what) {
            EXPECT_NEAR(x, y, 1e-12 * std::max(std::abs(y), 1.0)) << what;
        };
        same(a.speed_mps, b.speed_mps, "speed");
        same(a.radius_m, b.radius_m, "radius");
        same(a.rear.load_N, b.rear.load_N, "N_r");
        same(a.front.load_N, b.front.load_N, "N_f");
        same(a.rear.lateral_force_N, b.rear.lateral_force_N, "F_r");
        same(a.front.lateral_force_N, b.front.lateral_force_N, "F_f");
        same(a.rear.slip_rad, b.rear.slip_rad, "λ_r");
        same(a.front.slip_rad, b.front.slip_rad, "λ_f");
        same(a.steer_torque_Nm, b.steer_torque_Nm, "τ");
        same(a.drive_torque_Nm, b.drive_torque_Nm, "T_d");
        same(a.mass_centre_roll_rad, b.mass_centre_roll_rad, "φ_G");
        same(a.lateral_acceleration_g, b.lateral_acceleration_g, "a_y");
    }
}

// MODEL.md §11 and §1: a left turn with the same pose (signed towards the
// inside) mirrors the right turn, to the round-off of a solve (1e-9, as the
// default bike's mirror test).
TEST(RiderPose, MirrorSymmetryWithThePoseMirrored) {
    vehicle::Vehicle v = without_rby3(default_bike());
    v.rider->pose = {deg(12.0), 0.1};
    for (const auto& [roll, steer] : kPoints_deg) {
        const PointResult right = solver::solve_point(v, deg(roll), deg(steer));
        const PointResult left = solver::solve_point(v, deg(-roll), deg(-steer));
        ASSERT_EQ(right.status, PointStatus::solved);
        ASSERT_EQ(left.status, PointStatus::solved);
        test::expect_mirrored(right, left, 1e-9);
        EXPECT_EQ(right.rider_inside, -left.rider_inside);
        expect_checks_pass(right);
        expect_checks_pass(left);
    }
}

// A general asymmetric rear frame (lateral mass-centre offset, I_xy, I_yz):
// the §9 balances hold, and its mirror image (y, I_xy, I_yz negated) in the
// mirrored turn gives the mirrored point.
TEST(RiderPose, AsymmetricRearFrameMirrorsAndBalances) {
    vehicle::Vehicle a = without_rby3(default_bike());
    a.rider.reset();
    a.rear_frame.centre_m.y() = 0.04;
    a.rear_frame.inertia_kgm2(0, 1) = a.rear_frame.inertia_kgm2(1, 0) = 0.8;
    a.rear_frame.inertia_kgm2(1, 2) = a.rear_frame.inertia_kgm2(2, 1) = -0.5;
    vehicle::Vehicle mirrored = a;
    mirrored.rear_frame.centre_m.y() = -0.04;
    mirrored.rear_frame.inertia_kgm2(0, 1) = mirrored.rear_frame.inertia_kgm2(1, 0) = -0.8;
    mirrored.rear_frame.inertia_kgm2(1, 2) = mirrored.rear_frame.inertia_kgm2(2, 1) = 0.5;
    for (const auto& [roll, steer] : kPoints_deg) {
        const PointResult p = solver::solve_point(a, deg(roll), deg(steer));
        const PointResult q = solver::solve_point(mirrored, deg(-roll), deg(-steer));
        ASSERT_EQ(p.status, PointStatus::solved);
        ASSERT_EQ(q.status, PointStatus::solved);
        test::expect_mirrored(p, q, 1e-9);
        expect_checks_pass(p);
        // The offset is felt: the symmetric bike at the same (φ, δ) differs.
        vehicle::Vehicle symmetric = a;
        symmetric.rear_frame = default_bike().rear_frame;
        EXPECT_GT(std::abs(solver::solve_point(symmetric, deg(roll), deg(steer)).speed_mps - p.speed_mps), 1e-3);
    }
}

// MODEL.md §11: X ↦ pivot + s d ŷ + Rx(s ℓ)(X − pivot). A rider straight
// above the pivot, leaning ℓ towards a right-hand inside, ends h sin ℓ to
// the right of the offset pivot and h cos ℓ above it; to the left mirrored.
TEST(RiderPose, PoseMovesTheRiderTowardsTheInside) {
    vehicle::Rider r;
    r.body = test::body(70.0, 0.5, -1.1, 4.0, 5.0, 2.0, 1.0);
    r.pivot_m = {0.5, 0.0, -0.8};
    r.pose = {deg(20.0), 0.15};
    const double h = 0.3;
    for (const double s : {1.0, -1.0}) {
        const vehicle::RigidBody posed = vehicle::posed_rider(r, s);
        EXPECT_NEAR(posed.centre_m.x(), 0.5, 1e-15);
        EXPECT_NEAR(posed.centre_m.y(), s * (0.15 + h * std::sin(deg(20.0))), 1e-15);
        EXPECT_NEAR(posed.centre_m.z(), -0.8 - h * std::cos(deg(20.0)), 1e-15);
        // The lean gives the products I_xy, I_yz of a tilted body; the trace stays.
        EXPECT_NEAR(posed.inertia_kgm2.trace(), r.body.inertia_kgm2.trace(), 1e-13);
        EXPECT_NE(posed.inertia_kgm2(0, 1), 0.0);
        EXPECT_NE(posed.inertia_kgm2(1, 2), 0.0);
    }
    EXPECT_EQ(vehicle::posed_rider(r, 0.0).centre_m, r.body.centre_m);  // straight running: no pose
}

// A RollGeometry formed once serves every steer of its roll with the rider
// posed to the side MODEL.md §11 gives there (s = sgn φ, at φ = 0 s = sgn δ,
// none at φ = δ = 0): the rear-frame body of each configuration is the one
// combined afresh from the posed rider. A side the roll does not have is
// refused.
TEST(RiderPose, RollGeometryPosesTheRiderToEachSteersSide) {
    vehicle::Vehicle v = default_bike();
    ASSERT_TRUE(v.rider.has_value());
    v.rider->pose = {deg(20.0), 0.15};
    for (const double roll : {deg(30.0), deg(-30.0), 0.0}) {
        const vehicle::RollGeometry geometry(v, roll);
        for (const double steer : {deg(2.0), deg(-2.0), 0.0}) {
            const auto c = vehicle::configure(v, geometry, steer);
            ASSERT_TRUE(c);
            const double inside = vehicle::inside_sign(v, roll, steer);
            EXPECT_EQ(c->rider_inside, inside);
            const vehicle::RigidBody body = vehicle::rear_frame_body(v, inside);
            EXPECT_EQ(c->rear_frame_centre_m, c->rear_point(body.centre_m)) << roll << " " << steer;
            EXPECT_EQ(c->rear_frame_inertia_kgm2, c->rear_rotation * body.inertia_kgm2 * c->rear_rotation.transpose());
        }
    }
    EXPECT_THROW(vehicle::RollGeometry(v, deg(30.0)).rear_body(-1.0), std::logic_error);
}

// Hanging off turns the bike tighter at the same bike roll and steer: the
// mass centre leans further in (φ_G grows) and so does the lateral
// acceleration (MODEL.md §11 "what the lateral acceleration follows").
TEST(RiderPose, HangingOffLeansTheMassCentreIn) {
    vehicle::Vehicle v = default_bike();
    const PointResult seated = solver::solve_point(v, deg(35.0), deg(3.0));
    v.rider->pose = {deg(15.0), 0.1};
    const PointResult hanging = solver::solve_point(v, deg(35.0), deg(3.0));
    ASSERT_EQ(seated.status, PointStatus::solved);
    ASSERT_EQ(hanging.status, PointStatus::solved);
    EXPECT_GT(hanging.mass_centre_roll_rad, seated.mass_centre_roll_rad + deg(2.0));
    EXPECT_GT(hanging.lateral_acceleration_g, seated.lateral_acceleration_g);
    EXPECT_NEAR(hanging.rider_lean_in_rad, deg(15.0), 1e-15);
    expect_checks_pass(hanging);
}

// MODEL.md §11 point-mass limit: all mass in the rider (posed off the bike's
// plane), thin rigid wheels, no aero: tan φ_G → V²/(g R) as R grows, the
// difference falling like 1/R (as φ does in MODEL.md §10's limit).
TEST(RiderPose, PointMassLimitOfTheMassCentreRoll) {
    vehicle::Vehicle v = test::point_mass_bike(0.6, 0.0);
    v.rear_frame = test::body(0.0, 0.6, -0.3, 0, 0, 0, 0);
    vehicle::Rider r;
    r.body = test::body(200.0, 0.6, -0.9, 0, 0, 0, 0);
    r.pivot_m = {0.6, 0.0, -0.4};
    r.pose = {deg(20.0), 0.05};
    v.rider = r;
    auto error_rad = [&](double steer_deg, double& radius) {
        const PointResult p = solver::solve_point(v, deg(30.0), deg(steer_deg));
        EXPECT_EQ(p.status, PointStatus::solved);
        EXPECT_GT(p.mass_centre_roll_rad - p.roll_rad, deg(5.0));  // the pose matters here
        radius = p.radius_m;
        return p.mass_centre_roll_rad - std::atan(p.speed_mps * p.speed_mps / (v.gravity_mps2 * p.radius_m));
    };
    double r1 = 0.0, r2 = 0.0;
    const double e1 = error_rad(2.0, r1);
    const double e2 = error_rad(0.2, r2);
    ASSERT_GT(r2, 8.0 * r1);
    // e ∝ 1/R: e·R the same at both radii to 5 % (the next term is 1/R²).
    EXPECT_NEAR(e1 * r1 / (e2 * r2), 1.0, 0.05);
    EXPECT_LT(std::abs(e2), deg(0.1));
}

// A trim's pose takes the side of its target turn (MODEL.md §11).
TEST(RiderPose, InsideFixedForAWholeSolve) {
    vehicle::Vehicle v = default_bike();
    v.rider->pose = {deg(10.0), 0.0};
    const vehicle::Vehicle left = vehicle::with_inside_fixed(v, -1.0);
    // At a right-hand roll the fixed left inside poses the rider to the left.
    const auto c = vehicle::configure(left, deg(5.0), deg(1.0));
    ASSERT_TRUE(c.has_value());
    EXPECT_EQ(c->rider_inside, -1.0);
    EXPECT_EQ(vehicle::inside_sign(v, 0.0, 0.0), 0.0);
    EXPECT_EQ(vehicle::inside_sign(v, 0.0, deg(-1.0)), -1.0);
}

}  // namespace
}  // namespace steadyturn
