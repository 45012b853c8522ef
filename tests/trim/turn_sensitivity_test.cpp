// The trim's shortcuts against the slow routes they replace:
//  - the implicit derivatives of V and R (solver/turn_sensitivity.hpp)
//    against central differences over whole `point` solves, the outer
//    Jacobian the trim used to take;
//  - a speed point that traces the low-speed side of its arc only as far as
//    it needs (ArcOptions::speed_low_side_as_needed) is the same point, bit
//    for bit, as one that traces that side to its end.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "solver/arc_point.hpp"
#include "solver/point_solver.hpp"
#include "solver/principal_arc.hpp"
#include "solver/turn_sensitivity.hpp"
#include "support/default_bike.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn {
namespace {

using solver::PointResult;
using solver::PointStatus;
using test::deg;

struct Angles {
    double roll_deg, steer_deg;
};

// Central differences of `point` over ±h: O(h²) truncation (~1e-9 relative
// at 1e-5 rad, the curvature of V and R in the angles being of order one per
// radian) and ~1e-13/h ≈ 1e-8 from the solves' polish (‖r‖ < 1e-13). The
// implicit derivative carries ~1e-8 of its own forward differences, so
// 1e-6 of the matrix's size separates a right derivative from a wrong one
// (a wrong term is of order one).
constexpr double kStep_rad = 1e-5;
constexpr double kTolerance_rel = 1e-6;

TEST(TurnSensitivity, MatchesDifferencesOfPointSolves) {
    const vehicle::Vehicle v = test::default_bike();
    // Gentle, seed-like, hard, countersteered and left-hand turns.
    for (const Angles a : {Angles{10.0, 3.0}, Angles{26.0, 1.9}, Angles{45.0, 0.5}, Angles{50.0, -1.0},
                           Angles{-30.0, -2.5}}) {
        const double roll = deg(a.roll_deg), steer = deg(a.steer_deg);
        const PointResult p = solver::solve_point(v, roll, steer);
        ASSERT_EQ(p.status, PointStatus::solved) << a.roll_deg << " " << a.steer_deg;
        const auto s = solver::turn_sensitivity(v, roll, steer, p.pitch_rad, p.solution);
        ASSERT_TRUE(s.has_value());
        EXPECT_NEAR(s->speed_mps / p.speed_mps - 1.0, 0.0, 1e-15);
        EXPECT_NEAR(s->radius_m / p.radius_m - 1.0, 0.0, 1e-15);
        Eigen::Matrix2d differences;
        Eigen::Matrix<double, equilibrium::kSize, 2> dx;
        for (int k = 0; k < 2; ++k) {
            const double dr = k == 0 ? kStep_rad : 0.0, ds = k == 1 ? kStep_rad : 0.0;
            const PointResult plus = solver::solve_point(v, roll + dr, steer + ds);
            const PointResult minus = solver::solve_point(v, roll - dr, steer - ds);
            ASSERT_EQ(plus.status, PointStatus::solved);
            ASSERT_EQ(minus.status, PointStatus::solved);
            differences(0, k) = (plus.speed_mps - minus.speed_mps) / (2.0 * kStep_rad);
            differences(1, k) = (plus.radius_m - minus.radius_m) / (2.0 * kStep_rad);
            dx.col(k) = (plus.solution - minus.solution) / (2.0 * kStep_rad);
        }
        // Rows in their own units: V in m/s, R in m.
        for (int row = 0; row < 2; ++row) {
            const double size = differences.row(row).norm();
            EXPECT_LT((s->d_speed_radius.row(row) - differences.row(row)).norm(), kTolerance_rel * size)
                << a.roll_deg << " " << a.steer_deg << " row " << row << "\n"
                << s->d_speed_radius << "\n"
                << differences;
        }
        // dx/da, each unknown against its own size (the predictor of the
        // trim's warm starts).
        for (int i = 0; i < equilibrium::kSize; ++i) {
            const double size = dx.row(i).norm() + 1e-3 * std::abs(p.solution[i]);
            EXPECT_LT((s->d_unknowns.row(i) - dx.row(i)).norm(), 1e-5 * size) << a.roll_deg << " unknown " << i;
        }
    }
}

void expect_bitwise_equal(double a, double b, const char* what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": " << a << " vs " << b;
}

// Speeds below the seed's (the crossing lies on the low-speed side), above it
// (the trim's targets), and below the arc's walking-pace end, at low, middle
// and high roll: every number of the point is the same bit for bit, its
// status and reason too; only the tracing (residual_evaluations) is less.
TEST(TurnSensitivity, SpeedPointTracesTheLowSpeedSideOnlyAsFarAsNeeded) {
    const vehicle::Vehicle v = test::default_bike();
    solver::PointOptions full, lazy;
    lazy.arc.speed_low_side_as_needed = true;
    int cheaper = 0;
    for (const double roll_deg : {6.0, 26.0, 50.0}) {
        for (const double speed_mps : {0.5, 3.0, 6.0, 11.1, 16.7, 40.0}) {
            solver::PrincipalArc arc_full(v, deg(roll_deg), full.arc), arc_lazy(v, deg(roll_deg), lazy.arc);
            const PointResult a = solver::solve_speed_on_arc(v, arc_full, speed_mps, full);
            const PointResult b = solver::solve_speed_on_arc(v, arc_lazy, speed_mps, lazy);
            EXPECT_EQ(a.status, b.status) << roll_deg << " " << speed_mps;
            EXPECT_EQ(a.reason, b.reason) << roll_deg << " " << speed_mps;
            expect_bitwise_equal(a.steer_rad, b.steer_rad, "steer");
            expect_bitwise_equal(a.speed_mps, b.speed_mps, "speed");
            expect_bitwise_equal(a.radius_m, b.radius_m, "radius");
            expect_bitwise_equal(a.steer_torque_Nm, b.steer_torque_Nm, "steer torque");
            expect_bitwise_equal(a.check_relative_equilibrium, b.check_relative_equilibrium, "check");
            for (int i = 0; i < equilibrium::kSize; ++i) expect_bitwise_equal(a.solution[i], b.solution[i], "x");
            EXPECT_LE(b.residual_evaluations, a.residual_evaluations);
            cheaper += b.residual_evaluations < a.residual_evaluations;
        }
    }
    EXPECT_GE(cheaper, 9) << "the speeds above the seed's skip the low-speed side";
}

}  // namespace
}  // namespace steadyturn
