// Trim (solver/trim.hpp) inverts the point solver: trimming to the speed and
// radius (or speed and roll, radius and roll) of a solved point returns its
// roll and steer; the target is met to the trim tolerance; a target beyond
// the tyres' grip is a status, not an exception.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <tuple>

#include "io/tyre_loader.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/arc_point.hpp"
#include "solver/point_solver.hpp"
#include "solver/trim.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"
#include "support/shipped_tyres.hpp"

namespace steadyturn {
namespace {

using solver::TrimStatus;
using solver::TrimTarget;

const vehicle::Vehicle& default_bike() {
    static const vehicle::Vehicle v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    return v;
}

// The brief's inversion tolerance. The trim meets V and R to 1e-10 relative
// (and in practice to round-off, after the polish step); the map (φ, δ) ↦
// (V, R) has a Jacobian of order one (V, R change by tens of percent per
// radian), so the angles land within ~1e-10 rad, well inside 1e-8.
constexpr double kAngleTolerance_rad = 1e-8;
// MODEL.md-style tolerance of the outer Newton on relative errors.
constexpr double kTrimTolerance_rel = 1e-10;

struct Case {
    double roll_deg, steer_deg;
};

class TrimInvertsPoint : public ::testing::TestWithParam<Case> {
protected:
    void SetUp() override {
        p = solver::solve_point(default_bike(), test::deg(GetParam().roll_deg), test::deg(GetParam().steer_deg));
        ASSERT_EQ(p.status, solver::PointStatus::solved);
    }
    solver::PointResult p;
};

TEST_P(TrimInvertsPoint, SpeedAndRadiusGiveBackRollAndSteer) {
    const Case c = GetParam();
    TrimTarget target;
    target.speed_mps = p.speed_mps;
    target.radius_m = p.radius_m;
    target.left = c.roll_deg < 0.0;
    const auto t = solver::trim(default_bike(), target);
    ASSERT_EQ(t.status, TrimStatus::trimmed) << t.reason;
    EXPECT_NEAR(t.point.roll_rad, p.roll_rad, kAngleTolerance_rad);
    EXPECT_NEAR(t.point.steer_rad, p.steer_rad, kAngleTolerance_rad);
    EXPECT_LT(std::abs(t.speed_error_rel), kTrimTolerance_rel);
    EXPECT_LT(std::abs(t.radius_error_rel), kTrimTolerance_rel);
}

TEST_P(TrimInvertsPoint, RollAndSpeedOrRadiusGiveBackSteer) {
    TrimTarget by_speed;
    by_speed.roll_rad = p.roll_rad;
    by_speed.speed_mps = p.speed_mps;
    TrimTarget by_radius;
    by_radius.roll_rad = p.roll_rad;
    by_radius.radius_m = p.radius_m;
    for (const TrimTarget& target : {by_speed, by_radius}) {
        const auto t = solver::trim(default_bike(), target);
        ASSERT_EQ(t.status, TrimStatus::trimmed) << t.reason;
        EXPECT_EQ(t.point.roll_rad, p.roll_rad);
        EXPECT_NEAR(t.point.steer_rad, p.steer_rad, kAngleTolerance_rad);
    }
}

// Gentle, seed-like, hard and left-hand turns of the default bike.
INSTANTIATE_TEST_SUITE_P(DefaultBike, TrimInvertsPoint,
                         ::testing::Values(Case{10.0, 3.0}, Case{25.0, 2.0}, Case{35.0, 3.0}, Case{50.0, 1.0},
                                           Case{-30.0, -2.5}));

TEST(Trim, SeedPointsAAndBAreTrimmed) {
    // Seed 001 Figures 16-18: A = 40 km/h on 30 m, B = 60 km/h on 40 m.
    for (const auto& [speed_kmh, radius_m] : {std::pair{40.0, 30.0}, std::pair{60.0, 40.0}}) {
        TrimTarget target;
        target.speed_mps = speed_kmh / 3.6;
        target.radius_m = radius_m;
        const auto t = solver::trim(default_bike(), target);
        ASSERT_EQ(t.status, TrimStatus::trimmed) << t.reason;
        EXPECT_GT(t.point.roll_rad, 0.0);
        EXPECT_GT(t.point.steer_rad, 0.0);
        // Iteration counts are upper bounds (STYLE.md): Newton from the
        // point-mass guess needs about six.
        EXPECT_LE(t.iterations, 12);
    }
}

TEST(Trim, BeyondTheGripIsNoTrimWithThePointsReason) {
    // 100 km/h on 20 m needs 3.9 g; the Sharp 2004 tyres give about 1.25 g
    // (the default bike saturates its rear tyre near 58 deg of roll).
    TrimTarget target;
    target.speed_mps = 100.0 / 3.6;
    target.radius_m = 20.0;
    const auto t = solver::trim(default_bike(), target);
    EXPECT_EQ(t.status, TrimStatus::no_trim);
    EXPECT_EQ(t.reason, "tyre_saturated_rear");
    EXPECT_EQ(t.point.status, solver::PointStatus::no_steady_turn);
}

TEST(Trim, RefusesAnIllPosedTarget) {
    TrimTarget three;
    three.speed_mps = 10.0;
    three.radius_m = 20.0;
    three.roll_rad = 0.3;
    EXPECT_THROW(solver::trim(default_bike(), three), std::invalid_argument);
    TrimTarget upright;
    upright.speed_mps = 10.0;
    upright.roll_rad = 0.0;
    EXPECT_THROW(solver::trim(default_bike(), upright), std::invalid_argument);
}

}  // namespace
}  // namespace steadyturn

