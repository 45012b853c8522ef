// The relative-equilibrium check of MODEL.md §12 at every solved point of
// the default map (roll 5:40:0.5, steer 1:6:0.05) of the default motorcycle
// and of the benchmark bicycle: the dynamic equations, derived by their own
// code, hold each steady turn to 1e-9 (dimensionless ‖ẋ‖; both codes solve
// to ~1e-13, so 1e-9 leaves room for conditioning at the map's edges).

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <utility>
#include <cstdio>
#include <vector>

#include "dynamics/pose.hpp"
#include "dynamics/relative_equilibrium.hpp"
#include "solver/arc_point.hpp"
#include "vehicle/rider_pose.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/map_solver.hpp"
#include "support/default_bike.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn::solver {
namespace {

MapGrid default_grid() {
    MapGrid g;
    for (int i = 0; i <= 70; ++i) g.roll_rad.push_back(test::deg(5.0 + 0.5 * i));
    for (int j = 0; j <= 100; ++j) g.steer_rad.push_back(test::deg(1.0 + 0.05 * j));
    return g;
}

void expect_every_solved_point_holds(const vehicle::Vehicle& v, const char* name) {
    const std::vector<PointResult> points = solve_map(v, default_grid());
    int solved = 0;
    double worst = 0.0;
    for (const PointResult& p : points) {
        if (p.status != PointStatus::solved) continue;
        ++solved;
        ASSERT_TRUE(std::isfinite(p.check_relative_equilibrium));
        worst = std::max(worst, p.check_relative_equilibrium);
        EXPECT_LT(p.check_relative_equilibrium, 1e-9)
            << name << ": roll " << p.roll_rad << " steer " << p.steer_rad;
    }
    std::printf("[ relative equilibrium ] %s: %d solved points, largest check %.3e\n", name, solved, worst);
    EXPECT_GT(solved, 1000);
}

TEST(RelativeEquilibrium, EverySolvedPointOfTheDefaultMap) {
    expect_every_solved_point_holds(io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle,
                                    "default motorcycle");
}

TEST(RelativeEquilibrium, EverySolvedPointOfTheBenchmarkMap) {
    expect_every_solved_point_holds(test::benchmark_bicycle(), "benchmark bicycle");
}

// The check's pose is §3's configuration (MODEL.md §12 lets the dynamics
// share it): dynamics::pose_of(configuration) is the pose the dynamics' own
// route pose_at forms at that pitch, to 1e-15 in every field, at rolls
// −50…45° (φ = 0 included, both rider sides) and steers −3…6° with a posed
// rider; and the check given the configuration a map point was solved in
// is, bit for bit, the check that forms it from the point's roll, steer and
// pitch (as `point` and `trim` do).
TEST(RelativeEquilibrium, PoseIsTheConfigurationsToRoundOff) {
    vehicle::Vehicle v = test::default_bike();
    ASSERT_TRUE(v.rider.has_value());
    v.rider->pose = {test::deg(20.0), 0.15};
    int poses = 0;
    for (const double roll_deg : {-50.0, -20.0, 0.0, 10.0, 45.0}) {
        for (const double steer_deg : {-3.0, 0.0, 1.0, 6.0}) {
            const auto c = vehicle::configure(v, test::deg(roll_deg), test::deg(steer_deg));
            ASSERT_TRUE(c);
            const auto own = dynamics::pose_at<double>(v, vehicle::rear_frame_body(v, c->rider_inside), c->roll_rad,
                                                       c->steer_rad, c->pitch_rad);
            ASSERT_TRUE(own);
            const dynamics::Pose<double> shared = dynamics::pose_of(v, *c);
            double worst = std::abs(own->pitch - shared.pitch);
            auto apart = [&](const auto& a, const auto& b) { worst = std::max(worst, (a - b).cwiseAbs().maxCoeff()); };
            apart(own->rear_rotation, shared.rear_rotation);
            apart(own->front_rotation, shared.front_rotation);
            apart(own->pitch_axis, shared.pitch_axis);
            apart(own->steer_axis, shared.steer_axis);
            apart(own->steer_point, shared.steer_point);
            apart(own->rear_frame_centre, shared.rear_frame_centre);
            apart(own->front_frame_centre, shared.front_frame_centre);
            apart(own->centre_of_pressure, shared.centre_of_pressure);
            apart(own->rear_frame_inertia, shared.rear_frame_inertia);
            apart(own->front_frame_inertia, shared.front_frame_inertia);
            for (const auto& [a, b] : {std::pair{&own->rear, &shared.rear}, std::pair{&own->front, &shared.front}}) {
                apart(a->centre, b->centre);
                apart(a->axis, b->axis);
                apart(a->down, b->down);
                apart(a->contact, b->contact);
                apart(a->heading, b->heading);
                apart(a->lateral, b->lateral);
                worst = std::max(
                    {worst, std::abs(a->camber - b->camber), std::abs(a->rolling_radius - b->rolling_radius)});
            }
            EXPECT_LT(worst, 1e-15) << roll_deg << " deg, steer " << steer_deg;
            ++poses;
        }
    }
    EXPECT_EQ(poses, 20);
}

TEST(RelativeEquilibrium, CheckWithTheSolvedConfigurationIsTheCheckWithout) {
    const vehicle::Vehicle v = test::default_bike();
    int points = 0;
    for (const double roll_deg : {10.0, 30.0, 50.0}) {
        PrincipalArc arc(v, test::deg(roll_deg));
        for (int j = 0; j <= 20; ++j) {
            SolvedConfiguration configuration;
            PointOptions options;
            options.relative_equilibrium_check = false;
            const PointResult p =
                solve_steer_on_arc(v, arc, test::deg(1.0 + 0.25 * j), options, nullptr, nullptr, &configuration);
            if (p.status != PointStatus::solved) continue;
            ASSERT_TRUE(configuration) << roll_deg << " " << j;
            const double given = dynamics::relative_equilibrium_check(v, p, nullptr, &*configuration);
            const double formed = dynamics::relative_equilibrium_check(v, p);
            EXPECT_EQ(std::bit_cast<std::uint64_t>(given), std::bit_cast<std::uint64_t>(formed))
                << roll_deg << " " << j;
            EXPECT_LT(given, 1e-9);
            ++points;
        }
    }
    EXPECT_GT(points, 50);
}

// The map rows' check (dynamics::CheckChord): the load Jacobian of one
// check is the chord of the next checks' load solves.
namespace chord {

std::vector<PointResult> row_at(const vehicle::Vehicle& v, double roll_deg) {
    MapGrid g;
    g.roll_rad = {test::deg(roll_deg)};
    for (int j = 0; j <= 100; ++j) g.steer_rad.push_back(test::deg(1.0 + 0.05 * j));
    return solve_map(v, g);
}

// Away from an equilibrium (the steer torque held 1 N·m off the turn's, so
// that ẋ is of order 0.1 and the load solve must iterate) the chord's loads
// converge to the fresh Jacobian's: the same check to 1e-9 relative, along
// rows at low, middle and high roll, with the chord used for most points.
TEST(RelativeEquilibriumChord, GivesTheFreshJacobiansCheckAwayFromEquilibrium) {
    const vehicle::Vehicle v = test::default_bike();
    for (const double roll_deg : {10.0, 30.0, 50.0}) {
        dynamics::CheckChord c;
        int points = 0;
        for (PointResult p : row_at(v, roll_deg)) {
            if (p.status != PointStatus::solved) continue;
            ++points;
            p.steer_torque_Nm += 1.0;
            const double fresh = dynamics::relative_equilibrium_check(v, p);
            const double on_chord = dynamics::relative_equilibrium_check(v, p, &c);
            ASSERT_GT(fresh, 1e-3) << "the perturbed point is not an equilibrium";
            EXPECT_NEAR(on_chord / fresh, 1.0, 1e-9) << roll_deg << " deg, steer " << p.steer_rad;
        }
        EXPECT_GT(points, 90) << roll_deg;
        EXPECT_LT(c.fresh_jacobians(), points / 5) << roll_deg << ": the chord was hardly used";
    }
}

// At the map's own equilibria the chord's check is round-off like the
// fresh one: below the 1e-9 of MODEL.md §12 at every point.
TEST(RelativeEquilibriumChord, HoldsEveryPointOfAMapRow) {
    const vehicle::Vehicle v = test::default_bike();
    for (const double roll_deg : {10.0, 30.0, 50.0}) {
        dynamics::CheckChord c;
        for (const PointResult& p : row_at(v, roll_deg)) {
            if (p.status != PointStatus::solved) continue;
            EXPECT_LT(dynamics::relative_equilibrium_check(v, p, &c), 1e-9) << roll_deg << " " << p.steer_rad;
        }
    }
}

// The chord is used only near the point it was formed at: within 0.5° of
// steer, a speed factor e^±0.1, the same roll and rider side.
TEST(RelativeEquilibriumChord, CoversOnlyNearbyPointsOfTheSameRoll) {
    const vehicle::Vehicle v = test::default_bike();
    const std::vector<PointResult> row = row_at(v, 30.0);
    const PointResult& p = row[50];
    ASSERT_EQ(p.status, PointStatus::solved);
    dynamics::CheckChord c;
    EXPECT_FALSE(c.covers(p)) << "an empty chord covers nothing";
    dynamics::relative_equilibrium_check(v, p, &c);
    EXPECT_EQ(c.fresh_jacobians(), 1);
    EXPECT_TRUE(c.covers(p));
    auto moved = [&](double steer_deg, double speed_factor, double roll_deg) {
        PointResult q = p;
        q.steer_rad += test::deg(steer_deg);
        q.speed_mps *= speed_factor;
        q.roll_rad += test::deg(roll_deg);
        return c.covers(q);
    };
    EXPECT_TRUE(moved(0.45, 1.0, 0.0));
    EXPECT_TRUE(moved(-0.45, 1.0, 0.0));
    EXPECT_FALSE(moved(0.55, 1.0, 0.0));
    EXPECT_TRUE(moved(0.0, std::exp(0.095), 0.0));
    EXPECT_FALSE(moved(0.0, std::exp(-0.105), 0.0));
    EXPECT_FALSE(moved(0.0, 1.0, 1e-6));
    PointResult other_side = p;
    other_side.rider_inside = -p.rider_inside + (p.rider_inside == 0.0 ? 1.0 : 0.0);
    EXPECT_FALSE(c.covers(other_side));
}

// A chord that does not contract (here the benchmark bicycle's Jacobian,
// whose masses are a third of the motorcycle's, at the same roll) is given
// up: the check is then the fresh Jacobian's, bit for bit.
TEST(RelativeEquilibriumChord, FallsBackToAFreshJacobianWhenTheChordDoesNotContract) {
    const vehicle::Vehicle v = test::default_bike();
    const vehicle::Vehicle bicycle = test::benchmark_bicycle();
    const std::vector<PointResult> row = row_at(v, 30.0);
    const std::vector<PointResult> bicycle_row = row_at(bicycle, 30.0);
    const PointResult& p = row[50];
    const PointResult& b = bicycle_row[50];
    ASSERT_EQ(p.status, PointStatus::solved);
    ASSERT_EQ(b.status, PointStatus::solved);
    dynamics::CheckChord foreign(1e9, 1e9);  // spans that cover every point of the roll
    dynamics::relative_equilibrium_check(bicycle, b, &foreign);
    ASSERT_EQ(foreign.fresh_jacobians(), 1);
    PointResult off = p;
    off.steer_torque_Nm += 1.0;
    const double fresh = dynamics::relative_equilibrium_check(v, off);
    const double on_chord = dynamics::relative_equilibrium_check(v, off, &foreign);
    EXPECT_EQ(foreign.fresh_jacobians(), 2) << "the foreign chord was kept";
    EXPECT_EQ(on_chord, fresh);
}

}  // namespace chord

}  // namespace
}  // namespace steadyturn::solver
