// Analytic limits of the vehicle model (MODEL.md §10): exact kinematic
// closed forms, the point-mass and thick-tyre limits, and the lossless rigid
// bike's zero longitudinal forces (MODEL.md §6).

#include <gtest/gtest.h>

#include <cmath>

#include "solver/point_solver.hpp"
#include "support/reference_vehicles.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn {
namespace {

using solver::PointStatus;
using test::benchmark_bicycle;
using test::deg;
using test::point_mass_bike;

// MODEL.md §10 (Cossalter): with ε′ = ε + μ,
// tan Δ = sin δ cos ε′ / (cos φ cos δ − sin φ sin ε′ sin δ),
// γ_f = asin(cos φ sin ε′ sin δ + sin φ cos δ); exact at any angle for thin
// wheels, so to 1e-12 (a few hundred ulps of the trigonometry).
TEST(KinematicClosedForms, KinematicSteerAndFrontCamberAtLargeAngles) {
    const auto v = benchmark_bicycle();
    for (double roll_deg : {-50.0, -20.0, 0.0, 10.0, 35.0, 55.0}) {
        for (double steer_deg : {-30.0, -5.0, 1.0, 10.0, 40.0}) {
            const auto c = vehicle::configure(v, deg(roll_deg), deg(steer_deg));
            ASSERT_TRUE(c.has_value());
            const double phi = deg(roll_deg), delta = deg(steer_deg);
            const double eps = v.caster_rad + c->pitch_rad;
            const double delta_k = std::atan2(std::sin(delta) * std::cos(eps),
                                              std::cos(phi) * std::cos(delta) -
                                                  std::sin(phi) * std::sin(eps) * std::sin(delta));
            const double camber = std::asin(std::cos(phi) * std::sin(eps) * std::sin(delta) +
                                            std::sin(phi) * std::cos(delta));
            EXPECT_NEAR(c->kinematic_steer_rad, delta_k, 1e-12) << roll_deg << " " << steer_deg;
            EXPECT_NEAR(c->front.camber_rad, camber, 1e-12) << roll_deg << " " << steer_deg;
            EXPECT_NEAR(c->rear.camber_rad, phi, 1e-12);
            EXPECT_NEAR(c->front.contact_m.z(), 0.0, 1e-13);  // the pitch root
            EXPECT_NEAR(c->rear.contact_m.norm(), 0.0, 1e-13);
        }
    }
}

// Upright, zero steer, the nominal geometry is recovered: zero pitch, the
// front contact a wheelbase ahead.
TEST(KinematicClosedForms, NominalConfiguration) {
    const auto v = benchmark_bicycle();
    const auto c = vehicle::configure(v, 0.0, 0.0);
    ASSERT_TRUE(c.has_value());
    EXPECT_NEAR(c->pitch_rad, 0.0, 1e-15);
    EXPECT_NEAR(c->front.contact_m.x(), v.wheelbase_m, 1e-15);
    // The steering axis passes through the road a trail ahead of the contact.
    const Eigen::Vector3d s = c->steer_axis;
    const Eigen::Vector3d q = c->steer_axis_point_m;
    EXPECT_NEAR(q.x() - c->front.contact_m.x(), v.trail_m, 1e-15);
    EXPECT_NEAR(s.x(), std::sin(v.caster_rad), 1e-15);
}

// Resultant of gravity and the mass's inertial force, moment about the line
// through the contacts.
double moment_about_contact_line(const vehicle::Vehicle& v, const solver::PointResult& p) {
    const auto c = vehicle::configure(v, p.roll_rad, p.steer_rad);
    const Eigen::Vector3d centre(p.turn_centre_x_m, p.turn_centre_y_m, 0.0);
    Eigen::Vector3d r = c->rear_frame_centre_m - centre;
    r.z() = 0.0;
    const double m = v.rear_frame.mass_kg;
    const Eigen::Vector3d resultant =
        m * v.gravity_mps2 * Eigen::Vector3d::UnitZ() + m * p.yaw_rate_radps * p.yaw_rate_radps * r;
    const Eigen::Vector3d line = (c->front.contact_m - c->rear.contact_m).normalized();
    return (c->rear_frame_centre_m - c->rear.contact_m).cross(resultant).dot(line) /
           (resultant.norm() * (c->rear_frame_centre_m - c->rear.contact_m).norm());
}

// MODEL.md §10 point-mass limit: the resultant passes exactly through the
// contact line, thin and thick tyres alike (to round-off: 1e-12).
TEST(PointMassLimit, ResultantThroughContactLine) {
    for (double crown : {0.0, 0.08}) {
        const auto v = point_mass_bike(0.6, crown);
        for (auto [roll, steer] : {std::pair{30.0, 2.0}, std::pair{45.0, 0.5}, std::pair{10.0, 8.0}}) {
            const auto p = solver::solve_point(v, deg(roll), deg(steer));
            ASSERT_EQ(p.status, PointStatus::solved);
            EXPECT_NEAR(moment_about_contact_line(v, p), 0.0, 1e-12) << crown << " " << roll;
        }
    }
}

// MODEL.md §10: tan φ → V²/(g R) as R grows, the difference falling like 1/R.
// The thick-tyre version (Cossalter): φ = φ_i + asin(t sin φ_i / (h − t)).
double lean_error_rad(const vehicle::Vehicle& v, double height_m, double crown_m, double roll,
                      double steer, double* radius) {
    const auto p = solver::solve_point(v, roll, steer);
    EXPECT_EQ(p.status, PointStatus::solved);
    const double ideal = std::atan(p.speed_mps * p.speed_mps / (v.gravity_mps2 * p.radius_m));
    const double predicted = ideal + std::asin(crown_m * std::sin(ideal) / (height_m - crown_m));
    *radius = p.radius_m;
    return roll - predicted;
}

TEST(PointMassLimit, LeanTendsToSteadyTurnFormulaLikeOneOverRadius) {
    const double h = 0.6;
    for (double crown : {0.0, 0.08}) {
        const auto v = point_mass_bike(h, crown);
        double r1 = 0, r2 = 0;
        const double e1 = lean_error_rad(v, h, crown, deg(30.0), deg(2.0), &r1);
        const double e2 = lean_error_rad(v, h, crown, deg(30.0), deg(0.2), &r2);
        ASSERT_GT(r2, 8.0 * r1);
        // e ∝ 1/R: e·R the same at both radii to 5 % (the next term is 1/R²).
        EXPECT_NEAR(e1 * r1 / (e2 * r2), 1.0, 0.05) << "crown " << crown;
        EXPECT_LT(std::abs(e2), deg(0.1));
    }
}

// MODEL.md §6: lossless (no aero, no rolling resistance) rigid tyres carry
// no longitudinal force.
TEST(LosslessRigid, ZeroLongitudinalForces) {
    const auto v = benchmark_bicycle();
    for (auto [roll, steer] : {std::pair{30.0, 2.0}, std::pair{10.0, 10.0}, std::pair{-25.0, -3.0}}) {
        const auto p = solver::solve_point(v, deg(roll), deg(steer));
        ASSERT_EQ(p.status, PointStatus::solved);
        const double weight = v.total_mass_kg() * v.gravity_mps2;
        EXPECT_NEAR(p.rear.longitudinal_force_N / weight, 0.0, 1e-12);
        EXPECT_NEAR(p.front.longitudinal_force_N / weight, 0.0, 1e-12);
        EXPECT_NEAR(p.drive_torque_Nm / (weight * v.wheelbase_m), 0.0, 1e-12);
        EXPECT_EQ(p.rear.slip_rad, 0.0);
        EXPECT_EQ(p.front.slip_rad, 0.0);
    }
}

// Straight running and an upright bike at zero steer: no turn.
TEST(Status, StraightRunningHasNoSteadyTurn) {
    const auto p = solver::solve_point(benchmark_bicycle(), 0.0, 0.0);
    EXPECT_EQ(p.status, PointStatus::no_steady_turn);
    EXPECT_EQ(p.reason, solver::NoTurnReason::straight_running);
    EXPECT_TRUE(std::isnan(p.speed_mps));
}

TEST(Status, RigidZeroSteerHasNoTurnCentre) {
    const auto p = solver::solve_point(benchmark_bicycle(), deg(20.0), 0.0);
    EXPECT_EQ(p.status, PointStatus::no_steady_turn);
    EXPECT_EQ(p.reason, solver::NoTurnReason::no_turn_centre);
    EXPECT_TRUE(std::isnan(p.radius_m));
}

}  // namespace
}  // namespace steadyturn