namespace steadyturn {
namespace {

// Speed + radius returns the smallest |φ| with a turn of `point` of that
// speed and radius (issue 8 item 1), also past an arc's speed maximum: with
// the Sharp 160/70 on both wheels the turn of 52°/−3° lies past its arc's
// speed maximum (the arc reaches 344.7 km/h at −2.17° and comes back down
// through the turn's 317.8 km/h); before, the trim fell back to Newton on
// (φ, δ) and returned 52.9°/−1.45°, a turn with the same speed and radius at
// a larger roll. The reference is the point itself: no roll below 52° has
// such a turn (at every 2° of the scan the first crossing's radius is above
// R*, checked again here at 1° steps from 44° to 51°, and the turn past the
// maximum is above R* up to 50.1°). 1e-9: the trim meets V and R to 1e-10.
TEST(Trim, SmallestRollAlsoPastTheArcsSpeedMaximum) {
    vehicle::Vehicle v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    const tyre::Tyre t = io::load_tyre_file(test::source_path(test::kTyre16070File));
    v.rear_wheel.tyre = t;
    v.front_wheel.tyre = t;
    const solver::PointResult p = solver::solve_point(v, test::deg(52.0), test::deg(-3.0));
    ASSERT_EQ(p.status, solver::PointStatus::solved);
    TrimTarget target;
    target.speed_mps = p.speed_mps;
    target.radius_m = p.radius_m;
    const solver::TrimResult trimmed = solver::trim(v, target);
    ASSERT_EQ(trimmed.status, TrimStatus::trimmed) << trimmed.reason;
    EXPECT_NEAR(trimmed.point.roll_rad, test::deg(52.0), 1e-9);
    EXPECT_NEAR(trimmed.point.steer_rad, test::deg(-3.0), 1e-9);
    const solver::PointResult back = solver::solve_point(v, trimmed.point.roll_rad, trimmed.point.steer_rad);
    ASSERT_EQ(back.status, solver::PointStatus::solved);
    EXPECT_NEAR(back.speed_mps / p.speed_mps - 1.0, 0.0, 1e-9);
    EXPECT_NEAR(back.radius_m / p.radius_m - 1.0, 0.0, 1e-9);
    for (double roll_deg = 44.0; roll_deg <= 51.0; roll_deg += 1.0) {
        solver::PrincipalArc arc(v, test::deg(roll_deg));
        const solver::PointResult first = solver::solve_speed_on_arc(v, arc, p.speed_mps, {});
        ASSERT_EQ(first.status, solver::PointStatus::solved) << roll_deg;
        EXPECT_GT(first.radius_m, p.radius_m) << roll_deg;
    }
}

}  // namespace
}  // namespace steadyturn

namespace steadyturn {
namespace {

// Gentle right-hand turns, at less than 1° of roll: Newton on (φ, δ), which
// closes the scan's bracket, can step across upright onto the mirror turn
// (the same V and R at −φ, −δ on a symmetric bike); that is not the trim of a
// right-hand target. The trim stays on the target's side: φ > 0, and `point`
// gives its V and R back (1e-9, as the cross-command test). References: the
// trims before the Newton closure (regula falsi in φ), 0.6776° and 0.7919°.
TEST(Trim, GentleTurnsStayOnTheTargetsSide) {
    for (const auto& [speed_kmh, radius_m, roll_deg] :
         {std::tuple{20.0, 300.0, 0.677630021372904}, std::tuple{35.0, 800.0, 0.791899564495036}}) {
        TrimTarget target;
        target.speed_mps = speed_kmh / 3.6;
        target.radius_m = radius_m;
        const auto t = solver::trim(default_bike(), target);
        ASSERT_EQ(t.status, TrimStatus::trimmed) << t.reason;
        EXPECT_NEAR(t.point.roll_rad, test::deg(roll_deg), 1e-9) << speed_kmh << " km/h on " << radius_m << " m";
        const solver::PointResult back = solver::solve_point(default_bike(), t.point.roll_rad, t.point.steer_rad);
        ASSERT_EQ(back.status, solver::PointStatus::solved);
        EXPECT_NEAR(back.speed_mps / target.speed_mps.value() - 1.0, 0.0, 1e-9);
        EXPECT_NEAR(back.radius_m / radius_m - 1.0, 0.0, 1e-9);
    }
}

}  // namespace
}  // namespace steadyturn
